// The CUDA backend on the device against the CPU path. Skipped, saying why, when fascia_cuda
// was not built or no CUDA device is present.

#include <gtest/gtest.h>

#include <random>

#include "fascia/solve/mechanical_system.hpp"
#include "gpu/gpu_test_support.hpp"
#include "util/tolerance.hpp"

#if defined(FASCIA_HAVE_CUDA)
#include "fascia/gpu/gpu_backend.hpp"
#endif

namespace fascia {
namespace {

using test::relative_difference;

constexpr double kDeviceTolerance = 1e-10;

#if defined(FASCIA_HAVE_CUDA)
#define FASCIA_REQUIRE_DEVICE()                                   \
  do {                                                            \
    std::string why;                                              \
    if (!cuda_device_available(&why)) GTEST_SKIP() << why;        \
  } while (0)
#else
#define FASCIA_REQUIRE_DEVICE() GTEST_SKIP() << "no CUDA device: the CUDA backend (fascia_cuda) was not built"
#endif

void compare_gradient_and_stiffness(const Model& model, const State& state) {
#if defined(FASCIA_HAVE_CUDA)
  MechanicalSystem system(model);
  system.set_state(state);
  VecX g_cpu, g;
  const double pi_cpu = system.gradient(1.0, g_cpu);
  GpuSimulation gpu(model);
  gpu.upload(state);
  const double pi = gpu.gradient(g);
  EXPECT_LT(relative_difference(g, g_cpu), kDeviceTolerance);
  EXPECT_NEAR(pi, pi_cpu, kDeviceTolerance * std::abs(pi_cpu));
  std::mt19937 rng(17);
  VecX x(model.dof_count());
  for (int k = 0; k < x.size(); ++k) x[k] = test::random_vector(rng)[0];
  for (const GeometricStiffness mode : {GeometricStiffness::Off, GeometricStiffness::Symmetric}) {
    VecX y_cpu, y;
    system.apply_stiffness(1.0, mode, x, y_cpu);
    gpu.apply_stiffness(mode, x, y);
    EXPECT_LT(relative_difference(y, y_cpu), kDeviceTolerance) << "mode " << static_cast<int>(mode);
  }
#else
  (void)model;
  (void)state;
#endif
}

/// An unconverged CG iterate amplifies round-off (tests/gpu/test_gpu_math.cpp, beam test):
/// steps whose 60 iterations stop short of the tolerance are compared at this level.
constexpr double kCgRoundoff = 1e-5;

void compare_step(const Model& model, const State& start, double tolerance = kDeviceTolerance) {
#if defined(FASCIA_HAVE_CUDA)
  const State cpu = test::cpu_step(model, start);
  GpuSimulation gpu(model);
  gpu.upload(start);
  const int iterations = model.solver.linear_max_iterations;
  const GpuStepTimings t = gpu.step(iterations);
  EXPECT_GT(t.cg_iterations, 0);
  EXPECT_LE(t.cg_iterations, iterations);
  State out;
  gpu.download(out);
  EXPECT_LT(test::step_difference(start, out, cpu, model.solver.dt), tolerance);
  EXPECT_NEAR(out.time, cpu.time, 1e-15);
#else
  (void)model;
  (void)start;
  (void)tolerance;
#endif
}

TEST(GpuDevice, AvailabilityIsReportedWithoutThrowing) {
#if defined(FASCIA_HAVE_CUDA)
  std::string why;
  const bool available = cuda_device_available(&why);
  if (!available) {
    EXPECT_NE(why.find("no CUDA device"), std::string::npos) << why;
    EXPECT_THROW(GpuSimulation{test::table3_beam(2)}, std::runtime_error);
    GTEST_SKIP() << why;
  }
#else
  GTEST_SKIP() << "no CUDA device: the CUDA backend (fascia_cuda) was not built";
#endif
}

TEST(GpuDevice, GradientAndStiffnessMatchTheCpuOnRandomModels) {
  FASCIA_REQUIRE_DEVICE();
  for (int seed = 1; seed <= 3; ++seed) {
    std::mt19937 rng(seed);
    const Model model = test::random_supported_model(rng, 5, 7);
    compare_gradient_and_stiffness(model, test::random_moving_state(model, rng));
  }
}

TEST(GpuDevice, GradientAndStiffnessMatchTheCpuOnTheBeam) {
  FASCIA_REQUIRE_DEVICE();
  std::mt19937 rng(5);
  const Model model = test::table3_beam(3);
  State state = make_rest_state(model);
  for (int i = 0; i < state.frame_count(); ++i) state.displacement[i] = test::random_vector(rng, 1e-4);
  compare_gradient_and_stiffness(model, state);
}

TEST(GpuDevice, ImplicitEulerStepMatchesTheCpuOnRandomModels) {
  FASCIA_REQUIRE_DEVICE();
  for (int seed = 1; seed <= 3; ++seed) {
    std::mt19937 rng(seed);
    Model model = test::random_supported_model(rng, 5, 8);
    test::set_linearised_cg(model, 60, 0.5, 0.01);
    compare_step(model, test::random_moving_state(model, rng));
  }
}

TEST(GpuDevice, ImplicitEulerStepsMatchTheCpuOnTheBeam) {
  FASCIA_REQUIRE_DEVICE();
  Model model = test::table3_beam(2);
  model.solver.rayleigh_mass = 0.1;
  model.solver.rayleigh_stiffness = 1e-4;
  for (const int iterations : {60, 2000}) {  // 2000: CG runs to its tolerance 1e-12
    model.solver.linear_max_iterations = iterations;
    State state = make_rest_state(model);
    for (int step = 0; step < 3; ++step) {
      compare_step(model, state, iterations < 100 && step > 0 ? kCgRoundoff : kDeviceTolerance);
      state = test::cpu_step(model, state);
    }
  }
}

}  // namespace
}  // namespace fascia

namespace fascia {
namespace {

/// The benchmark's beam is badly conditioned (test_gpu_math.cpp): operators to round-off, a step
/// within 10 x the spread of the CPU's own two CG storages.
TEST(GpuDevice, BenchmarkBeamAgreesWithTheCpuAsWellAsTheCpuWithItself) {
  FASCIA_REQUIRE_DEVICE();
#if defined(FASCIA_HAVE_CUDA)
  Model model = test::benchmark_beam(2600);
  std::mt19937 rng(3);
  State moved = make_rest_state(model);
  for (Vec3& u : moved.displacement) u = test::random_vector(rng, 1e-4);
  compare_gradient_and_stiffness(model, moved);
  const State rest = make_rest_state(model);
  const State cpu_free = test::cpu_step(model, rest);
  model.solver.linear_solver = LinearSolverKind::CgAssembled;
  const State cpu_assembled = test::cpu_step(model, rest);
  GpuSimulation gpu(model);
  gpu.upload(rest);
  EXPECT_EQ(gpu.step(0).cg_iterations, 60);
  State out;
  gpu.download(out);
  const double spread = test::step_difference(rest, cpu_free, cpu_assembled, model.solver.dt);
  EXPECT_LT(test::step_difference(rest, out, cpu_assembled, model.solver.dt), 10.0 * std::max(spread, kDeviceTolerance))
      << "CPU matrix-free vs assembled: " << spread;
#endif
}

}  // namespace
}  // namespace fascia
