// The static solver's tangent predictor (solver.predictor, StaticSolver::first_guess): from the
// same scenes, the same equilibrium as without it, in fewer Newton iterations where prescribed
// motions drive the load steps.

#include <gtest/gtest.h>

#include <filesystem>

#include "fascia/scene/scene_loader.hpp"
#include "fascia/builders/build_model.hpp"
#include "fascia/sim/simulation.hpp"
#include "util/cli_support.hpp"

namespace fascia::test {
namespace {

RunResult run_scene(const std::string& text, const std::string& predictor) {
  const std::string with = replaced(text, "solver: {kind: static,", "solver: {kind: static, predictor: " + predictor + ",");
  EXPECT_NE(with, text) << "the scene has no solver line to edit";
  return run_simulation(build_model(load_scene_from_string(with, "predictor.yaml")));
}

/// Largest difference between the probes' displacements and rotations of two runs.
double probe_difference(const RunResult& a, const RunResult& b) {
  double d = 0.0;
  for (std::size_t k = 0; k < a.probes.size(); ++k) {
    d = std::max(d, (a.probes[k].displacement - b.probes[k].displacement).cwiseAbs().maxCoeff());
    if (a.probes[k].rotation_vector && b.probes[k].rotation_vector)
      d = std::max(d, (*a.probes[k].rotation_vector - *b.probes[k].rotation_vector).cwiseAbs().maxCoeff());
  }
  return d;
}

int predicted_steps(const RunResult& r) {
  int n = 0;
  for (const StepReport& s : r.report.step_reports) n += s.tangent_predictor;
  return n;
}

TEST(TangentPredictor, RodTurnedHalfATurnSameTwistInAFractionOfTheIterations) {
  // examples/rod_torsion.yaml: a rod turned 180 degrees at one end in 10 load steps; the twist
  // is linear along it (Saint-Venant), so the linearised response to each step is nearly exact.
  const std::string text = read_text(std::filesystem::path(FASCIA_SOURCE_DIR) / "examples" / "rod_torsion.yaml");
  const RunResult plain = run_scene(text, "none"), predicted = run_scene(text, "tangent");
  ASSERT_EQ(plain.status, RunStatus::Converged);
  ASSERT_EQ(predicted.status, RunStatus::Converged);
  EXPECT_LT(probe_difference(plain, predicted), 1e-9);
  EXPECT_EQ(predicted_steps(plain), 0);
  EXPECT_GE(predicted_steps(predicted), 9);
  // Measured: 65 Newton iterations without, 9 with.
  EXPECT_LE(2 * predicted.report.newton_iterations, plain.report.newton_iterations);
  // The exact twist: frame 9 at the turned end turns by pi, frame 5 by 5/9 of it.
  const auto& frame9 = *predicted.probes[9].rotation_vector;
  EXPECT_NEAR(frame9.x(), M_PI, 1e-6);
}

TEST(TangentPredictor, ShearedBlockSameEquilibrium) {
  // A block whose top face is moved sideways and down in 4 load steps: the same state with and
  // without the predictor (Newton converges to 1e-10 from either start).
  const std::string text = R"(bodies:
  - name: block
    geometry: {box: {min: [0, 0, 0], max: [1, 1, 1]}}
    frames: {grid: [3, 3, 3]}
    material: {young: 1.0e4, poisson: 0.3}
    density: 100
constraints:
  - {body: block, region: {box: {min: [-1, -1, -0.01], max: [2, 2, 0.01]}}, fix: all}
  - {body: block, region: {box: {min: [-1, -1, 0.99], max: [2, 2, 1.01]}}, translate: [0.15, 0, -0.1]}
probes:
  - {name: middle, body: block, point: [0.5, 0.5, 0.5]}
  - {name: corner, body: block, point: [1, 1, 0.5]}
solver: {kind: static, load_steps: 4, tolerance: 1.0e-10}
)";
  const RunResult plain = run_scene(text, "none"), predicted = run_scene(text, "tangent");
  ASSERT_EQ(plain.status, RunStatus::Converged);
  ASSERT_EQ(predicted.status, RunStatus::Converged);
  EXPECT_LT(probe_difference(plain, predicted), 1e-9);
  EXPECT_GE(predicted_steps(predicted), 1);
  EXPECT_LE(predicted.report.newton_iterations, plain.report.newton_iterations);
}

TEST(TangentPredictor, BadKeyNamesTheLine) {
  const std::string text =
      "bodies:\n  - name: b\n    geometry: {box: {min: [0, 0, 0], max: [1, 1, 1]}}\n    frames: {grid: [2, 2, 2]}\n"
      "    material: {young: 1.0e4, poisson: 0.3}\n    density: 100\nsolver: {kind: static, predictor: linear}\n";
  try {
    load_scene_from_string(text, "p.yaml");
    ADD_FAILURE() << "no error";
  } catch (const SceneError& e) {
    EXPECT_STREQ(e.what(), "p.yaml:7: solver.predictor: unknown value 'linear' (accepted: tangent or none)");
  }
}

}  // namespace
}  // namespace fascia::test
