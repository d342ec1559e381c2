#include "fascia/geometry/grid_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fascia {

namespace {

/// Local corner offsets of the 6 Kuhn tetrahedra: permutations of the three axes.
constexpr std::array<std::array<int, 3>, 6> kAxisOrders = {{{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};

struct Lattice {
  std::array<int, 3> cells{};
  int index(int i, int j, int k) const { return i + (cells[0] + 1) * (j + (cells[1] + 1) * k); }
};

/// Node positions of the lattice over [lo, hi], with a cylinder's section mapped onto its disk.
std::vector<Vec3> lattice_nodes(const Primitive& shape, const Lattice& l) {
  Vec3 lo, hi;
  bounding_box(shape, lo, hi);
  const auto* cylinder = std::get_if<CylinderShape>(&shape);
  std::vector<Vec3> nodes;
  for (int k = 0; k <= l.cells[2]; ++k)
    for (int j = 0; j <= l.cells[1]; ++j)
      for (int i = 0; i <= l.cells[0]; ++i) {
        const Vec3 t(double(i) / l.cells[0], double(j) / l.cells[1], double(k) / l.cells[2]);
        Vec3 x = lo + t.cwiseProduct(hi - lo);
        if (cylinder) {
          const int a = cylinder->axis, u = (a + 1) % 3, v = (a + 2) % 3;
          const Eigen::Vector2d d = square_to_disk(2 * t[u] - 1, 2 * t[v] - 1);
          const Vec3 centre = cylinder->origin;
          x[u] = centre[u] + cylinder->radius * d.x();
          x[v] = centre[v] + cylinder->radius * d.y();
        }
        nodes.push_back(x);
      }
  return nodes;
}

void add_hex(const Lattice& l, int i, int j, int k, std::vector<int>& c) {
  c.insert(c.end(), {l.index(i, j, k), l.index(i + 1, j, k), l.index(i + 1, j + 1, k), l.index(i, j + 1, k),
                     l.index(i, j, k + 1), l.index(i + 1, j, k + 1), l.index(i + 1, j + 1, k + 1),
                     l.index(i, j + 1, k + 1)});
}

void add_kuhn_tets(const Lattice& l, int i, int j, int k, std::vector<int>& c) {
  const std::array<int, 3> cell = {i, j, k};
  std::array<bool, 3> reflect{};
  for (int a = 0; a < 3; ++a) reflect[a] = cell[a] >= l.cells[a] / 2;
  auto node = [&](std::array<int, 3> local) {
    for (int a = 0; a < 3; ++a)
      if (reflect[a]) local[a] = 1 - local[a];
    return l.index(i + local[0], j + local[1], k + local[2]);
  };
  for (const std::array<int, 3>& p : kAxisOrders) {
    std::array<int, 3> corner = {0, 0, 0};
    c.push_back(node(corner));
    corner[p[0]] = 1;
    c.push_back(node(corner));
    corner[p[1]] = 1;
    c.push_back(node(corner));
    c.push_back(node({1, 1, 1}));
  }
}

}  // namespace

Eigen::Vector2d square_to_disk(double a, double b) {
  return {a * std::sqrt(std::max(0.0, 1.0 - 0.5 * b * b)), b * std::sqrt(std::max(0.0, 1.0 - 0.5 * a * a))};
}

VolumeMesh grid_mesh(const Primitive& shape, const std::array<int, 3>& cells, ElementKind kind) {
  validate_primitive(shape);
  const bool box = std::holds_alternative<BoxShape>(shape);
  const auto* cylinder = std::get_if<CylinderShape>(&shape);
  if (!box && !cylinder) throw std::invalid_argument("a structured FEM mesh needs a box or a cylinder, not a " + primitive_name(shape));
  for (int n : cells)
    if (n < 1) throw std::invalid_argument("mesh grid counts must be >= 1");
  if (cylinder && kind == ElementKind::Tet4)
    for (int a = 0; a < 3; ++a)
      if (a != cylinder->axis && cells[a] < 2)
        throw std::invalid_argument("a tetrahedral cylinder needs at least 2 cells across its section");
  const Lattice l{cells};
  VolumeMesh mesh;
  mesh.kind = kind;
  mesh.nodes = lattice_nodes(shape, l);
  for (int k = 0; k < cells[2]; ++k)
    for (int j = 0; j < cells[1]; ++j)
      for (int i = 0; i < cells[0]; ++i) {
        if (kind == ElementKind::Hex8)
          add_hex(l, i, j, k, mesh.connectivity);
        else
          add_kuhn_tets(l, i, j, k, mesh.connectivity);
      }
  orient_tetrahedra(mesh);
  validate_mesh(mesh);
  return mesh;
}

}  // namespace fascia
