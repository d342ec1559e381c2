#pragma once
/// @file
/// SceneSpec -> Model: frames on grids (or listed), shape functions, integration points, masses,
/// constraints, loads and probes. Errors that only show once the model takes shape (a region
/// that selects no frame, a point outside its body) are SceneErrors naming file, line and key.

#include "fascia/model/model.hpp"
#include "fascia/scene/scene_spec.hpp"

namespace fascia {

Model build_model(const SceneSpec& spec);

/// Rest-space frames of body b inside the region (boundary included).
std::vector<int> frames_in_region(const Model& model, int body, const RegionSpec& region);

}  // namespace fascia
