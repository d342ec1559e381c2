// Lumped masses of a moving-least-squares tissue: MLS weights can be negative, and the frame
// masses lent "as a rigid body would" (SPEC section 5) must still form a positive
// semi-definite mass matrix of the right total, or the dynamics is unstable.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cstdio>

#include "fascia/forces/frame_kinematics.hpp"
#include "fascia/forces/mass.hpp"
#include "fascia/builders/body_builder.hpp"
#include "fascia/model/state.hpp"
#include "tissue/tissue_test_support.hpp"

namespace fascia::test {
namespace {

TEST(TissueMass, LumpedMassIsPositiveSemiDefiniteDespiteNegativeWeights) {
  Model model;
  TissueDefinition def = tissue_of(BoxShape{Vec3::Zero(), Vec3(0.06, 0.04, 0.03)}, 0.015);
  def.point_radius = 0.004;
  const int b = add_tissue_body(model, def);
  compute_frame_inertia(model);
  const IntegrationTable& t = model.bodies[b].points;
  int negative = 0;
  for (double w : t.weight) negative += w < 0.0;
  std::printf("[ tissue mass ] %d frames, %d points, %d of %d weights negative\n", model.frame_count(), t.size(),
              negative, t.entry_count());
  ASSERT_GT(negative, 0) << "the test needs a cloud with negative MLS weights";

  double volume = 0.0;
  for (double v : t.volume) volume += v;
  FrameRotations r;
  r.update(model, make_rest_state(model));
  const std::vector<Mat6> mass = lumped_mass(model, r);
  double total = 0.0, smallest = 0.0, largest = 0.0;
  for (const Mat6& m : mass) {
    total += m(0, 0);
    const Eigen::SelfAdjointEigenSolver<Mat6> eig(0.5 * (m + m.transpose()));
    smallest = std::min(smallest, eig.eigenvalues().minCoeff());
    largest = std::max(largest, eig.eigenvalues().maxCoeff());
  }
  const double expected = *def.density * volume;
  EXPECT_NEAR(total, expected, 1e-12 * expected);
  EXPECT_GE(smallest, -1e-12 * largest) << "a frame's lumped mass is indefinite";
}

}  // namespace
}  // namespace fascia::test
