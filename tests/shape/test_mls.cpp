#include <gtest/gtest.h>

#include <cstdio>
#include <stdexcept>
#include <string>

#include "shape/radial_test_support.hpp"

namespace fascia::test {
namespace {

/// Support radius in spacings, as the tissue default (kTissueSupportFactor).
constexpr double kSupportSpacings = 2.2;

std::unique_ptr<ShapeFunction> mls(const std::vector<Vec3>& frames, double spacing) {
  RadialOptions options;
  options.support_radius = kSupportSpacings * spacing;
  return make_mls(frames, options);
}

TEST(Mls, PartitionOfUnityFiniteDifferencesAndHull) { check_radial_properties(mls, 30); }

TEST(Mls, ReproducesLinearFieldsOnRegularAndJitteredClouds) {
  // sum_i w_i x_i = p (in the hull) and sum_i x_i grad w_i^T = P, to round-off, at every point.
  unsigned seed = 400;
  for (const CloudCase& c : cloud_cases()) {
    SCOPED_TRACE(c.name);
    const double h = grid_spacing(c.grid);
    const auto shape = mls(c.frames, h);
    const Mat3 projector = grid_projector(c.grid);
    double worst_position = 0.0, worst_moment = 0.0;
    for (const Vec3& p : random_points(c.grid, 200, seed++, 0.0, 0.3)) {
      const Vec3 foot = c.grid.origin + projector * (p - c.grid.origin);
      worst_position = std::max(worst_position, (weighted_position(*shape, p, c.frames) - foot).norm() / h);
      worst_moment = std::max(worst_moment, (gradient_moment(*shape, p, c.frames) - projector).cwiseAbs().maxCoeff());
    }
    std::printf("[ patch    ] mls %s: max |sum w x - p| / h = %.2e, max |sum x grad w^T - P| = %.2e (200 points)\n",
                c.name.c_str(), worst_position, worst_moment);
    EXPECT_LT(worst_position, 1e-11);
    EXPECT_LT(worst_moment, 1e-10);
  }
}

TEST(Mls, ShepardAndWendlandDoNotReproduceTheSameClouds) {
  // The contrast the MLS correction removes (SPEC 6b item 2), on the same jittered clouds.
  const auto wendland = [](const std::vector<Vec3>& frames, double spacing) {
    RadialOptions options;
    options.support_radius = kSupportSpacings * spacing;
    return make_wendland(frames, options);
  };
  EXPECT_GT(report_patch_error("wendland (h = 2.2 spacings)", wendland, 100), 1e-3);
  EXPECT_LT(report_patch_error("mls (h = 2.2 spacings)", mls, 100), 1e-10);
}

TEST(Mls, AFlatNeighbourhoodInAVolumeCloudUsesItsPlane) {
  // A volume cloud whose frames near the origin all lie in z = 0 (a sheet of frames glued to a
  // block far away): there the basis drops z, the weights reproduce x and y, the gradients
  // match finite differences, and nothing is NaN.
  std::vector<Vec3> frames;
  for (int i = -3; i <= 3; ++i)
    for (int j = -3; j <= 3; ++j) frames.emplace_back(0.5 * i + 0.01 * j * j, 0.5 * j - 0.02 * i, 0.0);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) frames.emplace_back(0.5 * i, 0.5 * j, 10.0);
  RadialOptions options;
  options.support_radius = 1.1;
  const auto shape = make_mls(frames, options);
  const Vec3 p(0.13, -0.21, 0.0);
  const Mat3 in_plane = Vec3(1, 1, 0).asDiagonal();
  EXPECT_LT((weighted_position(*shape, p, frames) - p).norm(), 1e-12);
  EXPECT_LT((gradient_moment(*shape, p, frames) * in_plane - in_plane).cwiseAbs().maxCoeff(), 1e-11);
  expect_partition_of_unity(*shape, p, 0.5);
  expect_gradients_match_fd(*shape, p, static_cast<int>(frames.size()), 0.5);
}

TEST(Mls, GrowsTheRadiusWhereTooFewFramesAreNear) {
  // Four frames of a tetrahedron 1 apart, support 0.6: a point near one vertex first sees one
  // frame; the radius grows until all four are in, and the weights are then linear.
  const std::vector<Vec3> frames = {Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};
  RadialOptions options;
  options.support_radius = 0.6;
  const auto shape = make_mls(frames, options);
  const Vec3 p(0.2, 0.1, 0.15);
  std::vector<Neighbour> n;
  shape->evaluate(p, n);
  EXPECT_EQ(n.size(), 4u);
  EXPECT_LT((weighted_position(*shape, p, frames) - p).norm(), 1e-12);
  EXPECT_LT((gradient_moment(*shape, p, frames) - Mat3::Identity()).cwiseAbs().maxCoeff(), 1e-11);
}

TEST(Mls, ThrowsNamingThePointWhenNoFrameIsNear) {
  const std::vector<Vec3> frames = {Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};
  RadialOptions options;
  options.support_radius = 0.1;
  const auto shape = make_mls(frames, options);
  std::vector<Neighbour> n;
  try {
    shape->evaluate(Vec3(40.0, 0.0, 0.0), n);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("(40, 0, 0)"), std::string::npos) << what;
    EXPECT_NE(what.find("support_radius"), std::string::npos) << what;
  }
  options.support_radius = 0.0;
  EXPECT_THROW(make_mls(frames, options), std::invalid_argument);
  EXPECT_THROW(make_mls({}, RadialOptions{8, 2.0, 1.0}), std::invalid_argument);
  options.support_radius = 2.0;
  EXPECT_EQ(make_mls(frames, options)->name(), "mls");
}

}  // namespace
}  // namespace fascia::test
