/// The machine's limits, measured, to say how close the kernels come to them: memory bandwidth
/// (a STREAM-like triad a[i] = b[i] + s c[i] on arrays far larger than the caches, all threads)
/// and double-precision arithmetic rate (independent fused multiply-adds on registers, all
/// threads, vectorised by the compiler).
///
/// Usage: bench_machine [--threads N]

#include <chrono>
#include <cstdio>
#include <cstring>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "fascia/forces/parallel_elasticity.hpp"

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double triad_gb_per_s() {
  const std::size_t n = 1 << 25;  // 3 x 256 MiB
  std::vector<double> a(n), b(n, 1.0), c(n, 2.0);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) a[i] = 0.0;  // first touch by the threads that use them
  double best = 0.0;
  for (int rep = 0; rep < 5; ++rep) {
    const auto t0 = std::chrono::steady_clock::now();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) a[i] = b[i] + 0.5 * c[i];
    const double t = seconds_since(t0);
    best = std::max(best, 3.0 * 8.0 * n / t / 1e9);
  }
  std::printf("(triad check %.1f)\n", a[n / 2]);
  return best;
}

double fma_gflops() {
  constexpr int kLanes = 64;  // independent accumulators: enough to hide FMA latency
  const long iterations = 20000000;
  double total = 0.0, best = 0.0;
  for (int rep = 0; rep < 3; ++rep) {
    const auto t0 = std::chrono::steady_clock::now();
    int threads = 1;
#pragma omp parallel reduction(+ : total)
    {
#ifdef _OPENMP
#pragma omp single
      threads = omp_get_num_threads();
#endif
      double x[kLanes], y = 1.0000001, z = 1e-9;
      for (int k = 0; k < kLanes; ++k) x[k] = k;
      for (long it = 0; it < iterations; ++it)
#pragma omp simd
        for (int k = 0; k < kLanes; ++k) x[k] = x[k] * y + z;
      for (int k = 0; k < kLanes; ++k) total += x[k];
    }
    const double t = seconds_since(t0);
    best = std::max(best, 2.0 * kLanes * iterations * threads / t / 1e9);
  }
  std::printf("(fma check %.3g)\n", total);
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  int threads = 0;
  for (int k = 1; k < argc; ++k)
    if (!std::strcmp(argv[k], "--threads") && k + 1 < argc) threads = std::atoi(argv[++k]);
  fascia::set_kernel_threads(threads);
  std::printf("threads: %d\n", fascia::kernel_threads());
  std::printf("memory bandwidth (triad): %.1f GB/s\n", triad_gb_per_s());
  std::printf("arithmetic (FMA, double): %.1f GFLOP/s\n", fma_gflops());
  return 0;
}
