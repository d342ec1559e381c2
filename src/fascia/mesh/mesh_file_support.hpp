#pragma once
/// @file
/// Internal helpers of the mesh readers: reading a file's bytes, and the checks every reader
/// applies to what it read. Not part of the public API (include mesh_file.hpp).

#include <string>
#include <string_view>

#include "fascia/mesh/mesh_file_error.hpp"
#include "fascia/mesh/triangle_mesh.hpp"
#include "fascia/mesh/volume_mesh.hpp"

namespace fascia::detail {

/// The bytes of the file; "path: cannot open the mesh file" if it cannot be read.
std::string read_mesh_file_bytes(const std::string& path);

/// `text` without a leading UTF-8 byte order mark (some Windows editors write one).
inline std::string_view without_utf8_bom(std::string_view text) {
  return text.substr(0, 3) == "\xEF\xBB\xBF" ? text.substr(3) : text;
}

/// Drops unused nodes, orients tetrahedra and validates; errors become "name: what".
void finish_volume_mesh(VolumeMesh& mesh, const std::string& name);

/// Merges bit-identical nodes, drops unused nodes and validates; errors become "name: what".
void finish_surface_mesh(TriangleMesh& mesh, const std::string& name);

}  // namespace fascia::detail
