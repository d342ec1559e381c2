// Coupling by shared frames (SPEC section 7): FEM blocks and a connective-tissue layer that
// shares their face nodes, one assembled system.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "fascia/forces/frame_kinematics.hpp"
#include "fascia/solve/mechanical_system.hpp"
#include "solve/solve_test_support.hpp"
#include "tissue/coupling_scenes.hpp"

namespace fascia::test {
namespace {

int body_named(const Model& model, const std::string& name) {
  for (size_t b = 0; b < model.bodies.size(); ++b)
    if (model.bodies[b].name == name) return static_cast<int>(b);
  ADD_FAILURE() << "no body " << name;
  return 0;
}

/// Scale of the internal forces: Young's modulus of the tissue times the blocks' face area.
double force_scale(const CouplingOptions& o) { return o.tissue_young * 1.0; }

TEST(TissueCoupling, SharesTheFaceNodesOfBothBlocksAndFreesTheirRotation) {
  CouplingOptions o;
  const Model model = model_from_yaml(coupling_yaml(o));
  const Body& tissue = model.bodies[static_cast<size_t>(body_named(model, "tissue"))];
  int shared_upper = 0, shared_lower = 0;
  std::vector<char> used(model.frame_count(), 0);
  for (int f : tissue.points.frame) used[static_cast<size_t>(f)] = 1;
  for (int f = 0; f < model.frame_count(); ++f) {
    const std::string& owner = model.bodies[static_cast<size_t>(model.frame_body[static_cast<size_t>(f)])].name;
    const double z = model.rest_position[static_cast<size_t>(f)].z();
    if (owner == "tissue") {
      EXPECT_FALSE(model.rotation_locked(f));
      continue;
    }
    const bool on_face = (owner == "upper" && std::abs(z - 1.0) < 1e-12) || (owner == "lower" && std::abs(z - 0.5) < 1e-12);
    // Exactly the face nodes are tissue frames, and exactly those have a free rotation.
    EXPECT_EQ(used[static_cast<size_t>(f)] != 0, on_face) << owner << " node " << f;
    EXPECT_EQ(model.rotation_locked(f), !on_face) << owner << " node " << f;
    if (on_face) (owner == "upper" ? shared_upper : shared_lower) += 1;
  }
  EXPECT_EQ(shared_upper, 25);  // 5 x 5 nodes of a 4 x 4 face
  EXPECT_EQ(shared_lower, 25);
  // No new tissue frame closer than r/2 to a shared one.
  for (int i = tissue.first_frame; i < tissue.first_frame + tissue.frame_count; ++i)
    for (int f = 0; f < tissue.first_frame; ++f) {
      if (!used[static_cast<size_t>(f)]) continue;
      EXPECT_GE((model.rest_position[static_cast<size_t>(i)] - model.rest_position[static_cast<size_t>(f)]).norm(), 0.1);
    }
  std::printf("[ coupling ] tissue: %d own frames + 50 shared nodes, %d integration points; model %d DOF reported\n",
              tissue.frame_count, tissue.points.size(), model.reported_dof_count());
  // Without the tissue every node is a 3-DOF node.
  o.tissue = false;
  const Model alone = model_from_yaml(coupling_yaml(o));
  for (int f = 0; f < alone.frame_count(); ++f) EXPECT_TRUE(alone.rotation_locked(f));
}

TEST(TissueCoupling, AtRestZeroResidualAndStaysAtRest) {
  CouplingOptions o;
  o.gravity = 0.0;
  o.fix_upper = false;
  o.solver = "{kind: implicit_euler, dt: 0.01, steps: 3, tolerance: 1.0e-10}";
  const Model model = model_from_yaml(coupling_yaml(o));
  MechanicalSystem system(model);
  system.set_state(make_rest_state(model));
  VecX g;
  system.gradient(1.0, g);
  std::printf("[ coupling ] at rest: |residual|_inf = %.2e N (force scale %.1e N)\n", g.cwiseAbs().maxCoeff(), force_scale(o));
  EXPECT_LT(g.cwiseAbs().maxCoeff(), 1e-10 * force_scale(o));
  const RunResult r = run_simulation(model);
  ASSERT_TRUE(r.report.converged) << r.report.message;
  double worst = 0.0;
  for (const Vec3& u : r.state.displacement) worst = std::max(worst, u.norm());
  EXPECT_LT(worst, 1e-12);
  EXPECT_LT(r.state.velocity.cwiseAbs().maxCoeff(), 1e-10);
}

TEST(TissueCoupling, RigidMotionOfEverythingGivesNoForceAndNoStrain) {
  CouplingOptions o;
  o.gravity = 0.0;
  o.fix_upper = false;
  const Model model = model_from_yaml(coupling_yaml(o));
  const Mat3 Q = Eigen::AngleAxisd(2.0, Vec3(1, 2, -1).normalized()).toRotationMatrix();
  const Vec3 t(3.0, -1.0, 2.0);
  State state = make_rest_state(model);
  for (int i = 0; i < model.frame_count(); ++i) {
    const Vec3& x = model.rest_position[static_cast<size_t>(i)];
    state.displacement[static_cast<size_t>(i)] = Q * x + t - x;
    state.orientation[static_cast<size_t>(i)] = (Quat(Q) * model.rest_orientation[static_cast<size_t>(i)]).normalized();
  }
  MechanicalSystem system(model);
  system.set_state(state);
  VecX g;
  system.gradient(1.0, g);
  const double force = g.cwiseAbs().maxCoeff();
  FrameRotations r;
  r.update(model, state);
  const IntegrationTable& points = model.bodies[static_cast<size_t>(body_named(model, "tissue"))].points;
  double strain = 0.0;
  for (int s = 0; s < points.size(); ++s)
    strain = std::max(strain, green_strain(displacement_gradient(points, s, r)).cwiseAbs().maxCoeff());
  std::printf("[ coupling ] rigid motion (turn 2 rad): |force|_inf = %.2e N, max |E| in the tissue = %.2e\n", force, strain);
  EXPECT_LT(force, 1e-9 * force_scale(o));
  EXPECT_LT(strain, 1e-12);
}

TEST(TissueCoupling, TissueCarriesTheLowerBlockWithoutItItFalls) {
  // Static: the tissue (E = 1e6 Pa, 0.5 m thick, 1 m^2) holds the lower block (500 kg) to a
  // bounded equilibrium. A bar estimate of the sag is W L / (E A) (W: the block's weight plus
  // half the tissue's). Measured: 2.08 times the estimate. The block hangs on its 25 shared face
  // nodes only, point connections whose rotations are free: locking the nodes' rotations gives
  // 1.31, locking every rotation 1.16 (scenes run by hand, docs/architecture.md), and the tissue
  // alone hanging by its own weight is within 5 % of rho g L^2 / (2 E). So the band is wide:
  // it checks that the tissue carries the block with its stiffness, not the interface's accuracy.
  CouplingOptions o;
  const RunResult held = run_simulation(model_from_yaml(coupling_yaml(o)));
  ASSERT_TRUE(held.report.converged) << held.report.message;
  const double weight = 9.81 * (500.0 + 0.5 * 50.0);
  const double estimate = weight * 0.5 / (o.tissue_young * 1.0);
  const double sag = -probe(held, "bottom").displacement.z();
  std::printf("[ coupling ] held: sag of the lower block %.4e m, bar estimate %.4e m (ratio %.3f)\n", sag, estimate,
              sag / estimate);
  EXPECT_GT(sag, 0.5 * estimate);
  EXPECT_LT(sag, 3.0 * estimate);

  // Dynamics without the tissue: the lower block falls freely, backward Euler gives
  // u_n = g h^2 n (n + 1) / 2 exactly.
  o.tissue = false;
  o.solver = "{kind: implicit_euler, dt: 0.02, steps: 10, tolerance: 1.0e-12}";
  const RunResult fell = run_simulation(model_from_yaml(coupling_yaml(o)));
  ASSERT_TRUE(fell.report.converged) << fell.report.message;
  const double h = 0.02, n = 10;
  const double expected = 9.81 * h * h * n * (n + 1) / 2.0;
  const double drop = -probe(fell, "bottom").displacement.z();
  std::printf("[ coupling ] without tissue: drop after %.2f s = %.6e m, g h^2 n (n + 1) / 2 = %.6e m\n", h * n, drop, expected);
  EXPECT_NEAR(drop, expected, 1e-8 * expected);

  // The same dynamics with the tissue stay bounded near the static sag.
  o.tissue = true;
  o.solver = "{kind: implicit_euler, dt: 0.02, steps: 10, tolerance: 1.0e-10}";
  const RunResult swung = run_simulation(model_from_yaml(coupling_yaml(o)));
  ASSERT_TRUE(swung.report.converged) << swung.report.message;
  const double swing = -probe(swung, "bottom").displacement.z();
  std::printf("[ coupling ] with tissue, same dynamics: displacement %.4e m (static sag %.4e m)\n", swing, sag);
  EXPECT_LT(std::abs(swing), 2.5 * sag);
  EXPECT_LT(std::abs(swing), 0.1 * expected);
}

TEST(TissueCoupling, LumpedMassesArePositiveAndSumToTheBodies) {
  const Model model = model_from_yaml(coupling_yaml(CouplingOptions{}));
  double total = 0.0, smallest = INFINITY;
  for (const FrameInertia& fi : model.frame_inertia) {
    total += fi.mass;
    smallest = std::min(smallest, fi.mass);
  }
  std::printf("[ coupling ] lumped masses: total %.6f kg, smallest %.3e kg\n", total, smallest);
  EXPECT_NEAR(total, 500.0 + 500.0 + 50.0, 1e-9 * 1050.0);
  EXPECT_GT(smallest, 0.0);
}

}  // namespace
}  // namespace fascia::test
