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

/// Loads and validates a scene file. Throws SceneError on any problem.
SceneSpec load_scene(const std::string& path);

/// Same, from text; `file_name` is used in messages (and as the base of relative paths).
SceneSpec load_scene_from_string(const std::string& yaml_text, const std::string& file_name);

}  // namespace fascia
