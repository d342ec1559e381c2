#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <stdexcept>
#include <utility>

#include "fascia/shape/affine_hull.hpp"
#include "fascia/shape/bucket_grid.hpp"
#include "shape/shape_test_support.hpp"

namespace fascia::test {
namespace {

TEST(AffineHull, DimensionOfGridClouds) {
  const int expected[] = {3, 2, 1};
  int index = 0;
  for (const GridCase& c : grid_cases()) {
    const AffineHull hull = affine_hull(jittered_frames(c.grid, 0.3, 3));
    EXPECT_EQ(hull.dimension, expected[index++]) << c.name;
    EXPECT_LT((hull.projector - grid_projector(c.grid)).norm(), kIdentityTolerance) << c.name;
    EXPECT_LT((hull.projector * hull.projector - hull.projector).norm(), kIdentityTolerance) << c.name;
  }
}

TEST(AffineHull, SinglePointAndEmptyCloud) {
  const AffineHull hull = affine_hull({Vec3(1, 2, 3), Vec3(1, 2, 3)});
  EXPECT_EQ(hull.dimension, 0);
  EXPECT_EQ(hull.projector.norm(), 0.0);
  EXPECT_THROW(affine_hull({}), std::invalid_argument);
}

TEST(AffineHull, CoordinatesAreIsometricInTheHull) {
  const FrameGrid grid = grid_cases()[1].grid;
  const std::vector<Vec3> frames = jittered_frames(grid, 0.3, 4);
  const AffineHull hull = affine_hull(frames);
  for (size_t i = 1; i < frames.size(); ++i) {
    const double world = (frames[i] - frames[0]).norm();
    const double local = (hull.coordinates(frames[i]) - hull.coordinates(frames[0])).norm();
    EXPECT_NEAR(world, local, kIdentityTolerance);
  }
}

/// Brute-force k nearest, sorted by (distance, index).
std::vector<int> brute_nearest(const std::vector<Vec3>& points, const Vec3& q, int k) {
  std::vector<std::pair<double, int>> all;
  for (size_t i = 0; i < points.size(); ++i) all.emplace_back((points[i] - q).squaredNorm(), static_cast<int>(i));
  std::sort(all.begin(), all.end());
  std::vector<int> out;
  for (int i = 0; i < std::min<int>(k, static_cast<int>(all.size())); ++i) out.push_back(all[static_cast<size_t>(i)].second);
  return out;
}

TEST(BucketGrid, NearestAndWithinMatchBruteForce) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  // A volume cloud and a planar one (third coordinate 0), queries inside and outside.
  for (int flat = 0; flat < 2; ++flat) {
    std::vector<Vec3> points;
    for (int i = 0; i < 500; ++i) points.emplace_back(u(rng), 0.5 * u(rng), flat ? 0.0 : 2.0 * u(rng));
    const BucketGrid grid(points, 0.15);
    for (int s = 0; s < 100; ++s) {
      const Vec3 q(1.5 * u(rng), 1.5 * u(rng), flat ? 0.0 : 3.0 * u(rng));
      std::vector<int> found;
      grid.nearest(q, 9, found);
      EXPECT_EQ(found, brute_nearest(points, q, 9));
      grid.within(q, 0.4, found);
      std::vector<int> expected;
      for (size_t i = 0; i < points.size(); ++i) {
        if ((points[i] - q).norm() < 0.4) expected.push_back(static_cast<int>(i));
      }
      EXPECT_EQ(found, expected);
    }
  }
}

TEST(BucketGrid, TinyCellSizeStaysBounded) {
  std::vector<Vec3> points = {Vec3::Zero(), Vec3(1e3, 1e3, 1e3)};
  const BucketGrid grid(points, 1e-6);  // would be 1e27 cells without the cap
  std::vector<int> found;
  grid.nearest(Vec3(900, 900, 900), 1, found);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0], 1);
}

}  // namespace
}  // namespace fascia::test
