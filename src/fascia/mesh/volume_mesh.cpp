#include "fascia/mesh/volume_mesh.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>

#include "fascia/mesh/element_shape.hpp"

namespace fascia {

namespace {

/// Outward faces in local node numbers (a positive tet; a hex in VTK order).
const std::vector<std::vector<int>>& local_faces(ElementKind kind) {
  static const std::vector<std::vector<int>> tet = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  static const std::vector<std::vector<int>> hex = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                                    {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  return kind == ElementKind::Tet4 ? tet : hex;
}

double tet_volume6(const Vec3* x) { return (x[1] - x[0]).cross(x[2] - x[0]).dot(x[3] - x[0]); }

std::array<Vec3, kMaxElementNodes> element_nodes(const VolumeMesh& mesh, int e) {
  std::array<Vec3, kMaxElementNodes> x{};
  for (int a = 0; a < nodes_per_element(mesh.kind); ++a) x[a] = mesh.nodes[mesh.element(e)[a]];
  return x;
}

}  // namespace

int nodes_per_element(ElementKind kind) { return kind == ElementKind::Tet4 ? 4 : 8; }

std::string element_kind_name(ElementKind kind) { return kind == ElementKind::Tet4 ? "tet4" : "hex8"; }

void validate_mesh(const VolumeMesh& mesh) {
  const int n = nodes_per_element(mesh.kind);
  if (mesh.connectivity.empty()) throw std::invalid_argument("the mesh has no " + element_kind_name(mesh.kind) + " element");
  if (mesh.connectivity.size() % n != 0) throw std::invalid_argument("connectivity size is not a multiple of " + std::to_string(n));
  for (int e = 0; e < mesh.element_count(); ++e) {
    const int* c = mesh.element(e);
    for (int a = 0; a < n; ++a) {
      if (c[a] < 0 || c[a] >= mesh.node_count())
        throw std::invalid_argument("element " + std::to_string(e) + " references missing node " + std::to_string(c[a]));
      for (int b = 0; b < a; ++b)
        if (c[a] == c[b]) throw std::invalid_argument("element " + std::to_string(e) + " repeats node " + std::to_string(c[a]));
    }
    const std::array<Vec3, kMaxElementNodes> x = element_nodes(mesh, e);
    try {
      for (const NaturalPoint& q : element_quadrature(mesh.kind)) element_point_geometry(mesh.kind, x.data(), q.xi);
    } catch (const std::invalid_argument& err) {
      throw std::invalid_argument("element " + std::to_string(e) + ": " + err.what());
    }
  }
}

void orient_tetrahedra(VolumeMesh& mesh) {
  if (mesh.kind != ElementKind::Tet4) return;
  for (int e = 0; e < mesh.element_count(); ++e) {
    const std::array<Vec3, kMaxElementNodes> x = element_nodes(mesh, e);
    if (tet_volume6(x.data()) < 0.0) std::swap(mesh.connectivity[4 * e + 1], mesh.connectivity[4 * e + 2]);
  }
}

void drop_unused_nodes(VolumeMesh& mesh) {
  std::vector<int> renumber(mesh.nodes.size(), -1);
  std::vector<Vec3> kept;
  for (int& c : mesh.connectivity) {
    if (c < 0 || c >= mesh.node_count()) continue;  // validate_mesh reports it
    if (renumber[c] < 0) {
      renumber[c] = static_cast<int>(kept.size());
      kept.push_back(mesh.nodes[c]);
    }
    c = renumber[c];
  }
  mesh.nodes = std::move(kept);
}

std::vector<std::vector<int>> boundary_faces(const VolumeMesh& mesh) {
  std::map<std::vector<int>, std::pair<int, std::vector<int>>> faces;  // sorted nodes -> (count, face)
  for (int e = 0; e < mesh.element_count(); ++e)
    for (const std::vector<int>& local : local_faces(mesh.kind)) {
      std::vector<int> face;
      for (int a : local) face.push_back(mesh.element(e)[a]);
      std::vector<int> key = face;
      std::sort(key.begin(), key.end());
      auto [it, fresh] = faces.try_emplace(key, 0, face);
      ++it->second.first;
    }
  std::vector<std::vector<int>> out;
  for (const auto& [key, value] : faces)
    if (value.first == 1) out.push_back(value.second);
  return out;
}

double mesh_volume(const VolumeMesh& mesh) {
  double v = 0.0;
  for (int e = 0; e < mesh.element_count(); ++e) {
    const std::array<Vec3, kMaxElementNodes> x = element_nodes(mesh, e);
    for (const NaturalPoint& q : element_quadrature(mesh.kind))
      v += q.weight * element_point_geometry(mesh.kind, x.data(), q.xi).det_j;
  }
  return v;
}

}  // namespace fascia
