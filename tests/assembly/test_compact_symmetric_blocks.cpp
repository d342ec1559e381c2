/// @file
/// CompactSymmetricBlocks: its product equals the 6x6 block product of the same symmetric matrix
/// for a mix of three-translation nodes (rotation rows and columns masked, as for FEM and shell
/// nodes) and six-DOF frames, keeps exactly the node-node blocks as 3x3, and stays right when
/// it is refilled with other values.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include "fascia/assembly/block_sparse_matrix.hpp"
#include "fascia/assembly/compact_symmetric_blocks.hpp"

namespace fascia {
namespace {

constexpr int kFrames = 60;
constexpr int kNodes = 35;  ///< frames 0..34 are nodes: three translations, rotations masked

std::vector<std::pair<int, int>> random_pairs(std::mt19937& rng) {
  std::uniform_int_distribution<int> frame(0, kFrames - 1);
  std::vector<std::pair<int, int>> pairs;
  for (int k = 0; k < 400; ++k) {
    const int i = frame(rng), j = frame(rng);
    if (i < j) pairs.emplace_back(i, j);
  }
  return pairs;
}

/// Random symmetric values on the pattern, with the nodes' rotation rows and columns zeroed and
/// their rotation diagonal set to 1 (what MechanicalSystem::mask_blocks does).
void fill_symmetric(BlockSparseMatrix& A, std::mt19937& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  A.for_each_block([&](int i, int j, Mat6& b) {
    if (i > j) return;
    for (int k = 0; k < 36; ++k) b.data()[k] = normal(rng);
    if (i == j) b = 0.5 * (b + b.transpose()).eval();
  });
  A.for_each_block([&](int i, int j, Mat6& b) {
    if (i > j) b = A.block(A.block_index(j, i)).transpose();
  });
  A.for_each_block([&](int i, int j, Mat6& b) {
    if (i < kNodes) b.bottomRows<3>().setZero();
    if (j < kNodes) b.rightCols<3>().setZero();
    if (i == j && i < kNodes) b.bottomRightCorner<3, 3>().setIdentity();
  });
}

double relative_difference(const VecX& a, const VecX& b) { return (a - b).norm() / b.norm(); }

TEST(CompactSymmetricBlocks, ProductEqualsTheBlockProductWithNodeBlocksAs3x3) {
  std::mt19937 rng(3);
  BlockSparseMatrix A;
  A.build_pattern(kFrames, random_pairs(rng));
  std::normal_distribution<double> normal(0.0, 1.0);
  VecX x(6 * kFrames);
  for (int k = 0; k < x.size(); ++k) x[k] = normal(rng);
  CompactSymmetricBlocks compact;
  for (int fill = 0; fill < 3; ++fill) {  // refilled in place: the same storage, new values
    fill_symmetric(A, rng);
    compact.assign(A);
    int node_pairs = 0;
    A.for_each_block([&](int i, int j, const Mat6&) { node_pairs += (i != j && i < kNodes && j < kNodes); });
    EXPECT_EQ(compact.translation_block_count(), node_pairs);
    EXPECT_EQ(compact.translation_block_count() + compact.full_block_count(), A.block_count());
    VecX expected, y;
    A.multiply(x, expected);
    compact.multiply(x, y);
    EXPECT_LT(relative_difference(y, expected), 1e-14) << fill;
  }
}

TEST(CompactSymmetricBlocks, ANaNInANodeBlockReachesTheProduct) {
  std::mt19937 rng(5);
  BlockSparseMatrix A;
  A.build_pattern(kFrames, random_pairs(rng));
  fill_symmetric(A, rng);
  int target = -1;
  A.for_each_block([&](int i, int j, const Mat6&) {
    if (target < 0 && i != j && i < kNodes && j < kNodes) target = A.block_index(i, j);
  });
  ASSERT_GE(target, 0);
  A.block(target)(4, 1) = std::nan("");  // in a row the compact copy would drop
  CompactSymmetricBlocks compact;
  compact.assign(A);
  VecX x = VecX::Ones(6 * kFrames), y;
  compact.multiply(x, y);
  EXPECT_FALSE(y.allFinite());
}

}  // namespace
}  // namespace fascia
