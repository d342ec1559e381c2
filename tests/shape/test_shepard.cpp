#include <gtest/gtest.h>

#include <stdexcept>

#include "shape/radial_test_support.hpp"

namespace fascia::test {
namespace {

std::unique_ptr<ShapeFunction> shepard(const std::vector<Vec3>& frames, double /*spacing*/) {
  return make_shepard(frames, RadialOptions{});
}

TEST(Shepard, PartitionOfUnityFiniteDifferencesAndHull) { check_radial_properties(shepard, 30); }

TEST(Shepard, FailsThePatchTestOnIrregularClouds) {
  // SPEC 6b item 2: Shepard reproduces constants only. The error is measured and reported.
  EXPECT_GT(report_patch_error("shepard (k = 8, p = 2)", shepard, 200), 1e-3);
}

TEST(Shepard, UsesTheKNearestFrames) {
  const FrameGrid grid = grid_cases().front().grid;
  const std::vector<Vec3> frames = jittered_frames(grid, kJitter, 7);
  RadialOptions options;
  options.neighbours = 5;
  const auto shape = make_shepard(frames, options);
  for (const Vec3& p : random_points(grid, 20, 8)) {
    std::vector<Neighbour> n;
    shape->evaluate(p, n);
    ASSERT_EQ(n.size(), 5u);
    // No frame outside the neighbour set is nearer than the farthest one inside.
    double farthest = 0.0;
    for (const Neighbour& k : n) farthest = std::max(farthest, (frames[static_cast<size_t>(k.frame)] - p).norm());
    int nearer = 0;
    for (const Vec3& x : frames) nearer += (x - p).norm() <= farthest;
    EXPECT_EQ(nearer, 5);
  }
}

TEST(Shepard, NeighbourCountIsClampedToTheFrameCount) {
  const std::vector<Vec3> frames = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  RadialOptions options;
  options.neighbours = 20;
  std::vector<Neighbour> n;
  make_shepard(frames, options)->evaluate(Vec3(0.3, 0.2, 0.0), n);
  EXPECT_EQ(n.size(), 3u);
}

TEST(Shepard, CoincidentPointTakesTheFrame) {
  const FrameGrid grid = grid_cases()[1].grid;
  const std::vector<Vec3> frames = grid_frames(grid);
  const auto shape = make_shepard(frames, RadialOptions{});
  std::vector<Neighbour> n;
  shape->evaluate(frames[7], n);
  ASSERT_EQ(n.size(), 1u);
  EXPECT_EQ(n[0].frame, 7);
  EXPECT_EQ(n[0].weight, 1.0);
  EXPECT_EQ(n[0].gradient.norm(), 0.0);
}

TEST(Shepard, RejectsInvalidOptions) {
  const std::vector<Vec3> frames = {Vec3::Zero(), Vec3::UnitX()};
  RadialOptions options;
  options.neighbours = 0;
  EXPECT_THROW(make_shepard(frames, options), std::invalid_argument);
  options = RadialOptions{};
  options.exponent = 0.0;
  EXPECT_THROW(make_shepard(frames, options), std::invalid_argument);
  EXPECT_THROW(make_shepard({}, RadialOptions{}), std::invalid_argument);
  EXPECT_EQ(make_shepard(frames, RadialOptions{})->name(), "shepard");
}

}  // namespace
}  // namespace fascia::test
