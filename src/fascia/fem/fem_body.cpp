#include "fascia/fem/fem_body.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

namespace fascia {

namespace {

std::array<Vec3, kMaxElementNodes> rest_nodes(const VolumeMesh& mesh, int e) {
  std::array<Vec3, kMaxElementNodes> x{};
  for (int a = 0; a < nodes_per_element(mesh.kind); ++a) x[a] = mesh.nodes[mesh.element(e)[a]];
  return x;
}

/// The bounding box [lo, hi] of an element's rest nodes x.
void element_box(const VolumeMesh& mesh, const std::array<Vec3, kMaxElementNodes>& x, Vec3& lo, Vec3& hi) {
  lo = hi = x[0];
  for (int a = 1; a < nodes_per_element(mesh.kind); ++a) {
    lo = lo.cwiseMin(x[a]);
    hi = hi.cwiseMax(x[a]);
  }
}

/// How far p lies outside the reference element of element e (0 inside; infinity when p is
/// outside the element's bounding box or its natural coordinates cannot be found), and there.
double outside_of(const VolumeMesh& mesh, int e, const Vec3& p, Vec3& local) {
  const std::array<Vec3, kMaxElementNodes> x = rest_nodes(mesh, e);
  Vec3 lo, hi;
  element_box(mesh, x, lo, hi);
  const double tol = 1e-9 * (hi - lo).norm();
  if ((p.array() < lo.array() - tol).any() || (p.array() > hi.array() + tol).any()) return INFINITY;
  if (!natural_coordinates(mesh.kind, x.data(), p, local)) return INFINITY;
  if (mesh.kind == ElementKind::Tet4) return std::max({0.0, -local.minCoeff(), local.sum() - 1.0});
  return std::max(0.0, local.cwiseAbs().maxCoeff() - 1.0);
}

/// The element containing p among `candidates` (increasing): the first with p inside, else the
/// one p is least outside of, accepted within 1e-9; -1 when none.
template <class Candidates>
int locate_among(const VolumeMesh& mesh, const Candidates& candidates, const Vec3& p, Vec3& xi) {
  int best = -1;
  double best_outside = INFINITY;
  Vec3 best_xi = Vec3::Zero();
  for (const int e : candidates) {
    Vec3 local;
    const double outside = outside_of(mesh, e, p, local);
    if (outside < best_outside) {
      best_outside = outside;
      best = e;
      best_xi = local;
    }
    if (outside == 0.0) break;
  }
  xi = best_xi;
  return best_outside <= 1e-9 ? best : -1;
}

/// Factor by which the index's cells grow while there are too many of them.
constexpr double kIndexCellGrowth = 1.5;
/// At most this many index cells per element.
constexpr double kIndexCellsPerElement = 8.0;

/// A uniform grid of cells over the mesh's bounding box listing the elements whose bounding box
/// (widened by its 1e-9 tolerance) meets each cell, in increasing order: the candidates of a
/// point are those of its (clamped) cell, so locating n points costs about n + elements.
class ElementIndex {
 public:
  explicit ElementIndex(const VolumeMesh& mesh) {
    const int count = mesh.element_count();
    std::vector<Vec3> lo(static_cast<std::size_t>(count)), hi(static_cast<std::size_t>(count));
    lo_ = Vec3::Constant(INFINITY);
    Vec3 top = Vec3::Constant(-INFINITY);
    double mean_size = 0.0;
    for (int e = 0; e < count; ++e) {
      Vec3 l, h;
      element_box(mesh, rest_nodes(mesh, e), l, h);
      const double tol = 1e-9 * (h - l).norm();
      lo[static_cast<std::size_t>(e)] = l - Vec3::Constant(tol);
      hi[static_cast<std::size_t>(e)] = h + Vec3::Constant(tol);
      lo_ = lo_.cwiseMin(lo[static_cast<std::size_t>(e)]);
      top = top.cwiseMax(hi[static_cast<std::size_t>(e)]);
      mean_size += (h - l).maxCoeff() / count;
    }
    const Vec3 extent = top - lo_;
    cell_ = mean_size > 0.0 && std::isfinite(mean_size) ? mean_size : std::max(extent.maxCoeff(), 1.0);
    const double max_cells = kIndexCellsPerElement * count + 1.0;
    for (;;) {
      double total = 1.0;
      for (int a = 0; a < 3; ++a) total *= std::floor(extent[a] / cell_) + 1.0;
      if (total <= max_cells) break;
      cell_ *= kIndexCellGrowth;
    }
    for (int a = 0; a < 3; ++a) cells_[a] = static_cast<int>(std::floor(extent[a] / cell_)) + 1;
    // Two passes over the elements' cell ranges: counts, then the lists (CSR).
    start_.assign(static_cast<std::size_t>(cells_[0]) * cells_[1] * cells_[2] + 1, 0);
    for (int pass = 0; pass < 2; ++pass) {
      std::vector<int> fill;
      if (pass == 1) {
        for (std::size_t c = 0; c + 1 < start_.size(); ++c) start_[c + 1] += start_[c];
        items_.resize(static_cast<std::size_t>(start_.back()));
        fill.assign(start_.begin(), start_.end() - 1);
      }
      for (int e = 0; e < count; ++e) {
        std::array<int, 3> a0{}, a1{};
        for (int a = 0; a < 3; ++a) {
          a0[a] = coordinate(a, lo[static_cast<std::size_t>(e)][a]);
          a1[a] = coordinate(a, hi[static_cast<std::size_t>(e)][a]);
        }
        for (int k = a0[2]; k <= a1[2]; ++k)
          for (int j = a0[1]; j <= a1[1]; ++j)
            for (int i = a0[0]; i <= a1[0]; ++i) {
              const std::size_t c = index(i, j, k);
              if (pass == 0) ++start_[c + 1];
              else items_[static_cast<std::size_t>(fill[c]++)] = e;
            }
      }
    }
  }

  /// The elements listed in the cell of p, increasing.
  std::vector<int> candidates(const Vec3& p) const {
    const std::size_t c = index(coordinate(0, p[0]), coordinate(1, p[1]), coordinate(2, p[2]));
    return std::vector<int>(items_.begin() + start_[c], items_.begin() + start_[c + 1]);
  }

 private:
  int coordinate(int a, double x) const {
    const double c = std::floor((x - lo_[a]) / cell_);
    return static_cast<int>(std::clamp(std::isfinite(c) ? c : 0.0, 0.0, static_cast<double>(cells_[a] - 1)));
  }
  std::size_t index(int i, int j, int k) const {
    return static_cast<std::size_t>(i) + static_cast<std::size_t>(cells_[0]) * (j + static_cast<std::size_t>(cells_[1]) * k);
  }

  Vec3 lo_ = Vec3::Zero();
  double cell_ = 1.0;
  std::array<int, 3> cells_{1, 1, 1};
  std::vector<int> start_, items_;
};

}  // namespace

FemBody make_fem_body(VolumeMesh mesh, FemFormulation formulation, std::shared_ptr<const ConstitutiveLaw> law,
                      double density) {
  if (!law) throw std::invalid_argument("FEM body without a constitutive law");
  validate_mesh(mesh);
  FemBody body;
  body.formulation = formulation;
  body.law = std::move(law);
  body.density = density;
  body.node_mass.assign(mesh.node_count(), 0.0);
  for (int e = 0; e < mesh.element_count(); ++e) {
    const std::array<Vec3, kMaxElementNodes> x = rest_nodes(mesh, e);
    try {
      body.elements.push_back(prepare_element(mesh.kind, formulation, x.data(), *body.law));
    } catch (const std::invalid_argument& err) {
      throw std::invalid_argument("element " + std::to_string(e) + ": " + err.what());
    }
    const FemElementData& d = body.elements.back();
    body.volume += d.volume;
    for (int a = 0; a < d.nodes; ++a) body.node_mass[mesh.element(e)[a]] += density * d.lumped_volume[a];
  }
  body.mesh = std::move(mesh);
  return body;
}

std::vector<int> locate_points(const VolumeMesh& mesh, const std::vector<Vec3>& points, std::vector<Vec3>& xi) {
  std::vector<int> element(points.size(), -1);
  xi.assign(points.size(), Vec3::Zero());
  if (points.empty() || mesh.element_count() == 0) return element;
  const ElementIndex index(mesh);
  for (std::size_t q = 0; q < points.size(); ++q)
    element[q] = locate_among(mesh, index.candidates(points[q]), points[q], xi[q]);
  return element;
}

SkinningTable fem_skin_points(const FemBody& body, const std::vector<Vec3>& points) {
  SkinningTable t;
  const VolumeMesh& mesh = body.mesh;
  std::vector<Vec3> located_xi;
  const std::vector<int> located = locate_points(mesh, points, located_xi);
  for (std::size_t q = 0; q < points.size(); ++q) {
    const Vec3& p = points[q];
    const Vec3 xi = located_xi[q];
    const int e = located[q];
    if (e < 0) {
      std::ostringstream s;
      s << "point (" << p.x() << ", " << p.y() << ", " << p.z() << ") lies in no element of the mesh";
      throw std::invalid_argument(s.str());
    }
    const std::array<Vec3, kMaxElementNodes> x = rest_nodes(mesh, e);
    const std::array<double, kMaxElementNodes> N = shape_values(mesh.kind, xi);
    const ElementPointGeometry g = element_point_geometry(mesh.kind, x.data(), xi);
    t.rest_position.push_back(p);
    for (int a = 0; a < body.nodes_per_element(); ++a) {
      const int node = mesh.element(e)[a];
      t.frame.push_back(body.node_frame.at(node));
      t.weight.push_back(N[a]);
      t.gradient.push_back(g.gradient[a]);
      t.local.push_back(p - mesh.nodes[node]);
    }
    t.offset.push_back(static_cast<int>(t.frame.size()));
  }
  return t;
}

void fem_boundary_surface(const FemBody& body, SurfaceMesh& surface, SkinningTable& skin) {
  surface = SurfaceMesh{};
  skin = SkinningTable{};
  surface.vtk_cell_type = body.kind() == ElementKind::Tet4 ? 5 : 9;
  std::map<int, int> compact;
  for (const std::vector<int>& face : boundary_faces(body.mesh)) {
    std::vector<int> cell;
    for (int node : face) {
      auto [it, fresh] = compact.try_emplace(node, static_cast<int>(surface.points.size()));
      if (fresh) {
        surface.points.push_back(body.mesh.nodes[node]);
        skin.rest_position.push_back(body.mesh.nodes[node]);
        skin.frame.push_back(body.node_frame.at(node));
        skin.weight.push_back(1.0);
        skin.gradient.push_back(Vec3::Zero());
        skin.local.push_back(Vec3::Zero());
        skin.offset.push_back(static_cast<int>(skin.frame.size()));
      }
      cell.push_back(it->second);
    }
    surface.cells.push_back(std::move(cell));
  }
}

}  // namespace fascia
