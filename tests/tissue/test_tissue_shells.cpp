// The paper's figure 11 (SPEC section 7), coarse: two shell surfaces bound by connective tissue
// that shares their face nodes. The upper shell is fixed on two opposite edges; the lower one is
// free. With the tissue the lower shell reaches a bounded static equilibrium; without it, it
// falls freely.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "solve/solve_test_support.hpp"
#include "tissue/coupling_scenes.hpp"

namespace fascia::test {
namespace {

std::string two_shells_yaml(bool tissue, const std::string& solver) {
  std::string text = R"(gravity: [0, 0, -9.81]
bodies:
  - name: upper
    model: shell
    thickness: 0.002
    geometry: {sheet: {min: [0, 0, 0.04], max: [0.2, 0.2, 0.04], thickness: 0.002}}
    mesh: {grid: [4, 4]}
    material: {young: 1.0e5, poisson: 0.3}
    density: 1000
  - name: lower
    model: shell
    thickness: 0.002
    geometry: {sheet: {min: [0, 0, 0], max: [0.2, 0.2, 0], thickness: 0.002}}
    mesh: {grid: [4, 4]}
    material: {young: 1.0e5, poisson: 0.3}
    density: 1000
)";
  if (tissue)
    text += R"(  - name: tissue
    model: tissue
    region: {box: {min: [0, 0, 0], max: [0.2, 0.2, 0.04]}}
    frames: {poisson_radius: 0.035, seed: 7}
    integration: {poisson_radius: 0.014, seed: 8}
    material: {young: 6000, poisson: 0.3}
    mass: 1.0
    coupling: shared_frames
)";
  // The paper's shared frames: with the default tie, static Newton on this coarse scene stalls
  // along the tissue's gauge modes (docs/validation.md, "Coupling", known limits).
  text += R"(constraints:
  - {body: upper, region: {box: {min: [-0.001, -1, -1], max: [0.001, 1, 1]}}, fix: all}
  - {body: upper, region: {box: {min: [0.199, -1, -1], max: [0.201, 1, 1]}}, fix: all}
probes:
  - {name: lower_centre, body: lower, frame_near: [0.1, 0.1, 0]}
solver: )" + solver + "\n";
  return text;
}

TEST(TissueBetweenShells, LowerShellHangsFromTheTissueAndFallsWithoutIt) {
  const RunResult held = run_simulation(model_from_yaml(two_shells_yaml(true, "{kind: static, load_steps: 2, tolerance: 1.0e-8}")));
  ASSERT_TRUE(held.report.converged) << held.report.message;
  const Vec3 u = probe(held, "lower_centre").displacement;
  std::printf("[ figure 11 ] lower centre with tissue: (%.4e, %.4e, %.4e) m\n", u.x(), u.y(), u.z());
  // Held: it moves down, by far less than the 0.04 m gap (measured on the fine scene of
  // examples/figure11_tissue_between_shells.yaml: -21 mm).
  EXPECT_LT(u.z(), 0.0);
  EXPECT_GT(u.z(), -0.04);

  // Without the tissue, nothing holds the lower shell: backward Euler's free fall
  // u_n = g h^2 n (n + 1) / 2, exactly (uniform gravity on a free body).
  const double h = 0.02, n = 10;
  const RunResult fell = run_simulation(
      model_from_yaml(two_shells_yaml(false, "{kind: implicit_euler, dt: 0.02, steps: 10, tolerance: 1.0e-12}")));
  ASSERT_TRUE(fell.report.converged) << fell.report.message;
  const double expected = 9.81 * h * h * n * (n + 1) / 2.0;
  const double drop = -probe(fell, "lower_centre").displacement.z();
  std::printf("[ figure 11 ] lower centre without tissue: drop %.6e m, free fall %.6e m\n", drop, expected);
  EXPECT_NEAR(drop, expected, 1e-8 * expected);
}

}  // namespace
}  // namespace fascia::test
