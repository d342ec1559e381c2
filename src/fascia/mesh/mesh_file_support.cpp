#include "fascia/mesh/mesh_file_support.hpp"

#include <fstream>
#include <sstream>

namespace fascia::detail {

std::string read_mesh_file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw MeshFileError(path + ": cannot open the mesh file");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (in.bad()) throw MeshFileError(path + ": cannot read the mesh file");
  return bytes.str();
}

void finish_volume_mesh(VolumeMesh& mesh, const std::string& name) {
  for (int c : mesh.connectivity)  // drop_unused_nodes needs valid indices
    if (c < 0 || c >= mesh.node_count())
      throw MeshFileError(name + ": an element references node " + std::to_string(c) + " of " +
                          std::to_string(mesh.node_count()));
  try {
    drop_unused_nodes(mesh);
    orient_tetrahedra(mesh);
    validate_mesh(mesh);
  } catch (const MeshFileError&) {
    throw;
  } catch (const std::invalid_argument& e) {
    throw MeshFileError(name + ": " + e.what());
  }
}

void finish_surface_mesh(TriangleMesh& mesh, const std::string& name) {
  try {
    validate_triangle_mesh(mesh);  // indices in range before merging
    merge_duplicate_nodes(mesh, 0.0);
    validate_triangle_mesh(mesh);
  } catch (const std::invalid_argument& e) {
    throw MeshFileError(name + ": " + e.what());
  }
}

}  // namespace fascia::detail
