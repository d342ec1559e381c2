#pragma once
/// @file
/// Scenes of the validation cases, built as SceneSpecs (the same structure the YAML loader fills,
/// so they go through the same build_model and solvers as `fascia run`), and a runner that
/// measures one scene.

#include <array>
#include <string>

#include "fascia/scene/scene_spec.hpp"
#include "fascia/sim/simulation.hpp"

namespace fascia::validate {

/// A box beam along x from 0 to `length`, section `width` x `height` centred on the axis, frames
/// on a `grid`, clamped (all six DOF) at x = 0, under gravity (0, 0, -9.81) in `load_steps`
/// static steps (gravity's z component `gravity`), with a point probe "tip" at (length, 0, 0) and a frame probe "end" near it.
struct BeamScene {
  double length = 16.0, width = 0.5, height = 0.5;
  std::array<int, 3> grid = {25, 5, 5};
  std::string shape_function = "trilinear";
  int per_cell = 2;
  double young = 200e9, poisson = 0.3, mass = 31200.0;
  double gravity = -9.81;  ///< m/s^2, along z
  int load_steps = 1;
  int max_iterations = 50;
  double tolerance = 1e-10;
  LinearSolverKind linear_solver = LinearSolverKind::Ldlt;
  GeometricStiffness geometric_stiffness = GeometricStiffness::Symmetric;
};

SceneSpec beam_scene(const BeamScene& beam, const std::string& label);

/// The figures 6-7 steel cantilever (16 x 0.5 x 0.5 m, 31200 kg, E = 200 GPa, nu = 0.3).
BeamScene steel_cantilever(int nx, int ny, int nz);
/// The figure 8 beam (16 x 1 x 1 m, 5 kg, E = 40 kPa, nu = 0.3), gravity in 20 load steps.
BeamScene figure8_beam(int nx, int ny, int nz, const std::string& shape_function);

/// examples/NAME.yaml under the repository root.
SceneSpec load_example(const std::string& source_dir, const std::string& name);

/// One measured run: the simulation result, the model's DOF and integration-point counts.
struct Measured {
  RunResult result;
  int dofs = 0;
  int points = 0;
  int frames = 0;
  double wall_s = 0.0;  ///< model build and run (s)
  /// Displacement of the named probe; throws std::runtime_error if there is none.
  Vec3 probe(const std::string& name) const;
  const ProbeResult& probe_result(const std::string& name) const;
};

/// Builds the model and runs it with no output files. Throws std::runtime_error (with the
/// solver's message) when the run does not converge, since no number of a diverged run is
/// worth comparing.
Measured run_scene(const SceneSpec& spec);
/// Same, but returns a diverged run instead of throwing (for cases that report divergence).
Measured run_scene_allow_divergence(const SceneSpec& spec);

/// run_scene, memoised for the process under `key` (the same scene in several cases, e.g. the
/// figure 8 beams, runs once). The key must identify the scene.
const Measured& run_scene_cached(const std::string& key, const SceneSpec& spec);

/// "nx x ny x nz".
std::string grid_label(const std::array<int, 3>& grid);

}  // namespace fascia::validate
