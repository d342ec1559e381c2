// Table 3 of the paper on the CUDA backend: the 16 x 0.5 x 0.5 m steel beam with 72 frames and
// Shepard weights on 4 neighbours (make_beam_benchmark, the paper's K: geometric stiffness off),
// one linearised implicit Euler step with 60 CG iterations, ms per step on the GPU
// (GpuSimulation, matrix-free) and on the CPU of the same machine (ImplicitEuler with the CPU's
// fast path: threaded kernels, CG on the assembled matrix unless --cpu-solver says otherwise),
// for the paper's point counts 360 .. 34610 and 10^6. Plain main, prints a table.
//
// Usage: gpu_bench [--steps N] [--cpu-seconds S] [--cpu-max-points P] [--max-points P]
//                  [--cpu-solver cg_assembled|cg_matrix_free|cg] [--out FILE]

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "fascia/gpu/gpu_backend.hpp"
#include "fascia/forces/parallel_elasticity.hpp"
#include "fascia/math/rotation.hpp"
#include "fascia/validate/benchmark_scenes.hpp"
#include "fascia/solve/implicit_euler.hpp"

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

/// Below this rotation (rad) orientations are compared absolutely (quaternion round-off 1e-16).
constexpr double kRotationFloor = 1e-3;

/// Largest relative difference of two end-of-step states from the same start (velocities, and
/// positions / orientations relative to the step's motion).
double step_difference(const fascia::State& start, const fascia::State& a, const fascia::State& b) {
  using namespace fascia;
  double worst = (a.velocity - b.velocity).norm() / std::max(b.velocity.norm(), 1e-300);
  double du = 0.0, move = 0.0, dq = 0.0, turn = 0.0;
  for (int i = 0; i < start.frame_count(); ++i) {
    du += (a.displacement[i] - b.displacement[i]).squaredNorm();
    move += (b.displacement[i] - start.displacement[i]).squaredNorm();
    dq += rotation_vector_from_quat(a.orientation[i] * b.orientation[i].conjugate()).squaredNorm();
    turn += rotation_vector_from_quat(b.orientation[i] * start.orientation[i].conjugate()).squaredNorm();
  }
  worst = std::max(worst, std::sqrt(du) / std::max(std::sqrt(move), 1e-300));
  return std::max(worst, std::sqrt(dq) / std::max(std::sqrt(turn), kRotationFloor));
}

struct Row {
  int points = 0;
  double gpu_ms = 0.0;
  int gpu_steps = 0;
  int cg_iterations = 0;
  double cpu_ms = -1.0;
  int cpu_steps = 0;
  double first_step_difference = -1.0;
  std::string note;
};

}  // namespace

int main(int argc, char** argv) {
  int steps = 20;
  double cpu_seconds = 8.0;
  long cpu_max_points = 2000000;
  std::string cpu_solver = "cg_assembled";
  long max_points = 2000000;
  std::string out_file;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    auto next = [&]() -> std::string {
      if (k + 1 >= argc) {
        std::cerr << "missing value after " << a << "\n";
        std::exit(2);
      }
      return argv[++k];
    };
    if (a == "--steps") steps = std::stoi(next());
    else if (a == "--cpu-seconds") cpu_seconds = std::stod(next());
    else if (a == "--cpu-max-points") cpu_max_points = std::stol(next());
    else if (a == "--max-points") max_points = std::stol(next());
    else if (a == "--cpu-solver") cpu_solver = next();
    else if (a == "--out") out_file = next();
    else {
      std::cerr << "usage: gpu_bench [--steps N] [--cpu-seconds S] [--cpu-max-points P] [--max-points P] [--cpu-solver S] [--out FILE]\n";
      return 2;
    }
  }
  std::string why;
  if (!fascia::cuda_device_available(&why)) {
    std::cerr << "gpu_bench: " << why << "\n";
    return 1;
  }
  // The paper's Table 3 point counts, then 10^6.
  const std::vector<int> point_counts = {360, 800, 2600, 6070, 12700, 16210, 19990, 26750, 34610, 1000000};
  const int cg_iterations = 60;
  const int warmup = 3;
  std::vector<Row> rows;
  double cpu_ms_per_point = 0.0;  // from the largest CPU measurement, for the estimate column
  for (const int asked : point_counts) {
    if (asked > max_points) continue;
    Row row;
    const auto built = Clock::now();
    fascia::BeamBenchmark config;
    config.points = asked;
    config.cg_iterations = cg_iterations;
    config.linear_solver = fascia::linear_solver_kind(cpu_solver).value();
    const fascia::Model model = fascia::make_beam_benchmark(config);
    const double build_ms = ms_since(built);
    row.points = 0;
    for (const auto& b : model.bodies) row.points += b.points.size();
    const fascia::State rest = fascia::make_rest_state(model);

    // GPU: warm-up, then `steps` timed steps (each step waits for the device).
    fascia::GpuSimulation gpu(model);
    gpu.upload(rest);
    gpu.step(cg_iterations);
    fascia::State gpu_first;
    gpu.download(gpu_first);
    for (int k = 1; k < warmup; ++k) gpu.step(cg_iterations);
    const auto g0 = Clock::now();
    for (int k = 0; k < steps; ++k) row.cg_iterations = gpu.step(cg_iterations).cg_iterations;
    row.gpu_ms = ms_since(g0) / steps;
    row.gpu_steps = steps;

    // CPU: the same step with ImplicitEuler; as many steps as fit in cpu_seconds (at least 2
    // after the first, untimed one, at most `steps`).
    if (row.points <= cpu_max_points) {
      fascia::ImplicitEuler euler(model);
      fascia::State s = rest;
      euler.step(s);
      row.first_step_difference = step_difference(rest, gpu_first, s);
      const auto c0 = Clock::now();
      while (row.cpu_steps < steps && (row.cpu_steps < 2 || ms_since(c0) < 1000.0 * cpu_seconds)) {
        euler.step(s);
        ++row.cpu_steps;
      }
      row.cpu_ms = ms_since(c0) / row.cpu_steps;
      cpu_ms_per_point = row.cpu_ms / row.points;
    } else {
      std::ostringstream note;
      note << "CPU not run (> " << cpu_max_points << " points); linear estimate " << cpu_ms_per_point * row.points
           << " ms";
      row.note = note.str();
    }
    std::cout << "  " << row.points << " points (model built in " << build_ms << " ms), GPU "
              << row.gpu_ms << " ms/step, CPU " << row.cpu_ms << " ms/step over " << row.cpu_steps
              << " steps, first-step difference " << row.first_step_difference << std::endl;
    rows.push_back(row);
  }

  std::ostringstream table;
  char buf[512];
  table << "Table 3 beam (16 x 0.5 x 0.5 m steel, 72 frames, shepard 4 neighbours, geometric stiffness off),\n"
        << "one linearised implicit Euler step with " << cg_iterations << " CG iterations (block Jacobi), dt 0.01 s, "
        << "double precision.\nGPU: GpuSimulation (matrix-free), mean over " << steps << " steps after " << warmup
        << " warm-up steps; CPU: ImplicitEuler (" << cpu_solver << ", " << fascia::kernel_threads()
        << " kernel threads), mean over the steps that fit in " << cpu_seconds << " s.\n"
        << "diff: largest relative difference GPU vs CPU after the first step from rest (60 CG iterations on a\n"
        << "badly conditioned system amplify round-off; test_gpu checks agreement on well-conditioned cases).\n\n";
  std::snprintf(buf, sizeof buf, "%9s %12s %10s %12s %9s %9s %11s  %s\n", "points", "GPU ms/step",
                "CG iters", "CPU ms/step", "CPU steps", "speed-up", "diff", "note");
  table << buf;
  for (const Row& r : rows) {
    const double speedup = r.cpu_ms > 0.0 ? r.cpu_ms / r.gpu_ms : 0.0;
    std::snprintf(buf, sizeof buf, "%9d %12.3f %10d %12.3f %9d %9.2f %11.2e  %s\n", r.points, r.gpu_ms,
                  r.cg_iterations, r.cpu_ms, r.cpu_steps, speedup, r.first_step_difference, r.note.c_str());
    table << buf;
  }
  std::cout << "\n" << table.str();
  if (!out_file.empty()) std::ofstream(out_file) << table.str();
  // The correctness gate is test_gpu; this benchmark's beam is badly conditioned (at a few hundred
  // points the CPU's own CG storages disagree by O(1) after 60 iterations), so the difference is
  // reported, and only a non-finite state fails the run.
  for (const Row& r : rows)
    if (!(r.first_step_difference < 1e300)) {
      std::cerr << "gpu_bench: non-finite GPU or CPU state at " << r.points << " points\n";
      return 1;
    }
  return 0;
}
