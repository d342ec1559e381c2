// Implicit Euler (SPEC section 5): a free body falls at exactly g with the lumped mass (and the
// consistent one), the lumped mass keeps the body's total mass, and a damped cantilever
// settles to the static equilibrium.
#include <gtest/gtest.h>

#include <iostream>

#include "fascia/forces/frame_kinematics.hpp"
#include "fascia/model/state.hpp"
#include "fascia/solve/implicit_euler.hpp"
#include "solve/solve_test_support.hpp"

namespace fascia {
namespace {

using test::model_from_yaml;
using test::probe;
using test::relative_error;

/// Free fall: the body stays strain free, so each backward-Euler step adds exactly h g to the
/// velocity; what remains is round-off of the Newton solve (its tolerance is 1e-12 relative).
constexpr double kFreeFallTolerance = 1e-10;
/// Lumped mass against the body's mass: a sum of positive terms, round-off only.
constexpr double kMassTolerance = 1e-12;
/// Dynamic rest state against the static equilibrium: the transient decays by a factor
/// of about 2.5 per step here, so after 40 steps it is far below this.
constexpr double kSettleTolerance = 1e-4;

std::string falling_cube_yaml(const std::string& shape, const std::string& mass_matrix) {
  return "gravity: [0.5, -1.0, -9.81]\n"
         "bodies:\n"
         "  - name: cube\n"
         "    geometry: {box: {min: [0, 0, 0], max: [2, 2, 2]}}\n"
         "    frames: {grid: [3, 3, 3]}\n"
         "    integration: {per_cell: 2}\n"
         "    shape_function: " + shape + "\n"
         "    material: {law: stvk, young: 1.0e4, poisson: 0.3}\n"
         "    mass: 8\n"
         "solver: {kind: implicit_euler, dt: 0.01, steps: 5, tolerance: 1.0e-12, mass_matrix: " + mass_matrix + "}\n";
}

struct CentreOfMass {
  Vec3 displacement = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();
  double worst_point_velocity_error = 0.0;  ///< max over points of |v_s - expected| / |expected|
};

/// Mass-weighted mean displacement and velocity of the integration points of body 0.
CentreOfMass centre_of_mass(const Model& model, const State& state, const Vec3& expected_velocity) {
  FrameRotations r;
  r.update(model, state);
  const Body& body = model.bodies[0];
  const IntegrationTable& t = body.points;
  CentreOfMass c;
  double mass = 0.0;
  for (int s = 0; s < t.size(); ++s) {
    const double m = body.density * t.volume[s];
    Vec3 v = Vec3::Zero();
    for (int e = t.begin(s); e < t.end(s); ++e) {
      const Vec6 q = state.velocity.segment<6>(6 * t.frame[e]);
      v += t.weight[e] * (q.head<3>() + q.tail<3>().cross(lever_arm(t, e, r)));
    }
    c.worst_point_velocity_error =
        std::max(c.worst_point_velocity_error, (v - expected_velocity).norm() / expected_velocity.norm());
    c.displacement += m * skinned_displacement(t, s, r);
    c.velocity += m * v;
    mass += m;
  }
  c.displacement /= mass;
  c.velocity /= mass;
  return c;
}

TEST(Dynamics, FreeFallAtExactlyG) {
  struct Case {
    const char* shape;
    const char* mass;
  };
  for (const Case c : {Case{"trilinear", "lumped"}, Case{"linear", "lumped"}, Case{"shepard", "lumped"},
                       Case{"trilinear", "consistent"}}) {
    SCOPED_TRACE(std::string(c.shape) + ", " + c.mass);
    const Model model = model_from_yaml(falling_cube_yaml(c.shape, c.mass));
    EXPECT_NEAR(test::lumped_total_mass(model), 8.0, kMassTolerance * 8.0);
    EXPECT_NEAR(test::point_total_mass(model), 8.0, kMassTolerance * 8.0);
    const RunResult r = run_simulation(model);
    ASSERT_TRUE(r.report.converged) << r.report.message;
    const int n = model.solver.steps;
    const double h = model.solver.dt, t = n * h;
    EXPECT_NEAR(r.state.time, t, 1e-12);
    const Vec3 v_expected = model.gravity * t;
    const CentreOfMass com = centre_of_mass(model, r.state, v_expected);
    // Backward Euler: x_n = h sum_k v_k = h^2 g n (n + 1) / 2.
    const Vec3 x_expected = model.gravity * h * h * n * (n + 1) / 2.0;
    const double ev = relative_error(com.velocity, v_expected), ex = relative_error(com.displacement, x_expected);
    // Every frame falls alike, without turning. Not checked with the consistent mass: it is
    // singular in the gauge directions (frame rotations that move no material point, SPEC 6b),
    // so the frames' angular velocities are only fixed up to the tiny stabilisation (measured
    // 8e-9 relative); the material points, checked below, are exact.
    const bool lumped = std::string(c.mass) == "lumped";
    double worst_frame = 0.0;
    for (int i = 0; i < model.frame_count(); ++i) {
      Vec6 expected = Vec6::Zero();
      expected.head<3>() = v_expected;
      worst_frame = std::max(worst_frame, (r.state.velocity.segment<6>(6 * i) - expected).norm() / v_expected.norm());
    }
    std::cout << "[ dynamic ] free fall, " << c.shape << " " << c.mass << ": centre-of-mass velocity error " << ev
              << ", displacement error " << ex << ", worst point velocity error " << com.worst_point_velocity_error
              << ", worst frame velocity error " << worst_frame << "\n";
    EXPECT_LT(ev, kFreeFallTolerance);
    EXPECT_LT(ex, kFreeFallTolerance);
    EXPECT_LT(com.worst_point_velocity_error, kFreeFallTolerance);
    if (lumped) {
      EXPECT_LT(worst_frame, kFreeFallTolerance);
    }
  }
}

/// A damped dynamic run and how close its rest state must come to the static equilibrium.
struct SettleCase {
  const char* name;
  const char* solver_block;
  double tolerance;
};

class DampedCantilever : public ::testing::TestWithParam<SettleCase> {};

TEST_P(DampedCantilever, SettlesToStaticEquilibrium) {
  // Newton's steps, and the interactive mode's linearised steps with the material stiffness:
  // the fixed point of a damped linearised step is the equilibrium itself, whatever stiffness
  // the step uses.
  test::CantileverOptions o;  // 6 x 3 x 3 frames, 2.5 x 1 x 1 m, 100 kg
  o.nx = 6;
  o.length = 2.5;
  o.young = 1.0e7;  // first bending mode about 100 rad/s
  const RunResult statics = run_simulation(model_from_yaml(test::cantilever_yaml(o)));
  ASSERT_TRUE(statics.report.converged) << statics.report.message;
  o.solver_block = GetParam().solver_block;
  const RunResult dynamics = run_simulation(model_from_yaml(test::cantilever_yaml(o)));
  ASSERT_TRUE(dynamics.report.converged) << dynamics.report.message;
  for (const char* name : {"tip", "mid"}) {
    SCOPED_TRACE(name);
    const double e = relative_error(probe(dynamics, name).displacement, probe(statics, name).displacement);
    std::cout << "[ dynamic ] settled cantilever (" << GetParam().name << "), " << name << ": "
              << probe(dynamics, name).displacement.transpose() << " vs static "
              << probe(statics, name).displacement.transpose() << ", relative error " << e << ", "
              << dynamics.report.newton_iterations << " Newton iterations in " << dynamics.report.steps << " steps\n";
    EXPECT_LT(e, GetParam().tolerance);
  }
  EXPECT_LT(dynamics.kinetic_energy, 1e-8 * std::abs(dynamics.gravity_energy));
}

INSTANTIATE_TEST_SUITE_P(
    Dynamics, DampedCantilever,
    ::testing::Values(
        SettleCase{"newton", "{kind: implicit_euler, dt: 0.05, steps: 15, rayleigh_mass: 10, tolerance: 1.0e-10}",
                   kSettleTolerance},
        // 60 linearised steps: measured 2.7e-12.
        SettleCase{"interactive", "{kind: implicit_euler, mode: interactive, dt: 0.05, steps: 60, rayleigh_mass: 10}",
                   1e-6}),
    [](const ::testing::TestParamInfo<SettleCase>& info) { return std::string(info.param.name); });

TEST(Dynamics, APushedBodyComesToRestAndKeepsConverging) {
  // No gravity, no load: a block clamped at its base is given a push and damped. Its velocity
  // decays by a factor of 2 a step until the residuals are round-off of forces near zero, which no
  // relative test can pass; the absolute floor (position_roundoff_force) takes them as converged,
  // and the body stays at rest to round-off. (The viewer's test organ diverged this way 8 s after
  // it was let go.)
  Model model = model_from_yaml(
      "gravity: [0, 0, 0]\n"
      "bodies:\n"
      "  - name: block\n"
      "    geometry: {box: {min: [-0.05, -0.05, 0], max: [0.05, 0.05, 0.2]}}\n"
      "    frames: {grid: [2, 2, 3]}\n"
      "    integration: {per_cell: 2}\n"
      "    material: {young: 5000, poisson: 0.4}\n"
      "    density: 1000\n"
      "constraints:\n"
      "  - {body: block, region: {box: {min: [-1, -1, -0.001], max: [1, 1, 0.001]}}, fix: all}\n"
      "solver: {kind: implicit_euler, dt: 0.05, steps: 400, rayleigh_mass: 20}\n");
  State state = make_rest_state(model);
  for (int i = 0; i < model.frame_count(); ++i)
    if (model.rest_position[i].z() > 0.01) state.velocity.segment<3>(6 * i) = Vec3(0.02, 0.01, 0.0);
  ImplicitEuler integrator(model);
  SolveReport report;
  ASSERT_TRUE(integrator.run_steps(state, model.solver.steps, report)) << report.message;
  EXPECT_EQ(report.steps, model.solver.steps);
  EXPECT_LT(state.velocity.norm(), 1e-9);  // from 0.02 m/s
  for (int i = 0; i < model.frame_count(); ++i) EXPECT_LT(state.displacement[i].norm(), 0.05) << i;
}

TEST(Dynamics, ModifiedNewtonReachesTheSameStepsWithFewerMatrices) {
  // refactor_every reuses the system matrix across iterations and steps: the converged steps are
  // those of full Newton to the tolerance, with far fewer matrices built.
  test::CantileverOptions o;
  o.nx = 6;
  o.length = 2.5;
  o.young = 1.0e7;
  const std::string common = "kind: implicit_euler, dt: 0.01, steps: 12, rayleigh_mass: 2, tolerance: 1.0e-10, max_iterations: 60";
  o.solver_block = "{" + common + "}";
  const Model newton_model = model_from_yaml(test::cantilever_yaml(o));
  o.solver_block = "{" + common + ", refactor_every: 5}";
  const Model chord_model = model_from_yaml(test::cantilever_yaml(o));
  ASSERT_EQ(chord_model.solver.refactor_every, 5);
  ImplicitEuler newton(newton_model), chord(chord_model);
  State a = make_rest_state(newton_model), b = make_rest_state(chord_model);
  int newton_matrices = 0, chord_matrices = 0, chord_iterations = 0;
  for (int k = 0; k < 12; ++k) {
    newton_matrices += newton.step(a).matrix_updates;
    const StepReport r = chord.step(b);
    chord_matrices += r.matrix_updates;
    chord_iterations += r.newton_iterations;
    ASSERT_TRUE(r.converged);
  }
  std::cout << "[ dynamic ] 12 steps: Newton built " << newton_matrices << " matrices, modified Newton "
            << chord_matrices << " (" << chord_iterations << " iterations)\n";
  const VecX qa = a.get_flat(), qb = b.get_flat();
  EXPECT_LT((qa - qb).norm(), 1e-7 * qa.norm());
  EXPECT_GT(newton_matrices, 12);  // at least one a step, more while the beam starts to move
  EXPECT_LE(chord_matrices, 6);    // steps 1, 6, 11 (+ a refresh if the residual stalls)
}

TEST(Dynamics, RefactorEveryMustBeANonNegativeInteger) {
  test::CantileverOptions o;
  o.solver_block = "{kind: implicit_euler, refactor_every: -1}";
  try {
    model_from_yaml(test::cantilever_yaml(o));
    FAIL() << "accepted refactor_every: -1";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("refactor_every"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("test.yaml"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace fascia
