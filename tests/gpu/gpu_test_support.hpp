#pragma once
/// @file
/// Models, states and comparisons shared by the CUDA backend's tests.

#include <gtest/gtest.h>

#include <random>

#include "gpu/gpu_scenes.hpp"
#include "fascia/math/rotation.hpp"
#include "fascia/validate/benchmark_scenes.hpp"
#include "fascia/builders/build_model.hpp"
#include "fascia/solve/implicit_euler.hpp"
#include "util/random_model.hpp"

namespace fascia::test {

/// Solver options of the comparisons: one linearised implicit Euler step, matrix-free CG.
inline void set_linearised_cg(Model& model, int cg_iterations, double alpha, double beta) {
  SolverOptions& o = model.solver;
  o.kind = SolverKind::ImplicitEuler;
  o.dt = 0.01;
  o.steps = 10;
  o.max_iterations = 1;
  o.linear_solver = LinearSolverKind::CgMatrixFree;
  o.linear_max_iterations = cg_iterations;
  o.linear_tolerance = 1e-12;
  o.rayleigh_mass = alpha;
  o.rayleigh_stiffness = beta;
}

/// A random model (partition of unity) the backend supports: no gauge stabilisation, gravity,
/// a frame force, frame 0 clamped, frame 1 translated in x over the run.
inline Model random_supported_model(std::mt19937& rng, int frames, int points) {
  Model model = random_model(rng, frames, points, true, 1000.0, 0.3);
  for (Body& b : model.bodies) b.gauge_stabilization = 0.0;
  model.gravity = Vec3(0.0, 0.0, -9.81);
  model.frame_forces.push_back({frames - 1, Vec3(0.3, -0.2, 0.1)});
  Constraint fix;
  fix.frames = {0};
  model.constraints.push_back(fix);
  Constraint move;
  move.kind = ConstraintKind::Translate;
  move.frames = {1};
  move.dofs = {true, false, false, false, false, false};
  move.translation = Vec3(0.05, 0.0, 0.0);
  model.constraints.push_back(move);
  set_linearised_cg(model, 60, 0.0, 0.0);
  return model;
}

/// A deformed, moving state of `model`.
inline State random_moving_state(const Model& model, std::mt19937& rng) {
  State s = random_state(model, rng, 0.05, 0.3);
  s.velocity = VecX::Zero(model.dof_count());
  for (int k = 0; k < s.velocity.size(); ++k) s.velocity[k] = 0.2 * random_vector(rng)[0];
  s.time = 0.02;
  return s;
}

/// The Table 3 beam with `per_cell`^3 points per cell.
inline Model table3_beam(int per_cell) { return build_model(gpu::table3_beam_spec(per_cell)); }

/// The benchmark beam of validate/benchmark_scenes.hpp (the paper's K, exactly 60 CG iterations),
/// with the matrix-free CG on the CPU too.
inline Model benchmark_beam(int points) {
  BeamBenchmark config;
  config.points = points;
  config.linear_solver = LinearSolverKind::CgMatrixFree;
  return make_beam_benchmark(config);
}

/// The CPU's step: ImplicitEuler with the model's options (linearised, matrix-free CG).
inline State cpu_step(const Model& model, const State& start) {
  State s = start;
  ImplicitEuler euler(model);
  euler.step(s);
  return s;
}

/// Below this rotation (rad) of a step, orientations are compared absolutely: a unit quaternion
/// carries 1e-16 of round-off, which a tiny rotation would turn into a large relative error
/// (the rotation itself is checked through the angular velocity).
inline constexpr double kRotationFloor = 1e-3;

/// Relative difference of two end-of-step states from the same start: velocities relative to
/// the velocity, positions relative to the step's motion, orientations relative to the step's
/// rotation (or to kRotationFloor).
inline double step_difference(const State& start, const State& a, const State& b, double h) {
  const double v_scale = std::max(b.velocity.norm(), 1e-300);
  double worst = (a.velocity - b.velocity).norm() / v_scale;
  double du = 0.0, dq = 0.0, move = 0.0, turn = 0.0;
  for (int i = 0; i < start.frame_count(); ++i) {
    du += (a.displacement[i] - b.displacement[i]).squaredNorm();
    move += (b.displacement[i] - start.displacement[i]).squaredNorm();
    dq += rotation_vector_from_quat(a.orientation[i] * b.orientation[i].conjugate()).squaredNorm();
    turn += rotation_vector_from_quat(b.orientation[i] * start.orientation[i].conjugate()).squaredNorm();
  }
  worst = std::max(worst, std::sqrt(du) / std::max(std::sqrt(move), 1e-300));
  worst = std::max(worst, std::sqrt(dq) / std::max(std::sqrt(turn), kRotationFloor));
  (void)h;
  return worst;
}

}  // namespace fascia::test
