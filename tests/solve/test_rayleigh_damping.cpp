// Rayleigh damping D = alpha M + beta K in implicit Euler (solve/implicit_euler.hpp): a small
// vibration follows the exact linear recurrence of the damped step, Newton converges on a rod
// turned fast with stiffness damping, and the dynamic example of docs/scene-format.md runs.
#include <gtest/gtest.h>

#include <fstream>
#include <iostream>

#include "fascia/solve/implicit_euler.hpp"
#include "solve/solve_test_support.hpp"

namespace fascia {
namespace {

using test::model_from_yaml;

/// A velocity of 1e-4 m/s over 0.1 s: strains of about 4e-6, so the nonlinear step departs from
/// the linear recurrence by about that much relative.
constexpr double kLinearRegimeTolerance = 1e-4;

struct Operators {
  MatX mass, stiffness;     ///< free DOF only
  std::vector<int> free;    ///< their indices
};

/// M and K at rest restricted to the DOF that no constraint holds.
Operators operators_at_rest(const Model& model) {
  MechanicalSystem system(model);
  system.set_state(make_rest_state(model));
  system.assemble_mass();
  const MatX K = test::dense_stiffness(model, make_rest_state(model));
  Operators ops;
  for (int k = 0; k < model.dof_count(); ++k)
    if (!system.prescribed()[k]) ops.free.push_back(k);
  const int n = static_cast<int>(ops.free.size());
  ops.mass.resize(n, n);
  ops.stiffness.resize(n, n);
  VecX unit = VecX::Zero(model.dof_count()), column;
  for (int b = 0; b < n; ++b) {
    unit.setZero();
    unit[ops.free[b]] = 1.0;
    system.apply_mass(unit, column);
    for (int a = 0; a < n; ++a) {
      ops.mass(a, b) = column[ops.free[a]];
      ops.stiffness(a, b) = K(ops.free[a], ops.free[b]);
    }
  }
  return ops;
}

/// The velocities after `steps` linear backward-Euler steps of M a + (alpha M + beta K) v + K x = 0
/// from x = 0, v = v0: ((1 + h alpha) M + (h beta + h^2) K) v' = M v - h K x, x' = x + h v'.
VecX linear_recurrence(const Operators& ops, const VecX& v0, double h, double alpha, double beta, int steps) {
  const MatX A = (1.0 + h * alpha) * ops.mass + (h * beta + h * h) * ops.stiffness;
  const Eigen::LDLT<MatX> solve(A);
  VecX v = v0, x = VecX::Zero(v0.size());
  for (int k = 0; k < steps; ++k) {
    v = solve.solve(ops.mass * v - h * (ops.stiffness * x));
    x += h * v;
  }
  return v;
}

TEST(RayleighDamping, ASmallVibrationFollowsTheDampedLinearStep) {
  // A clamped cantilever (first bending mode about 100 rad/s) set moving by a small velocity,
  // no gravity: after 10 Newton steps its velocity is the linear recurrence's, with the mass
  // and the stiffness damping both acting (beta omega^2 = 20 against alpha = 5 on the first
  // mode, more on the higher ones).
  const double h = 0.01, alpha = 5.0, beta = 2.0e-3;
  const int steps = 10;
  test::CantileverOptions o;
  o.nx = 6;
  o.length = 2.5;
  o.young = 1.0e7;
  o.gravity = 0.0;
  o.solver_block = "{kind: implicit_euler, dt: 0.01, steps: 10, rayleigh_mass: 5, rayleigh_stiffness: 2.0e-3, "
                   "tolerance: 1.0e-12, max_iterations: 30}";
  const Model model = model_from_yaml(test::cantilever_yaml(o));
  const Operators ops = operators_at_rest(model);
  State state = make_rest_state(model);
  VecX v0(ops.free.size());
  for (std::size_t a = 0; a < ops.free.size(); ++a) {
    const int k = ops.free[a], frame = k / 6, d = k % 6;
    v0[a] = d == 2 ? 1e-4 * model.rest_position[frame].x() / o.length : 0.0;  // a tip-heavy push along z
  }
  for (std::size_t a = 0; a < ops.free.size(); ++a) state.velocity[ops.free[a]] = v0[a];
  ImplicitEuler integrator(model);
  for (int k = 0; k < steps; ++k) ASSERT_TRUE(integrator.step(state).converged) << "step " << k;
  VecX v(ops.free.size());
  for (std::size_t a = 0; a < ops.free.size(); ++a) v[a] = state.velocity[ops.free[a]];

  const VecX expected = linear_recurrence(ops, v0, h, alpha, beta, steps);
  const VecX undamped_by_stiffness = linear_recurrence(ops, v0, h, alpha, 0.0, steps);
  const double error = (v - expected).norm() / expected.norm();
  const double without_beta = (v - undamped_by_stiffness).norm() / expected.norm();
  std::cout << "[ damping ] velocity after " << steps << " steps: relative error " << error
            << " against the damped linear step, " << without_beta << " against the same without beta\n";
  EXPECT_LT(error, kLinearRegimeTolerance);
  EXPECT_GT(without_beta, 100 * kLinearRegimeTolerance);  // the case sees the stiffness damping
}

/// Residuals of the rod below this are round-off (N).
constexpr double kRodRoundoff = 1e-13;

class FastTurnedRod : public ::testing::TestWithParam<const char*> {};

TEST_P(FastTurnedRod, NewtonConvergesWithStiffnessDamping) {
  // A stiff rod whose end turns a quarter turn in 20 steps, with beta = 1e-3 s: the damping force
  // is about twice the elastic one. With the damping stiffness taken at every trial state Newton
  // fell into a growing 2-cycle at step 1 ("no progress in 12 Newton iterations").
  const Model model = model_from_yaml(std::string(R"(units: mm
bodies:
  - {name: tendon, geometry: {rod: {from: [0, 30, 0], to: [0, 30, 50], area: 12}}, frames: {grid: [6]},
     shape_function: linear, material: {young: 1.0e9, poisson: 0.4}, mass: 0.002}
constraints:
  - {body: tendon, region: {box: {min: [-1, 29, -1], max: [1, 31, 1]}}, rotate: {axis: [0, 0, 1], angle_deg: 90, center: [0, 30, 0]}}
  - {body: tendon, region: {box: {min: [-1, 29, 49], max: [1, 31, 51]}}, fix: all}
solver: {kind: implicit_euler, dt: 0.001, steps: 20, rayleigh_mass: 0.5, rayleigh_stiffness: 1.0e-3, linear_solver: )") +
                                      GetParam() + "}\n");
  State state = make_rest_state(model);
  ImplicitEuler integrator(model);
  int iterations = 0, quadratic_checks = 0;
  for (int k = 0; k < model.solver.steps; ++k) {
    const StepReport r = integrator.step(state);
    ASSERT_TRUE(r.converged) << "step " << k;
    iterations += r.newton_iterations;
    // An exact tangent: once the residual is 1e-2 of the step's first, the next is below
    // (its ratio)^2 times 100 of it (quadratic convergence), unless it is at round-off (this
    // scene's forces round off at 1e-16 to 1e-14 N, measured).
    const std::vector<double>& res = r.residuals;
    for (std::size_t i = 1; i + 1 < res.size(); ++i) {
      const double ratio = res[i] / res[0];
      if (ratio > 1e-2 || res[i + 1] < kRodRoundoff) continue;
      EXPECT_LT(res[i + 1] / res[0], 100.0 * ratio * ratio) << "step " << k << ", iteration " << i;
      ++quadratic_checks;
    }
  }
  std::cout << "[ damping ] rod turned 90 degrees in 20 steps (" << GetParam() << "): " << iterations
            << " Newton iterations, " << quadratic_checks << " quadratic-rate checks\n";
  EXPECT_LE(iterations, 4 * model.solver.steps);  // measured: 52
  // The end turned by the prescribed quarter turn about the rod's axis.
  EXPECT_NEAR(state.orientation[0].angularDistance(Quat::Identity()), M_PI / 2, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Solvers, FastTurnedRod, ::testing::Values("cholmod", "cg_matrix_free", "cg_assembled"));

/// The ```yaml block under `heading` in docs/scene-format.md.
std::string scene_format_example(const std::string& heading) {
  std::ifstream in(std::string(FASCIA_SOURCE_DIR) + "/docs/scene-format.md");
  std::string line, block;
  bool found = false, inside = false;
  while (std::getline(in, line)) {
    if (line == heading) found = true;
    else if (found && !inside && line == "```yaml") inside = true;
    else if (inside && line == "```") return block;
    else if (inside) block += line + "\n";
  }
  return block;
}

/// Replaces the one occurrence of `what` in `text` (fails the test if it is not there once).
void replace_once(std::string& text, const std::string& what, const std::string& by) {
  const std::size_t at = text.find(what);
  ASSERT_NE(at, std::string::npos) << what;
  ASSERT_EQ(text.find(what, at + 1), std::string::npos) << what;
  text.replace(at, what.size(), by);
}

TEST(RayleighDamping, TheDynamicExampleOfTheSceneFormatRuns) {
  // The example as documented, its first 50 of 1000 steps on its own schedule (the tendon's
  // turn, which lasts the whole run, given its 1 s as a duration): every step converges within
  // the example's max_iterations, and the muscle's bottom frame follows its prescribed ramp
  // (15 mm along x over 0.5 s). (Before, step 1 failed: the tendon had axis points only, no
  // torsional stiffness, and its damping stiffness was re-evaluated at every trial.)
  std::string yaml = scene_format_example("## Example: a dynamic scene in millimetres");
  replace_once(yaml, "steps: 1000", "steps: 50");
  replace_once(yaml, "rotate: {axis: [0, 0, 1], angle_deg: 90, center: [0, 30, 0]}",
               "rotate: {axis: [0, 0, 1], angle_deg: 90, center: [0, 30, 0]}\n    duration: 1.0");
  const RunResult run = run_simulation(model_from_yaml(yaml, "scene-format.md"));
  ASSERT_TRUE(run.report.converged) << run.report.message;
  EXPECT_EQ(run.report.steps, 50);
  const ProbeResult& bottom = test::probe(run, "bottom_frame");
  EXPECT_NEAR(bottom.displacement.x(), 0.015 * 0.05 / 0.5, 1e-15);  // x alone is held
  // The tendon's held end frame, turned about its axis by 90 degrees x 0.05 s / 1 s.
  const ProbeResult& tendon = test::probe(run, "tendon_end");
  ASSERT_TRUE(tendon.rotation_vector.has_value());
  EXPECT_LT((*tendon.rotation_vector - Vec3(0.0, 0.0, 0.5 * M_PI * 0.05)).norm(), 1e-14);
  EXPECT_LT(tendon.displacement.norm(), 1e-15);
  std::cout << "[ damping ] docs/scene-format.md's dynamic example, 50 steps: " << run.report.newton_iterations
            << " Newton iterations, bottom frame at " << bottom.displacement.transpose() << " m\n";
}

}  // namespace
}  // namespace fascia
