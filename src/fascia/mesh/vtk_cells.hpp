#pragma once
/// @file
/// Internal: the cells of a VTK file (legacy .vtk or XML .vtu) as VTK stores them, and their
/// conversion to Fascia's meshes. Shared by vtk_legacy_reader.cpp and vtu_reader.cpp.

#include <string>
#include <vector>

#include "fascia/mesh/triangle_mesh.hpp"
#include "fascia/mesh/volume_mesh.hpp"

namespace fascia::detail {

/// VTK cell type numbers used by the readers.
inline constexpr int kVtkTriangle = 5;
inline constexpr int kVtkPolygon = 7;
inline constexpr int kVtkQuad = 9;
inline constexpr int kVtkTetra = 10;
inline constexpr int kVtkHexahedron = 12;

struct VtkCells {
  std::vector<Vec3> points;        ///< already scaled to metres
  std::vector<int> types;          ///< VTK cell type per cell
  std::vector<long long> offsets;  ///< cell c uses connectivity[offsets[c], offsets[c + 1]); size cells + 1
  std::vector<long long> connectivity;
  std::vector<int> lines;       ///< line of each cell's points in the file, for messages (0: unknown)
  std::vector<int> type_lines;  ///< line of each cell's type, if it differs (empty: `lines`)

  int type_line(std::size_t c) const { return type_lines.empty() ? lines[c] : type_lines[c]; }
};

/// "name:line: " or "name: " when the line is unknown.
std::string vtk_where(const std::string& name, int line);

/// The tetrahedra (type 10) or hexahedra (type 12) of an unstructured grid (VTK and gmsh share
/// their node order). Cells of dimension < 3 are skipped; other 3-D cells, both kinds, no cell of
/// `kind`, wrong node counts and point indices out of range are MeshFileErrors naming `name` and
/// the cell's line. The mesh is then finished (finish_volume_mesh).
VolumeMesh vtk_cells_to_volume(const VtkCells& cells, ElementKind kind, const std::string& name);

/// The triangles (type 5) of the cells, polygons (7) and quads (9) split into triangles
/// (triangulate_polygon: concave ones too); other cells are skipped. No triangle is an error. Finished by finish_surface_mesh.
TriangleMesh vtk_cells_to_surface(const VtkCells& cells, const std::string& name);

}  // namespace fascia::detail
