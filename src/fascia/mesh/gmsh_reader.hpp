#pragma once
/// @file
/// A strict reader of gmsh `.msh` files, ASCII formats 2.2 and 4.1: nodes, and the 4-node
/// tetrahedra (type 4) or 8-node hexahedra (type 5) of the file, or (read_gmsh_surface) its
/// 3-node triangles (type 2). For volumes, points, lines, triangles and quadrangles (boundary
/// entities) are skipped; other volume elements, binary files and other versions are errors.
/// Unknown sections are skipped up to their `$End` line.
///
/// Why not libgmsh: its C++ API (gmsh::open) reads every format, but it is a global singleton
/// that logs to stdout unless told otherwise and reports a bad file with a generic message and
/// no line. A reader of the two ASCII formats is 300 lines and says "liver.msh:1234: element
/// 77 references node 9999, which $Nodes does not define".

#include <string>

#include "fascia/mesh/mesh_file_error.hpp"
#include "fascia/mesh/triangle_mesh.hpp"
#include "fascia/mesh/volume_mesh.hpp"

namespace fascia {

/// Reads the elements of `kind` (nodes scaled by `metres_per_unit`), drops unused nodes, orients
/// tetrahedra and validates the mesh. A file with no element of that kind, or with both kinds, is
/// an error that says what the file holds.
VolumeMesh read_gmsh(const std::string& path, ElementKind kind, double metres_per_unit = 1.0);

/// The same from text (`name` is used in messages).
VolumeMesh parse_gmsh(const std::string& text, const std::string& name, ElementKind kind,
                      double metres_per_unit = 1.0);

/// Reads every 3-node triangle (type 2) of the file, whatever else it holds (the whole file is
/// still checked as strictly as by read_gmsh, except that it need not hold volume elements),
/// as one surface: nodes scaled by `metres_per_unit`, bit-identical nodes merged, unused nodes
/// dropped, orientation as in the file, validated (validate_triangle_mesh). No triangle is an
/// error.
TriangleMesh read_gmsh_surface(const std::string& path, double metres_per_unit = 1.0);

/// The same from text (`name` is used in messages).
TriangleMesh parse_gmsh_surface(const std::string& text, const std::string& name, double metres_per_unit = 1.0);

}  // namespace fascia
