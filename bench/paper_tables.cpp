/// Rebuilds the configurations of the paper's Tables 2 and 3 (SPEC section 8) on its beam and
/// prints, per configuration, ms per implicit Euler step, the split between force evaluation,
/// assembly and solve, and the paper's figures beside ours (markdown).
///
/// A step is one linearised implicit Euler step (one Newton iteration) with 60 CG iterations on
/// the assembled matrix (or matrix-free with --matrix-free), the paper's model (no gauge
/// stabilisation, no Poisson modes, Shepard weights on the k nearest frames, StVK).
///
/// Usage: bench_paper_tables [--threads N] [--matrix-free] [--symmetric] [--table 2|3a|3b]

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "bench_util.hpp"
#include "fascia/forces/parallel_elasticity.hpp"
#include "fascia/validate/benchmark_scenes.hpp"

using namespace fascia;

namespace {

struct Row {
  const char* table;
  std::array<int, 3> frames;
  int points;
  int neighbours;
  double paper_cpu_ms;
  double paper_gpu_ms;  ///< 0: none
};

// Table 2 (CPU, one thread, Xeon W3520) and Table 3 (60 CG iterations, 4 neighbours; GTX 570).
const std::vector<Row> kRows = {
    {"2", {8, 3, 3}, 400, 4, 32.65, 0}, {"2", {8, 3, 3}, 400, 8, 45.42, 0},
    {"2", {8, 3, 3}, 400, 6, 55.15, 0}, {"2", {8, 3, 3}, 400, 10, 69.56, 0},
    {"2", {8, 3, 3}, 500, 4, 39.18, 0}, {"2", {8, 3, 3}, 864, 4, 43.42, 0},
    {"2", {8, 3, 3}, 1470, 4, 114.3, 0}, {"2", {8, 3, 3}, 2340, 4, 160.53, 0},
    {"2", {16, 3, 3}, 750, 4, 54.49, 0}, {"2", {32, 3, 3}, 750, 4, 56.64, 0},
    {"2", {20, 5, 5}, 750, 4, 58.5, 0}, {"2", {22, 6, 6}, 750, 4, 69.12, 0},
    {"3a", {8, 3, 3}, 360, 4, 34.84, 14.85}, {"3a", {8, 3, 3}, 800, 4, 78.42, 15.25},
    {"3a", {8, 3, 3}, 2600, 4, 251.77, 17.11}, {"3a", {8, 3, 3}, 6070, 4, 595.77, 23.39},
    {"3a", {8, 3, 3}, 12700, 4, 1228.8, 32.29}, {"3a", {8, 3, 3}, 16210, 4, 1561.8, 39.29},
    {"3a", {8, 3, 3}, 19990, 4, 1990.06, 43.12}, {"3a", {8, 3, 3}, 26750, 4, 2675.47, 53.09},
    {"3a", {8, 3, 3}, 34610, 4, 3468.54, 66.1},
    {"3b", {21, 5, 5}, 360, 4, 34.84, 14.85}, {"3b", {21, 5, 5}, 2600, 4, 251.77, 17.11},
    {"3b", {21, 5, 5}, 12700, 4, 1228.8, 32.29}, {"3b", {21, 5, 5}, 34610, 4, 3468.54, 66.1},
};

}  // namespace

int main(int argc, char** argv) {
  int threads = 0;
  LinearSolverKind solver = LinearSolverKind::CgAssembled;
  GeometricStiffness mode = GeometricStiffness::Off;
  std::string only_table;
  for (int k = 1; k < argc; ++k) {
    if (!std::strcmp(argv[k], "--threads") && k + 1 < argc) threads = std::atoi(argv[++k]);
    else if (!std::strcmp(argv[k], "--matrix-free")) solver = LinearSolverKind::CgMatrixFree;
    else if (!std::strcmp(argv[k], "--symmetric")) mode = GeometricStiffness::Symmetric;
    else if (!std::strcmp(argv[k], "--table") && k + 1 < argc) only_table = argv[++k];
    else {
      std::fprintf(stderr, "usage: %s [--threads N] [--matrix-free] [--symmetric] [--table 2|3a|3b]\n", argv[0]);
      return 2;
    }
  }
  set_kernel_threads(threads);
  std::printf("threads: %d, linear solver: %s, geometric stiffness: %s\n\n", kernel_threads(), to_string(solver),
              mode == GeometricStiffness::Off ? "off (the paper's K)" : "symmetric (exact Hessian)");
  std::printf("| table | frames | points | neighbours | DOF | ms/step | CPU ms/step | force | assembly | solve | CG it. | CG residual | paper CPU | paper GPU | vs paper CPU | vs paper GPU |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Row& row : kRows) {
    if (!only_table.empty() && only_table != row.table) continue;
    BeamBenchmark config;
    config.frames = row.frames;
    config.points = row.points;
    config.neighbours = row.neighbours;
    config.linear_solver = solver;
    config.geometric_stiffness = mode;
    const Model model = make_beam_benchmark(config);
    const bench::StepTiming t = bench::time_steps(model);
    const int points = model.bodies[0].points.size();
    char gpu[32] = "-", vs_gpu[32] = "-";
    if (row.paper_gpu_ms > 0) {
      std::snprintf(gpu, sizeof gpu, "%.2f", row.paper_gpu_ms);
      std::snprintf(vs_gpu, sizeof vs_gpu, "%.1fx", row.paper_gpu_ms / t.step_ms);
    }
    std::printf("| %s | %d | %d | %d | %d | %.3f | %.3f | %.3f | %.3f | %.3f | %d | %.1e%s | %.2f | %s | %.0fx | %s |\n",
                row.table, model.frame_count(), points, row.neighbours, model.dof_count(), t.step_ms, t.cpu_ms, t.force_ms,
                t.assembly_ms, t.solve_ms, t.cg_iterations, t.worst_linear_residual,
                t.worst_linear_residual > 1e-3 ? " (breaks down)" : "", row.paper_cpu_ms, gpu,
                row.paper_cpu_ms / t.step_ms, vs_gpu);
    std::fflush(stdout);
  }
  return 0;
}
