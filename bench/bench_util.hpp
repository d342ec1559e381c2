#pragma once
/// @file
/// Timing of implicit Euler steps on benchmark models: a warm-up step, then steps until both a
/// minimum count and a minimum wall time are reached; mean ms per step and its split.

#include <chrono>
#include <cstdio>
#include <ctime>
#include <algorithm>
#include <string>

#include "fascia/model/state.hpp"
#include "fascia/solve/implicit_euler.hpp"

namespace fascia::bench {

struct StepTiming {
  int steps = 0;
  double step_ms = 0.0;
  double cpu_ms = 0.0;  ///< process CPU time per step, all threads (on a loaded machine, wall time is not)
  double force_ms = 0.0;
  double assembly_ms = 0.0;
  double solve_ms = 0.0;
  int cg_iterations = 0;  ///< of the last step
  /// Largest relative residual of the linear solves over the timed steps: a value near or above
  /// 1 means CG broke down (a singular or indefinite system) and the step is not meaningful.
  double worst_linear_residual = 0.0;
};

inline StepTiming time_steps(const Model& model, int min_steps = 5, double min_seconds = 0.5) {
  ImplicitEuler integrator(model);
  State state = make_rest_state(model);
  integrator.step(state);  // warm-up: first-touch of the workspace, thread start
  StepTiming t;
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  double elapsed = 0.0;
  while (t.steps < min_steps || elapsed < min_seconds) {
    const auto s0 = std::chrono::steady_clock::now();
    const StepReport r = integrator.step(state);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - s0).count();
    t.step_ms += ms;
    t.force_ms += r.force_ms;
    t.assembly_ms += r.assembly_ms;
    t.solve_ms += r.solve_ms;
    t.cg_iterations = r.linear_iterations;
    t.worst_linear_residual = std::max(t.worst_linear_residual, r.worst_linear_residual);
    ++t.steps;
    elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  t.cpu_ms = 1000.0 * static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC / t.steps;
  t.step_ms /= t.steps;
  t.force_ms /= t.steps;
  t.assembly_ms /= t.steps;
  t.solve_ms /= t.steps;
  return t;
}

}  // namespace fascia::bench
