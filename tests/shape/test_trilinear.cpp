#include <gtest/gtest.h>

#include <stdexcept>

#include "fascia/shape/shape_factory.hpp"
#include "shape/shape_test_support.hpp"

namespace fascia::test {
namespace {

constexpr int kPoints = 40;

TEST(Trilinear, PartitionOfUnityAndFiniteDifferences) {
  for (const GridCase& c : grid_cases()) {
    SCOPED_TRACE(c.name);
    const auto shape = make_trilinear(c.grid);
    const double h = grid_spacing(c.grid);
    for (const Vec3& p : random_points(c.grid, kPoints, 11, 0.0, 0.3)) {
      expect_partition_of_unity(*shape, p, h);
      expect_gradients_match_fd(*shape, p, c.grid.frame_count(), h);
      expect_gradients_in_subspace(*shape, p, grid_projector(c.grid));
    }
  }
}

TEST(Trilinear, NeighbourCountFollowsDimension) {
  const int expected[] = {8, 4, 2};
  int index = 0;
  for (const GridCase& c : grid_cases()) {
    const auto shape = make_trilinear(c.grid);
    std::vector<Neighbour> n;
    shape->evaluate(random_points(c.grid, 1, 5).front(), n);
    EXPECT_EQ(static_cast<int>(n.size()), expected[index++]) << c.name;
  }
}

TEST(Trilinear, ReproducesLinearFieldsExactly) {
  for (const GridCase& c : grid_cases()) {
    SCOPED_TRACE(c.name);
    const auto shape = make_trilinear(c.grid);
    const std::vector<Vec3> frames = grid_frames(c.grid);
    const Mat3 projector = grid_projector(c.grid);
    // Points inside, through the thickness, and slightly outside the grid (extrapolated cell).
    std::vector<Vec3> points = random_points(c.grid, kPoints, 12, 0.0, 0.5);
    const std::vector<Vec3> outside = random_points(c.grid, kPoints, 13, -0.05);
    points.insert(points.end(), outside.begin(), outside.end());
    for (const Vec3& p : points) {
      const Vec3 projected = c.grid.origin + projector * (p - c.grid.origin);
      EXPECT_LT((weighted_position(*shape, p, frames) - projected).norm(), kIdentityTolerance);
      EXPECT_LT((gradient_moment(*shape, p, frames) - projector).norm(), kIdentityTolerance);
    }
  }
}

TEST(Trilinear, InterpolatesAtFrames) {
  const FrameGrid grid = grid_cases().front().grid;
  const auto shape = make_trilinear(grid);
  const std::vector<Vec3> frames = grid_frames(grid);
  for (int i = 0; i < grid.frame_count(); ++i) {
    const VecX w = dense_weights(*shape, frames[static_cast<size_t>(i)], grid.frame_count());
    EXPECT_NEAR(w[i], 1.0, kIdentityTolerance);
    EXPECT_NEAR(w.sum(), 1.0, kIdentityTolerance);
  }
}

TEST(Trilinear, RejectsInvalidGrids) {
  FrameGrid grid;
  grid.count = {0, 2, 2};
  EXPECT_THROW(make_trilinear(grid), std::invalid_argument);
  grid.count = {2, 2, 2};
  grid.axis[1] = Vec3(1, 1, 0);
  EXPECT_THROW(make_trilinear(grid), std::invalid_argument);
  EXPECT_EQ(make_trilinear(FrameGrid{})->name(), "trilinear");
}

}  // namespace
}  // namespace fascia::test
