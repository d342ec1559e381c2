#include "fascia/mesh/element_shape.hpp"

#include <Eigen/LU>
#include <cmath>
#include <stdexcept>

namespace fascia {

namespace {

/// Natural coordinates of the hexahedron's nodes (gmsh / VTK order).
constexpr std::array<std::array<double, 3>, 8> kHexNodes = {{{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                                             {-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}}};

Mat3 natural_jacobian(ElementKind kind, const Vec3* nodes, const std::array<Vec3, kMaxElementNodes>& dN) {
  Mat3 J = Mat3::Zero();
  for (int a = 0; a < nodes_per_element(kind); ++a) J.noalias() += nodes[a] * dN[a].transpose();
  return J;
}

}  // namespace

std::vector<NaturalPoint> element_quadrature(ElementKind kind) {
  if (kind == ElementKind::Tet4) return {{Vec3::Constant(0.25), 1.0 / 6.0}};
  const double g = 1.0 / std::sqrt(3.0);
  std::vector<NaturalPoint> out;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i) out.push_back({Vec3(i ? g : -g, j ? g : -g, k ? g : -g), 1.0});
  return out;
}

Vec3 element_centre(ElementKind kind) { return kind == ElementKind::Tet4 ? Vec3::Constant(0.25) : Vec3::Zero(); }

std::array<double, kMaxElementNodes> shape_values(ElementKind kind, const Vec3& xi) {
  std::array<double, kMaxElementNodes> N{};
  if (kind == ElementKind::Tet4) {
    N[0] = 1.0 - xi.x() - xi.y() - xi.z();
    N[1] = xi.x();
    N[2] = xi.y();
    N[3] = xi.z();
    return N;
  }
  for (int a = 0; a < 8; ++a)
    N[a] = 0.125 * (1 + xi.x() * kHexNodes[a][0]) * (1 + xi.y() * kHexNodes[a][1]) * (1 + xi.z() * kHexNodes[a][2]);
  return N;
}

std::array<Vec3, kMaxElementNodes> shape_natural_derivatives(ElementKind kind, const Vec3& xi) {
  std::array<Vec3, kMaxElementNodes> d{};
  if (kind == ElementKind::Tet4) {
    d[0] = Vec3(-1, -1, -1);
    d[1] = Vec3::UnitX();
    d[2] = Vec3::UnitY();
    d[3] = Vec3::UnitZ();
    return d;
  }
  for (int a = 0; a < 8; ++a) {
    const double sx = kHexNodes[a][0], sy = kHexNodes[a][1], sz = kHexNodes[a][2];
    const double fx = 1 + xi.x() * sx, fy = 1 + xi.y() * sy, fz = 1 + xi.z() * sz;
    d[a] = 0.125 * Vec3(sx * fy * fz, fx * sy * fz, fx * fy * sz);
  }
  return d;
}

ElementPointGeometry element_point_geometry(ElementKind kind, const Vec3* nodes, const Vec3& xi) {
  const std::array<Vec3, kMaxElementNodes> dN = shape_natural_derivatives(kind, xi);
  const Mat3 J = natural_jacobian(kind, nodes, dN);
  ElementPointGeometry g;
  g.det_j = J.determinant();
  double scale = 0.0;
  for (int a = 0; a < nodes_per_element(kind); ++a) scale = std::max(scale, (nodes[a] - nodes[0]).norm());
  if (!(g.det_j > 1e-12 * scale * scale * scale))
    throw std::invalid_argument("inverted or flat element (det J = " + std::to_string(g.det_j) + ")");
  const Mat3 J_inv_t = J.inverse().transpose();
  for (int a = 0; a < nodes_per_element(kind); ++a) g.gradient[a] = J_inv_t * dN[a];
  return g;
}

bool natural_coordinates(ElementKind kind, const Vec3* nodes, const Vec3& p, Vec3& xi) {
  xi = element_centre(kind);
  const int iterations = kind == ElementKind::Tet4 ? 1 : 30;  // the tet map is affine
  for (int it = 0; it < iterations; ++it) {
    const std::array<double, kMaxElementNodes> N = shape_values(kind, xi);
    Vec3 x = Vec3::Zero();
    for (int a = 0; a < nodes_per_element(kind); ++a) x += N[a] * nodes[a];
    const Mat3 J = natural_jacobian(kind, nodes, shape_natural_derivatives(kind, xi));
    const Eigen::FullPivLU<Mat3> lu(J);
    if (!lu.isInvertible()) return false;
    const Vec3 step = lu.solve(p - x);
    xi += step;
    if (!xi.allFinite() || xi.cwiseAbs().maxCoeff() > 1e3) return false;
    if (step.norm() < 1e-14) break;
  }
  return true;
}

bool inside_element(ElementKind kind, const Vec3& xi, double tolerance) {
  if (kind == ElementKind::Tet4)
    return xi.minCoeff() >= -tolerance && xi.sum() <= 1.0 + tolerance;
  return xi.cwiseAbs().maxCoeff() <= 1.0 + tolerance;
}

}  // namespace fascia
