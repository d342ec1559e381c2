#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "shape/radial_test_support.hpp"

namespace fascia::test {
namespace {

/// Support radius in spacings: every point of the jittered clouds has several frames within it.
constexpr double kSupportSpacings = 2.2;

std::unique_ptr<ShapeFunction> wendland(const std::vector<Vec3>& frames, double spacing) {
  RadialOptions options;
  options.support_radius = kSupportSpacings * spacing;
  return make_wendland(frames, options);
}

TEST(Wendland, PartitionOfUnityFiniteDifferencesAndHull) { check_radial_properties(wendland, 30); }

TEST(Wendland, FailsThePatchTestOnIrregularClouds) {
  // SPEC 6b item 2: normalised Wendland reproduces constants only. Measured and reported.
  EXPECT_GT(report_patch_error("wendland (h = 2.2 spacings)", wendland, 200), 1e-3);
}

TEST(Wendland, NeighboursAreTheFramesWithinTheSupport) {
  const FrameGrid grid = grid_cases().front().grid;
  const std::vector<Vec3> frames = jittered_frames(grid, kJitter, 9);
  const double radius = kSupportSpacings * grid_spacing(grid);
  const auto shape = wendland(frames, grid_spacing(grid));
  for (const Vec3& p : random_points(grid, 20, 10)) {
    std::vector<Neighbour> n;
    shape->evaluate(p, n);
    int inside = 0;
    for (const Vec3& x : frames) inside += (x - p).norm() < radius;
    EXPECT_EQ(static_cast<int>(n.size()), inside);
    for (const Neighbour& k : n) EXPECT_GT(k.weight, 0.0);
  }
}

TEST(Wendland, ThrowsWhenTheSupportIsTooSmall) {
  const std::vector<Vec3> frames = {Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY()};
  RadialOptions options;
  options.support_radius = 0.1;
  const auto shape = make_wendland(frames, options);
  std::vector<Neighbour> n;
  try {
    shape->evaluate(Vec3(0.5, 0.5, 0.0), n);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("support radius is too small"), std::string::npos) << e.what();
  }
  options.support_radius = 0.0;
  EXPECT_THROW(make_wendland(frames, options), std::invalid_argument);
  options.support_radius = -1.0;
  EXPECT_THROW(make_wendland(frames, options), std::invalid_argument);
  options.support_radius = 1.0;
  EXPECT_EQ(make_wendland(frames, options)->name(), "wendland");
}

}  // namespace
}  // namespace fascia::test
