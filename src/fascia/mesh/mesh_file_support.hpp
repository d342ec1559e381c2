#pragma once
/// @file
/// Internal helpers of the mesh readers: reading a file's bytes, and the checks every reader
/// applies to what it read. Not part of the public API (include mesh_file.hpp).

#include <string>

#include "fascia/mesh/mesh_file_error.hpp"
#include "fascia/mesh/triangle_mesh.hpp"
#include "fascia/mesh/volume_mesh.hpp"

namespace fascia::detail {

/// The bytes of the file; "path: cannot open the mesh file" if it cannot be read.
std::string read_mesh_file_bytes(const std::string& path);

/// Drops unused nodes, orients tetrahedra and validates; errors become "name: what".
void finish_volume_mesh(VolumeMesh& mesh, const std::string& name);

/// Merges bit-identical nodes, drops unused nodes and validates; errors become "name: what".
void finish_surface_mesh(TriangleMesh& mesh, const std::string& name);

}  // namespace fascia::detail
