/// Scale: ms per implicit Euler step (one Newton iteration, 60 assembled-CG iterations, the
/// paper's model) against the number of integration points (72-frame beam, 4 neighbours, up to
/// 10^6 points) and against the number of neighbours (20,000 points). Writes CSV
/// (kind,points,neighbours,frames,ms,force,assembly,solve) to stdout; plot it with
/// scripts/plot_scaling.py.
///
/// Usage: bench_scaling [--threads N] [--max-points N]

#include <cmath>
#include <cstdio>
#include <cstring>

#include "bench_util.hpp"
#include "fascia/forces/parallel_elasticity.hpp"
#include "fascia/validate/benchmark_scenes.hpp"

using namespace fascia;

namespace {

void run(const char* kind, std::array<int, 3> frames, int points, int neighbours) {
  BeamBenchmark config;
  config.frames = frames;
  config.points = points;
  config.neighbours = neighbours;
  const Model model = make_beam_benchmark(config);
  const bench::StepTiming t = bench::time_steps(model, 3, 0.3);
  std::printf("%s,%d,%d,%d,%.4f,%.4f,%.4f,%.4f\n", kind, model.bodies[0].points.size(), neighbours, model.frame_count(),
              t.step_ms, t.force_ms, t.assembly_ms, t.solve_ms);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  int threads = 0, max_points = 1000000;
  for (int k = 1; k < argc; ++k) {
    if (!std::strcmp(argv[k], "--threads") && k + 1 < argc) threads = std::atoi(argv[++k]);
    else if (!std::strcmp(argv[k], "--max-points") && k + 1 < argc) max_points = std::atoi(argv[++k]);
    else {
      std::fprintf(stderr, "usage: %s [--threads N] [--max-points N]\n", argv[0]);
      return 2;
    }
  }
  set_kernel_threads(threads);
  std::fprintf(stderr, "threads: %d\n", kernel_threads());
  std::printf("kind,points,neighbours,frames,ms,force,assembly,solve\n");
  for (double p = 1000; p <= max_points * 1.0001; p *= std::sqrt(10.0)) run("points", {8, 3, 3}, static_cast<int>(p), 4);
  for (int n : {4, 6, 8, 10, 12, 16, 20}) run("neighbours", {8, 3, 3}, 20000, n);
  return 0;
}
