// The paper's figure 5 (SPEC section 8): a line of 10 frames with collinear integration points,
// one end fixed, the other turned half a turn about the axis in load steps. Every cell of a
// uniform rod contributes an energy that depends on the twist across it alone, so the
// equilibrium twist grows linearly along the rod, and the two supports exert opposite torques.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <sstream>

#include "solve/solve_test_support.hpp"

namespace fascia {
namespace {

using test::probe;

/// Twist of each frame against the linear profile (rad): the equilibrium is exactly linear by
/// symmetry; Newton's tolerance leaves far less.
constexpr double kTwistProfileTolerance = 1e-3;
/// Torque balance of the two supports about the axis (relative): the internal forces sum to
/// zero, so it holds to the residual of the solve.
constexpr double kTorqueBalance = 1e-6;

constexpr int kFrames = 10;
constexpr double kLength = 9.0;  // m, frame spacing 1 m

std::string twisted_rod_yaml(int load_steps, const std::string& shape) {
  std::ostringstream s;
  s << "bodies:\n"
       "  - name: rod\n"
       "    geometry: {rod: {from: [0, 0, 0], to: [" << kLength << ", 0, 0], area: 0.01}}\n"
       "    frames: {grid: [" << kFrames << "]}\n"
       "    integration: {per_cell: 5}\n"
       "    shape_function: " << shape << "\n"
       "    material: {law: stvk, young: 1.0e4, poisson: 0.3}\n"
       "    mass: 1\n"
       "constraints:\n"
       "  - {body: rod, region: {box: {min: [-0.01, -1, -1], max: [0.01, 1, 1]}}, fix: all}\n"
       "  - body: rod\n"
       "    region: {box: {min: [" << kLength - 0.01 << ", -1, -1], max: [" << kLength + 0.01 << ", 1, 1]}}\n"
       "    rotate: {axis: [1, 0, 0], angle_deg: 180, center: [" << kLength << ", 0, 0]}\n"
       "solver: {kind: static, load_steps: " << load_steps << ", tolerance: 1.0e-10, max_iterations: 100}\n"
       "probes:\n";
  for (int k = 0; k < kFrames; ++k) s << "  - {name: f" << k << ", body: rod, frame_near: [" << k * kLength / (kFrames - 1) << ", 0, 0]}\n";
  return s.str();
}

TEST(RodTwist, HalfTurnTwistsLinearlyWithBalancedTorques) {
  for (const char* shape : {"trilinear", "linear"}) {
    SCOPED_TRACE(shape);
    const Model model = test::model_from_yaml(twisted_rod_yaml(8, shape));
    ASSERT_EQ(model.frame_count(), kFrames);
    EXPECT_EQ(model.bodies[0].points.size(), (kFrames - 1) * 5);  // 45 points: per_cell 5 in 9 cells
    const RunResult r = run_simulation(model);
    ASSERT_TRUE(r.report.converged) << r.report.message;
    std::cout << "[ twist   ] " << shape << ": " << r.report.steps << " load steps, " << r.report.newton_iterations
              << " Newton iterations; twist:";
    double worst = 0.0;
    for (int k = 0; k < kFrames; ++k) {
      std::string name = "f";  // (not "f" + to_string: GCC 12 warns falsely, -Wrestrict)
      name += std::to_string(k);
      const ProbeResult& p = probe(r, name);
      ASSERT_TRUE(p.rotation_vector.has_value());
      double twist = p.rotation_vector->x();
      const double expected = M_PI * k / (kFrames - 1);
      if (k == kFrames - 1 && twist < 0.0) twist += 2.0 * M_PI;  // a half turn is +-pi
      std::cout << " " << twist;
      worst = std::max(worst, std::abs(twist - expected));
      // The twist is about the axis only, and the frames stay on it.
      EXPECT_LT(std::hypot(p.rotation_vector->y(), p.rotation_vector->z()), kTwistProfileTolerance);
      EXPECT_LT(std::hypot(p.displacement.y(), p.displacement.z()), 1e-9 * kLength);
    }
    std::cout << "\n[ twist   ] worst deviation from the linear profile " << worst << " rad\n";
    EXPECT_LT(worst, kTwistProfileTolerance);
    ASSERT_EQ(r.reactions.size(), 2u);
    const double t0 = r.reactions[0].torque.x(), t1 = r.reactions[1].torque.x();
    std::cout << "[ twist   ] reaction torques about the axis: fixed end " << t0 << " N m, turned end " << t1 << " N m\n";
    EXPECT_GT(std::abs(t1), 0.0);
    EXPECT_LT(t0 * t1, 0.0);  // opposite
    EXPECT_LT(std::abs(t0 + t1), kTorqueBalance * std::abs(t1));
  }
}

}  // namespace
}  // namespace fascia
