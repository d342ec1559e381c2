#include "fascia/mesh/mesh_file.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "fascia/mesh/gmsh_reader.hpp"

namespace fascia {

namespace {

/// The extension in lower case, with its dot ("" when none).
std::string extension_of(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

[[noreturn]] void unknown_extension(const std::string& path, const std::string& what, const std::string& accepted) {
  const std::string ext = extension_of(path);
  throw MeshFileError(path + ": " + (ext.empty() ? std::string("no file extension") : "unknown extension " + ext) +
                      " for a " + what + " mesh; accepted: " + accepted);
}

}  // namespace

std::string surface_mesh_extensions() { return ".msh, .stl, .obj, .vtk, .vtu"; }
std::string volume_mesh_extensions() { return ".msh, .vtk, .vtu"; }

TriangleMesh read_surface_mesh(const std::string& path, double metres_per_unit) {
  const std::string ext = extension_of(path);
  if (ext == ".msh") return read_gmsh_surface(path, metres_per_unit);
  if (ext == ".stl") return read_stl_surface(path, metres_per_unit);
  if (ext == ".obj") return read_obj_surface(path, metres_per_unit);
  if (ext == ".vtk") return read_vtk_legacy_surface(path, metres_per_unit);
  if (ext == ".vtu") return read_vtu_surface(path, metres_per_unit);
  unknown_extension(path, "surface", surface_mesh_extensions());
}

VolumeMesh read_volume_mesh(const std::string& path, ElementKind kind, double metres_per_unit) {
  const std::string ext = extension_of(path);
  if (ext == ".msh") return read_gmsh(path, kind, metres_per_unit);
  if (ext == ".vtk") return read_vtk_legacy_volume(path, kind, metres_per_unit);
  if (ext == ".vtu") return read_vtu_volume(path, kind, metres_per_unit);
  if (ext == ".stl" || ext == ".obj")
    throw MeshFileError(path + ": a " + ext + " file holds a surface, not a volume mesh; accepted for volumes: " +
                        volume_mesh_extensions());
  unknown_extension(path, "volume", volume_mesh_extensions());
}

}  // namespace fascia
