#pragma once
/// @file
/// The paper's benchmark beam (SPEC section 8, Tables 2 and 3; the paper does not give its
/// material, so this is the soft beam of its figure 8: 16 x 1 x 1 m, 5 kg, E = 40 kPa, nu = 0.3),
/// built directly as a Model so that any number of integration points can be asked for. It hangs
/// under gravity, clamped at x = 0, with frames on a grid,
/// Shepard shape functions on the k nearest frames, and integration points on a cell-centred
/// lattice of equal volumes (so they partition the beam exactly). The solver is one linearised
/// implicit Euler step (dt = 0.01 s, one Newton iteration) with a fixed number of CG iterations.

#include <array>
#include <string>

#include "fascia/model/model.hpp"

namespace fascia {

struct BeamBenchmark {
  std::array<int, 3> frames = {8, 3, 3};  ///< frame grid (8 x 3 x 3 = the 72 frames of Table 2)
  int points = 400;                       ///< integration points asked for (the lattice gets close)
  int neighbours = 4;                     ///< Shepard: nearest frames per point
  int cg_iterations = 60;                 ///< fixed CG iterations per step (Table 3)
  LinearSolverKind linear_solver = LinearSolverKind::CgAssembled;  ///< Cg (storage by size), CgAssembled, CgMatrixFree, Ldlt
  /// The paper's model: no gauge stabilisation (the paper has none). Our default is 1e-7.
  double gauge_stabilization = 0.0;
  /// Off: the paper's K (material part, positive semi-definite). Symmetric (our default
  /// elsewhere) adds the geometric stiffness, which prestress can make indefinite along the
  /// gauge modes of an unstabilised model: CG then stops at the first direction of negative
  /// curvature, which would flatter the timings.
  GeometricStiffness geometric_stiffness = GeometricStiffness::Off;
};

/// The lattice used for `points`: nx x ny x nz cells over the beam with nx / ny ~ 16 (the beam's
/// aspect ratio) and nx ny nz as close to `points` as the shape allows.
std::array<int, 3> beam_point_lattice(int points);

/// Builds the beam model of a benchmark configuration.
Model make_beam_benchmark(const BeamBenchmark& config);

}  // namespace fascia
