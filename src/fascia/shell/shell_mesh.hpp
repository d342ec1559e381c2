#pragma once
/// @file
/// Triangle meshes of shell mid-surfaces: a structured triangulation of a sheet primitive, or
/// the triangles of a gmsh file (ASCII MSH 2.2 and 4.1). Kept minimal and separate from
/// mesh/gmsh_reader (volumes).

#include <array>
#include <string>
#include <vector>

#include "fascia/geometry/primitive.hpp"

namespace fascia {

struct ShellMesh {
  std::vector<Vec3> nodes;
  std::vector<std::array<int, 3>> triangles;
};

/// (nx + 1) x (ny + 1) nodes over the sheet's rectangle, each cell cut into two triangles along
/// alternating diagonals; nx, ny along the sheet's first and second in-plane axes (x before y
/// before z). Triangles turn counter-clockwise about \f$e_a \times e_b\f$ (a < b the in-plane
/// axes): that is their normal. Throws std::invalid_argument for counts below 1.
ShellMesh sheet_mesh(const SheetShape& sheet, int nx, int ny);

/// The 3-node triangles of a gmsh ASCII file (other elements skipped), nodes scaled by
/// `metres_per_unit`, unused nodes dropped. Errors (std::invalid_argument) name "file:line".
ShellMesh read_shell_gmsh(const std::string& path, double metres_per_unit = 1.0);

}  // namespace fascia
