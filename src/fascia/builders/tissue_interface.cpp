#include "fascia/builders/tissue_interface.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

#include "fascia/geometry/quadrature.hpp"
#include "fascia/builders/body_builder.hpp"

namespace fascia {

namespace {

/// Quadrature points on surface cells: position and weight.
struct SurfacePoints {
  std::vector<Vec3> position;
  std::vector<double> area;
};

bool cell_in_domain(const SurfaceMesh& surface, const std::vector<int>& cell, const SamplingDomain& domain, double tol) {
  if (cell.size() < 3) return false;  // lines (a rod's skin) bound no area
  return std::all_of(cell.begin(), cell.end(), [&](int v) { return near_domain(domain, surface.points[static_cast<std::size_t>(v)], tol); });
}

/// Collapsed Gauss points of triangle (a, b, c): x = a + u ((b - a) + v (c - b)), weight
/// 2 A u w_u w_v (exact for polynomials of degree 2 rule - 1).
void add_triangle_points(const SurfaceMesh& surface, const std::array<int, 3>& corner, int rule, SurfacePoints& out) {
  const Vec3& a = surface.points[static_cast<std::size_t>(corner[0])];
  const Vec3& b = surface.points[static_cast<std::size_t>(corner[1])];
  const Vec3& c = surface.points[static_cast<std::size_t>(corner[2])];
  const double area = 0.5 * (b - a).cross(c - a).norm();
  if (!(area > 0.0)) return;
  std::vector<double> nodes, weights;
  gauss_legendre_01(rule, nodes, weights);
  for (int i = 0; i < rule; ++i)
    for (int j = 0; j < rule; ++j) {
      const double u = nodes[static_cast<std::size_t>(i)], v = nodes[static_cast<std::size_t>(j)];
      out.position.push_back(a + u * ((b - a) + v * (c - b)));
      out.area.push_back(2.0 * area * u * weights[static_cast<std::size_t>(i)] * weights[static_cast<std::size_t>(j)]);
    }
}

/// The quadrature points of the cells of `surface` that lie in the domain (cells fanned into
/// triangles from their first vertex).
SurfacePoints interface_points(const SurfaceMesh& surface, const SamplingDomain& domain, const InterfaceOptions& o) {
  SurfacePoints out;
  for (const std::vector<int>& cell : surface.cells) {
    if (!cell_in_domain(surface, cell, domain, o.tolerance)) continue;
    for (std::size_t k = 1; k + 1 < cell.size(); ++k) add_triangle_points(surface, {cell[0], cell[k], cell[k + 1]}, o.rule, out);
  }
  return out;
}

}  // namespace

void add_tissue_interface(Model& model, int tissue, const SamplingDomain& domain, const InterfaceOptions& o) {
  if (!(o.penalty_factor > 0.0) || !(o.length > 0.0)) throw std::invalid_argument("the coupling's penalty factor and length must be positive");
  const Body& t = model.bodies.at(static_cast<std::size_t>(tissue));
  const double tissue_modulus = p_wave_modulus(*t.law);
  TissueInterface in;
  in.tissue = tissue;
  for (int b = 0; b < tissue; ++b) {
    const Body& organ = model.bodies[static_cast<std::size_t>(b)];
    const SurfacePoints points = interface_points(organ.surface, domain, o);
    if (points.position.empty()) continue;
    const double modulus = organ.law ? std::min(tissue_modulus, p_wave_modulus(*organ.law)) : tissue_modulus;
    // The organ's own skinning: an FEM body's element shape functions, a frame body's weights, a
    // shell's nearest node (shell_skin_points). Measured: tying a shell's mid-surface by its
    // triangles' linear interpolation instead made the liver example's dynamics stall at step 2.
    const SkinningTable organ_side = skin_points(model, b, points.position);
    const SkinningTable tissue_side = skin_points(model, tissue, points.position);
    for (int q = 0; q < organ_side.size(); ++q) {
      append_point(tissue_side, q, in.tissue_side);
      append_point(organ_side, q, in.organ_side);
      in.organ.push_back(b);
      in.area.push_back(points.area[static_cast<std::size_t>(q)]);
      in.stiffness.push_back(o.penalty_factor * modulus / o.length);
    }
  }
  if (in.size() > 0) model.interfaces.push_back(std::move(in));
}

}  // namespace fascia
