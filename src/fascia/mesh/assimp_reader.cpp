/// @file
/// STL (ASCII and binary) and OBJ surfaces through assimp. The format is chosen by the file's
/// extension (the bytes are handed to assimp with that hint, so a broken .stl is reported by the
/// STL importer and not re-tried as another format). assimp logs through its DefaultLogger,
/// which is a NullLogger unless someone creates one: nothing is printed.

#include <assimp/Importer.hpp>
#include <assimp/MemoryIOWrapper.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <filesystem>

#include "fascia/mesh/mesh_file.hpp"
#include "fascia/mesh/mesh_file_support.hpp"

namespace fascia {

namespace {

/// A binary STL (one that does not start with "solid") must hold exactly the facets its header
/// declares; assimp reports a wrong size only as "Failed to determine STL storage
/// representation".
void check_binary_stl_size(const std::string& bytes, const std::string& path) {
  const std::size_t first = bytes.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && bytes.compare(first, 5, "solid") == 0) return;  // ASCII (or assimp decides)
  if (bytes.size() < 84)
    throw MeshFileError(path + ": not an ASCII STL (no 'solid') and too short for a binary one (" +
                        std::to_string(bytes.size()) + " bytes, the header alone is 84)");
  std::uint32_t facets = 0;
  std::memcpy(&facets, bytes.data() + 80, 4);
  const std::uint64_t expected = 84 + 50ULL * facets;
  if (bytes.size() != expected)
    throw MeshFileError(path + ": binary STL declares " + std::to_string(facets) + " facets, which take " +
                        std::to_string(expected) + " bytes, but the file has " + std::to_string(bytes.size()) +
                        (bytes.size() < expected ? " (truncated)" : ""));
}

/// assimp's message, with the name it gives files read from memory replaced by the file's name.
std::string assimp_error(const Assimp::Importer& importer, const std::string& path, const std::string& hint) {
  std::string what = importer.GetErrorString();
  const std::string magic = std::string(AI_MEMORYIO_MAGIC_FILENAME) + "." + hint;
  const std::string name = std::filesystem::path(path).filename().string();
  for (std::size_t at = what.find(magic); at != std::string::npos; at = what.find(magic, at + name.size()))
    what.replace(at, magic.size(), name);
  return what;
}

}  // namespace

TriangleMesh read_assimp_surface(const std::string& path, double metres_per_unit) {
  std::string hint = std::filesystem::path(path).extension().string();
  if (!hint.empty()) hint.erase(0, 1);
  std::transform(hint.begin(), hint.end(), hint.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (hint != "stl" && hint != "obj") throw MeshFileError(path + ": assimp is used for .stl and .obj files only");
  const std::string bytes = detail::read_mesh_file_bytes(path);
  if (bytes.empty()) throw MeshFileError(path + ": the file is empty");
  if (hint == "stl") check_binary_stl_size(bytes, path);
  Assimp::Importer importer;
  const unsigned flags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices |
                         aiProcess_ValidateDataStructure;
  const aiScene* scene = nullptr;
  try {
    scene = importer.ReadFileFromMemory(bytes.data(), bytes.size(), flags, hint.c_str());
  } catch (const std::exception& e) {
    throw MeshFileError(path + ": cannot read the " + hint + " file: " + e.what());
  }
  if (!scene) throw MeshFileError(path + ": cannot read the " + hint + " file: " + assimp_error(importer, path, hint));
  if (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE)
    throw MeshFileError(path + ": cannot read the " + hint + " file: assimp marked the scene incomplete");
  TriangleMesh mesh;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* part = scene->mMeshes[m];
    const int base = mesh.node_count();
    for (unsigned v = 0; v < part->mNumVertices; ++v) {
      const aiVector3D& x = part->mVertices[v];
      mesh.nodes.push_back(metres_per_unit * Vec3(x.x, x.y, x.z));
    }
    for (unsigned f = 0; f < part->mNumFaces; ++f) {
      const aiFace& face = part->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines
      mesh.triangles.push_back({base + static_cast<int>(face.mIndices[0]), base + static_cast<int>(face.mIndices[1]),
                                base + static_cast<int>(face.mIndices[2])});
    }
  }
  if (mesh.triangles.empty()) throw MeshFileError(path + ": has no triangles");
  detail::finish_surface_mesh(mesh, path);
  return mesh;
}

}  // namespace fascia
