#include "fascia/mesh/vtk_cells.hpp"

#include <algorithm>

#include "fascia/mesh/mesh_file_support.hpp"
#include "fascia/mesh/polygon_triangulation.hpp"

namespace fascia::detail {

namespace {

/// VTK cells of dimension 0, 1 or 2 (linear and higher order), skipped by the volume reader.
bool is_lower_dimensional(int type) {
  static constexpr int kTypes[] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 21, 22, 23, 28, 30, 31, 32, 34, 35, 36, 37, 68, 69, 70};
  return std::find(std::begin(kTypes), std::end(kTypes), type) != std::end(kTypes);
}

/// Checks the offsets and that every point index of cell c is in range.
void check_cell(const VtkCells& cells, std::size_t c, const std::string& name) {
  const long long begin = cells.offsets[c], end = cells.offsets[c + 1];
  for (long long k = begin; k < end; ++k) {
    const long long p = cells.connectivity[static_cast<std::size_t>(k)];
    if (p < 0 || p >= static_cast<long long>(cells.points.size()))
      throw MeshFileError(vtk_where(name, cells.lines[c]) + "cell " + std::to_string(c) + " references point " +
                          std::to_string(p) + ", but the file has " + std::to_string(cells.points.size()) +
                          " points (indices start at 0)");
  }
}

/// One type, one line and two offsets per cell: a reader that filled `cells` inconsistently
/// must not make the conversion read past its arrays.
void check_layout(const VtkCells& cells, const std::string& name) {
  const std::size_t n = cells.types.size();
  if (cells.offsets.size() != n + 1 || cells.lines.size() != n || (!cells.type_lines.empty() && cells.type_lines.size() != n))
    throw MeshFileError(name + ": the file lists " + std::to_string(n) + " cell types for " +
                        std::to_string(cells.offsets.empty() ? 0 : cells.offsets.size() - 1) + " cells");
  for (std::size_t c = 0; c < n; ++c)
    if (cells.offsets[c] < 0 || cells.offsets[c] > cells.offsets[c + 1] ||
        cells.offsets[c + 1] > static_cast<long long>(cells.connectivity.size()))
      throw MeshFileError(vtk_where(name, cells.lines[c]) + "cell " + std::to_string(c) + " has offsets [" +
                          std::to_string(cells.offsets[c]) + ", " + std::to_string(cells.offsets[c + 1]) +
                          ") outside the " + std::to_string(cells.connectivity.size()) + " connectivity entries");
}

}  // namespace

std::string vtk_where(const std::string& name, int line) {
  return line > 0 ? name + ":" + std::to_string(line) + ": " : name + ": ";
}

VolumeMesh vtk_cells_to_volume(const VtkCells& cells, ElementKind kind, const std::string& name) {
  check_layout(cells, name);
  std::size_t tets = 0, hexes = 0;
  int other = -1;
  for (std::size_t c = 0; c < cells.types.size(); ++c) {
    const int type = cells.types[c];
    const long long n = cells.offsets[c + 1] - cells.offsets[c];
    if (type == kVtkTetra || type == kVtkHexahedron) {
      const long long expected = type == kVtkTetra ? 4 : 8;
      if (n != expected)
        throw MeshFileError(vtk_where(name, cells.type_line(c)) + "cell " + std::to_string(c) + " of type " +
                            std::to_string(type) + " has " + std::to_string(n) + " points, expected " +
                            std::to_string(expected));
      ++(type == kVtkTetra ? tets : hexes);
    } else if (!is_lower_dimensional(type) && other < 0) {
      other = static_cast<int>(c);
    }
  }
  if (tets && hexes)
    throw MeshFileError(name + ": mixes " + std::to_string(tets) + " tetrahedra and " + std::to_string(hexes) +
                        " hexahedra; a body uses one kind");
  if (other >= 0)
    throw MeshFileError(vtk_where(name, cells.type_line(other)) + "cell " + std::to_string(other) + " has VTK type " +
                        std::to_string(cells.types[other]) +
                        ", which is not supported (only 4-node tetrahedra, type 10, and 8-node hexahedra, type 12)");
  const int wanted = kind == ElementKind::Tet4 ? kVtkTetra : kVtkHexahedron;
  if ((kind == ElementKind::Tet4 ? tets : hexes) == 0) {
    std::string what = name + ": has no " + (kind == ElementKind::Tet4 ? "tetrahedra (VTK type 10)" : "hexahedra (VTK type 12)");
    if (tets || hexes) what += std::string(" (it has ") + (tets ? "tetrahedra: use model: fem_tet" : "hexahedra: use model: fem_hex") + ")";
    throw MeshFileError(what);
  }
  VolumeMesh mesh;
  mesh.kind = kind;
  mesh.nodes = cells.points;
  std::vector<int> corners;
  for (std::size_t c = 0; c < cells.types.size(); ++c) {
    if (cells.types[c] != wanted) continue;
    check_cell(cells, c, name);
    for (long long k = cells.offsets[c]; k < cells.offsets[c + 1]; ++k)
      mesh.connectivity.push_back(static_cast<int>(cells.connectivity[static_cast<std::size_t>(k)]));
  }
  finish_volume_mesh(mesh, name);
  return mesh;
}

TriangleMesh vtk_cells_to_surface(const VtkCells& cells, const std::string& name) {
  check_layout(cells, name);
  TriangleMesh mesh;
  mesh.nodes = cells.points;
  std::vector<int> corners;
  for (std::size_t c = 0; c < cells.types.size(); ++c) {
    const int type = cells.types[c];
    if (type != kVtkTriangle && type != kVtkPolygon && type != kVtkQuad) continue;
    const long long begin = cells.offsets[c], n = cells.offsets[c + 1] - begin;
    if ((type == kVtkTriangle && n != 3) || (type == kVtkQuad && n != 4) || n < 3)
      throw MeshFileError(vtk_where(name, cells.type_line(c)) + "cell " + std::to_string(c) + " of type " +
                          std::to_string(type) + " has " + std::to_string(n) + " points");
    check_cell(cells, c, name);
    corners.clear();
    for (long long k = 0; k < n; ++k) corners.push_back(static_cast<int>(cells.connectivity[static_cast<std::size_t>(begin + k)]));
    try {
      triangulate_polygon(corners, mesh.nodes, mesh.triangles);
    } catch (const std::invalid_argument& e) {
      throw MeshFileError(vtk_where(name, cells.type_line(c)) + "cell " + std::to_string(c) + ": " + e.what());
    }
  }
  if (mesh.triangles.empty()) throw MeshFileError(name + ": has no triangles (VTK cell types 5, 7 or 9)");
  finish_surface_mesh(mesh, name);
  return mesh;
}

}  // namespace fascia::detail
