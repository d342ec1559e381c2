#pragma once
/// @file
/// Adding shell bodies to a Model (one frame per mesh node, all six DOF free), their lumped
/// inertia, dead pressure loads, and the scene entry point (body `model: shell`).

#include <string>
#include <vector>

#include "fascia/model/model.hpp"
#include "fascia/scene/scene_spec.hpp"
#include "fascia/shell/shell_body.hpp"

namespace fascia {

/// Adds the shell body (from make_shell_body): one frame per node, at the node, identity rest
/// orientation; the output surface is the triangle mesh (weight 1 on each node's frame).
int add_shell_body(Model& model, const std::string& name, const Primitive& geometry, ShellBody shell);

/// Adds the shell node masses and rotational inertias of every shell body to `inertia` (called
/// by compute_frame_inertia).
void add_shell_inertia(const Model& model, std::vector<FrameInertia>& inertia);

/// Consistent nodal forces of a uniform dead pressure p (Pa) along each triangle's rest normal
/// \f$n = (\bar x_1 - \bar x_0) \times (\bar x_2 - \bar x_0) / |\cdot|\f$: \f$p A_e n / 3\f$ on each of its
/// nodes (exact for the linear interpolation of a constant load), appended to model.frame_forces.
void add_shell_pressure(Model& model, int body, double pressure);

/// The body of a scene entry with `model: shell`: mesh from `mesh: {grid: [nx, ny]}` over a sheet
/// geometry or `mesh: {file, unit}`; errors name the scene file, line and key.
void add_shell_scene_body(Model& model, BodySpec spec);

/// Skinning of rest points on a shell: each point on its nearest node's frame, weight 1,
/// \f$\bar l = \bar p - \bar x_a\f$ (the point moves rigidly with the node).
SkinningTable shell_skin_points(const Model& model, int body, const std::vector<Vec3>& points);

}  // namespace fascia
