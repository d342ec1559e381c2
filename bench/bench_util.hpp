#pragma once
/// @file
/// Timing of implicit Euler steps on benchmark models: a warm-up step, then steps until both a
/// minimum count and a minimum wall time are reached; mean ms per step and its split.

#include <chrono>
#include <cstdio>
#include <string>

#include "fascia/model/state.hpp"
#include "fascia/solve/implicit_euler.hpp"

namespace fascia::bench {

struct StepTiming {
  int steps = 0;
  double step_ms = 0.0;
  double force_ms = 0.0;
  double assembly_ms = 0.0;
  double solve_ms = 0.0;
  int cg_iterations = 0;  ///< of the last step
};

inline StepTiming time_steps(const Model& model, int min_steps = 5, double min_seconds = 0.5) {
  ImplicitEuler integrator(model);
  State state = make_rest_state(model);
  integrator.step(state);  // warm-up: first-touch of the workspace, thread start
  StepTiming t;
  const auto start = std::chrono::steady_clock::now();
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
    ++t.steps;
    elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  t.step_ms /= t.steps;
  t.force_ms /= t.steps;
  t.assembly_ms /= t.steps;
  t.solve_ms /= t.steps;
  return t;
}

}  // namespace fascia::bench
