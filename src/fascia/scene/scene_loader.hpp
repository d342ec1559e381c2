#pragma once
/// @file
/// Reading scene files (YAML) into a validated SceneSpec.

#include <stdexcept>
#include <string>

#include "fascia/scene/scene_spec.hpp"

namespace fascia {

/// Any problem with a scene: the message names the file, the line and the key,
/// as "scene.yaml:12: bodies[0].material.poisson: must lie in (-1, 0.5), got 0.5".
class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Throws a SceneError located at `where`.
[[noreturn]] void throw_scene_error(const SourceLocation& where, const std::string& what);

/// read() (a mesh file reader), its std::invalid_argument turned into a SceneError at the
/// scene's `file` key under `mesh` (its message names the mesh file and line).
template <class Read>
auto read_scene_mesh_file(const SourceLocation& mesh, Read&& read) -> decltype(read()) {
  try {
    return read();
  } catch (const std::invalid_argument& e) {
    SourceLocation where = mesh;
    where.key += ".file";
    throw_scene_error(where, e.what());
  }
}

/// Loads and validates a scene file. Throws SceneError on any problem.
SceneSpec load_scene(const std::string& path);

/// Same, from text; `file_name` is used in messages (and as the base of relative paths).
SceneSpec load_scene_from_string(const std::string& yaml_text, const std::string& file_name);

}  // namespace fascia
