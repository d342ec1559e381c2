#include <gtest/gtest.h>

#include <map>

#include "fascia/shape/grid_cell.hpp"
#include "fascia/shape/shape_factory.hpp"
#include "shape/shape_test_support.hpp"

namespace fascia::test {
namespace {

constexpr int kPoints = 40;

TEST(Linear, PartitionOfUnityAndFiniteDifferences) {
  for (const GridCase& c : grid_cases()) {
    SCOPED_TRACE(c.name);
    const auto shape = make_linear(c.grid);
    const double h = grid_spacing(c.grid);
    for (const Vec3& p : random_points(c.grid, kPoints, 21, 0.0, 0.3)) {
      expect_partition_of_unity(*shape, p, h);
      expect_gradients_match_fd(*shape, p, c.grid.frame_count(), h);
      expect_gradients_in_subspace(*shape, p, grid_projector(c.grid));
    }
  }
}

TEST(Linear, SimplexNeighboursWithNonNegativeWeights) {
  const int expected[] = {4, 3, 2};
  int index = 0;
  for (const GridCase& c : grid_cases()) {
    SCOPED_TRACE(c.name);
    const auto shape = make_linear(c.grid);
    for (const Vec3& p : random_points(c.grid, kPoints, 22)) {
      std::vector<Neighbour> n;
      shape->evaluate(p, n);
      EXPECT_EQ(static_cast<int>(n.size()), expected[index]);
      for (const Neighbour& k : n) EXPECT_GE(k.weight, -kIdentityTolerance);
    }
    ++index;
  }
}

TEST(Linear, ReproducesLinearFieldsExactly) {
  for (const GridCase& c : grid_cases()) {
    SCOPED_TRACE(c.name);
    const auto shape = make_linear(c.grid);
    const std::vector<Vec3> frames = grid_frames(c.grid);
    const Mat3 projector = grid_projector(c.grid);
    std::vector<Vec3> points = random_points(c.grid, kPoints, 23, 0.0, 0.5);
    const std::vector<Vec3> outside = random_points(c.grid, kPoints, 24, -0.05);
    points.insert(points.end(), outside.begin(), outside.end());
    for (const Vec3& p : points) {
      const Vec3 projected = c.grid.origin + projector * (p - c.grid.origin);
      EXPECT_LT((weighted_position(*shape, p, frames) - projected).norm(), kIdentityTolerance);
      EXPECT_LT((gradient_moment(*shape, p, frames) - projector).norm(), kIdentityTolerance);
    }
  }
}

TEST(Linear, GradientsAreConstantPerSimplexAndCubeHasSixSimplices) {
  const FrameGrid grid = tilted_grid({2, 2, 2}, {1.0, 1.0, 1.0});
  const auto shape = make_linear(grid);
  // Gradient sets of many points of the unit cube: the distinct ones are the 6 tetrahedra.
  std::map<std::vector<long long>, int> simplices;
  for (const Vec3& p : random_points(grid, 400, 25)) {
    const MatX g = dense_gradients(*shape, p, grid.frame_count());
    std::vector<long long> key;
    for (Eigen::Index i = 0; i < g.size(); ++i) key.push_back(std::llround(g.data()[i] * 1e6));
    ++simplices[key];
  }
  EXPECT_EQ(simplices.size(), 6u);
}

TEST(Linear, TiesAreBrokenDeterministically) {
  const FrameGrid grid = tilted_grid({3, 3, 3}, {1.0, 1.0, 1.0});
  const auto shape = make_linear(grid);
  // The cell centre has u = (1/2, 1/2, 1/2): all coordinates tie.
  GridCell cell;
  cell.dimension = 3;
  cell.axes = {0, 1, 2};
  cell.corner = {1, 0, 1};
  const Vec3 centre = cell_point(grid, cell, {0.5, 0.5, 0.5});
  std::vector<Neighbour> first, second;
  shape->evaluate(centre, first);
  shape->evaluate(centre, second);
  ASSERT_EQ(first.size(), second.size());
  double sum = 0.0;
  for (size_t i = 0; i < first.size(); ++i) {
    EXPECT_EQ(first[i].frame, second[i].frame);
    EXPECT_EQ(first[i].weight, second[i].weight);
    sum += first[i].weight;
  }
  EXPECT_NEAR(sum, 1.0, kIdentityTolerance);
  EXPECT_EQ(shape->name(), "linear");
}

}  // namespace
}  // namespace fascia::test
