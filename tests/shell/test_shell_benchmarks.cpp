/// @file
/// Shell benchmarks (validate/shell_benchmarks.hpp): square plates under pressure against
/// Kirchhoff theory, converging with the mesh, and the Scordelis-Lo roof against 0.3024; plus
/// the example scene examples/shell_plate.yaml against Kirchhoff.

#include <gtest/gtest.h>

#include <cmath>

#include "fascia/scene/scene_loader.hpp"
#include "fascia/builders/build_model.hpp"
#include "fascia/sim/simulation.hpp"
#include "fascia/validate/shell_benchmarks.hpp"

namespace fascia {
namespace {

using validate::PlateSupport;

/// Acceptance of the benchmarks (the brief): 2 % on the finest mesh of each test.
constexpr double kBenchmarkTolerance = 0.02;

TEST(ShellBenchmarks, ClampedPlateConvergesToKirchhoff) {
  double previous = INFINITY;
  for (int n : {4, 8, 16}) {
    const validate::ShellBenchmarkResult r = validate::shell_plate(n, PlateSupport::Clamped);
    ASSERT_TRUE(r.converged) << n;
    SCOPED_TRACE(::testing::Message() << n << " x " << n << ": w = " << r.value << ", Kirchhoff " << r.reference);
    EXPECT_LT(std::abs(r.error()), previous);
    previous = std::abs(r.error());
  }
  EXPECT_LT(previous, kBenchmarkTolerance);
}

TEST(ShellBenchmarks, SimplySupportedPlateConvergesToKirchhoff) {
  double previous = INFINITY;
  for (int n : {4, 8, 16}) {
    const validate::ShellBenchmarkResult r = validate::shell_plate(n, PlateSupport::SimplySupported);
    ASSERT_TRUE(r.converged) << n;
    SCOPED_TRACE(::testing::Message() << n << " x " << n << ": w = " << r.value << ", Kirchhoff " << r.reference);
    EXPECT_LT(std::abs(r.error()), previous);
    previous = std::abs(r.error());
  }
  EXPECT_LT(previous, kBenchmarkTolerance);
}

TEST(ShellBenchmarks, ScordelisLoRoofConvergesTo03024) {
  // The CST membrane converges from below, slowly (measured: -12.6 % at 8 x 8, -4.3 % at 16 x 16).
  double previous = INFINITY;
  validate::ShellBenchmarkResult r;
  for (int n : {8, 16, 32}) {
    r = validate::scordelis_lo(n);
    ASSERT_TRUE(r.converged) << n;
    SCOPED_TRACE(::testing::Message() << n << " x " << n << " quarter: w = " << r.value);
    EXPECT_LT(r.value, r.reference);
    EXPECT_LT(std::abs(r.error()), previous);
    previous = std::abs(r.error());
  }
  EXPECT_LT(previous, kBenchmarkTolerance);
}

TEST(ShellBenchmarks, ExamplePlateMatchesKirchhoff) {
  // examples/shell_plate.yaml: 1 x 1 m, t = 1 cm, E = 200 GPa, nu = 0.3, clamped, 1 kPa.
  const Model model = build_model(load_scene(std::string(FASCIA_SOURCE_DIR) + "/examples/shell_plate.yaml"));
  const RunResult run = run_simulation(model);
  ASSERT_TRUE(run.report.converged) << run.report.message;
  const double D = 2e11 * std::pow(0.01, 3) / (12.0 * (1.0 - 0.09));
  const double kirchhoff = 0.00126532 * 1000.0 / D;
  ASSERT_FALSE(run.probes.empty());
  EXPECT_NEAR(run.probes[0].displacement.z(), kirchhoff, kBenchmarkTolerance * kirchhoff);
}

}  // namespace
}  // namespace fascia
