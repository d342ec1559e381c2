/// @file
/// The fused block-Jacobi CG (solve/block_jacobi_cg.hpp) against the reference iteration
/// (preconditioned_cg with the same preconditioner, separate Eigen expressions): the same
/// iterates to round-off on a system large enough for its threaded passes, the same bits with
/// any thread count, the exact solution of a diagonal system in one iteration, and the reports
/// of an exhausted budget and of negative curvature.

#include <gtest/gtest.h>

#include <random>

#include "fascia/forces/parallel_elasticity.hpp"
#include "fascia/solve/block_jacobi_cg.hpp"

namespace fascia {
namespace {

/// A symmetric positive definite system of `blocks` 6x6 blocks: a 1D chain of coupled blocks
/// (a stiffness of springs between neighbours) plus a random SPD diagonal block each.
struct Chain {
  SparseMatrix matrix;
  std::vector<Mat6> diagonal, inverse;
  LinearSystem system;
};

Chain chain(int blocks, unsigned seed, double shift = 0.0) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Chain c;
  const int n = 6 * blocks;
  std::vector<Eigen::Triplet<double>> t;
  c.diagonal.assign(static_cast<std::size_t>(blocks), Mat6::Zero());
  for (int i = 0; i < blocks; ++i) {
    Mat6 a;
    for (int r = 0; r < 6; ++r)
      for (int s = 0; s < 6; ++s) a(r, s) = u(rng);
    Mat6 d = a * a.transpose() + (6.0 + 2.0 - shift) * Mat6::Identity();
    if (i + 1 < blocks)
      for (int r = 0; r < 6; ++r) {
        t.emplace_back(6 * i + r, 6 * (i + 1) + r, -1.0);
        t.emplace_back(6 * (i + 1) + r, 6 * i + r, -1.0);
      }
    c.diagonal[static_cast<std::size_t>(i)] = d;
    for (int r = 0; r < 6; ++r)
      for (int s = 0; s < 6; ++s) t.emplace_back(6 * i + r, 6 * i + s, d(r, s));
  }
  c.matrix.resize(n, n);
  c.matrix.setFromTriplets(t.begin(), t.end());
  c.matrix.makeCompressed();
  c.inverse.resize(c.diagonal.size());
  for (std::size_t i = 0; i < c.diagonal.size(); ++i) c.inverse[i] = c.diagonal[i].inverse();
  c.system.matrix = &c.matrix;
  c.system.block_diagonal = c.diagonal;
  return c;
}

VecX random_rhs(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  VecX b(n);
  for (int i = 0; i < n; ++i) b[i] = g(rng);
  return b;
}

TEST(BlockJacobiCg, IteratesAsTheReferenceCgAndSolves) {
  const Chain c = chain(2000, 1);  // above the threaded passes' 512 blocks
  const VecX b = random_rhs(c.matrix.rows(), 2);
  for (int budget : {5, 40}) {
    SCOPED_TRACE(budget);
    VecX x_fused = VecX::Zero(b.size()), x_reference = VecX::Zero(b.size());
    CgWorkspace w1, w2;
    const LinearSolveReport fused = block_jacobi_cg(c.system, c.inverse, b, x_fused, 1e-10, budget, w1);
    const auto precondition = [&](const VecX& r, VecX& z) {
      z.resize(r.size());
      for (std::size_t i = 0; i < c.inverse.size(); ++i) z.segment<6>(6 * i) = c.inverse[i] * r.segment<6>(6 * i);
    };
    const LinearSolveReport reference = preconditioned_cg(c.system, precondition, b, x_reference, 1e-10, budget, w2);
    EXPECT_EQ(fused.iterations, reference.iterations);
    EXPECT_EQ(fused.success, reference.success);
    EXPECT_LT((x_fused - x_reference).norm(), 1e-11 * x_reference.norm());
    EXPECT_NEAR(fused.relative_residual, (b - c.matrix * x_fused).norm() / b.norm(), 1e-14);
    if (budget == 40) {
      EXPECT_TRUE(fused.success) << fused.message;
      EXPECT_LT(fused.relative_residual, 1e-9);
    } else {
      EXPECT_FALSE(fused.success);
      EXPECT_NE(fused.message.find("stopped after 5 iterations"), std::string::npos) << fused.message;
    }
  }
}

TEST(BlockJacobiCg, SameBitsWhateverTheThreadCount) {
  const Chain c = chain(1500, 3);
  const VecX b = random_rhs(c.matrix.rows(), 4);
  const int before = kernel_threads();
  VecX one;
  for (int threads : {1, 2, 3, 7}) {
    set_kernel_threads(threads);
    VecX x = VecX::Zero(b.size());
    CgWorkspace w;
    block_jacobi_cg(c.system, c.inverse, b, x, 1e-12, 30, w);
    if (threads == 1)
      one = x;
    else
      EXPECT_TRUE((x.array() == one.array()).all()) << threads << " threads";
  }
  set_kernel_threads(before);
}

TEST(BlockJacobiCg, ABlockDiagonalSystemTakesOneIteration) {
  Chain c = chain(600, 5);
  SparseMatrix diagonal_only(c.matrix.rows(), c.matrix.cols());
  std::vector<Eigen::Triplet<double>> t;
  for (std::size_t i = 0; i < c.diagonal.size(); ++i)
    for (int r = 0; r < 6; ++r)
      for (int s = 0; s < 6; ++s) t.emplace_back(6 * static_cast<int>(i) + r, 6 * static_cast<int>(i) + s, c.diagonal[i](r, s));
  diagonal_only.setFromTriplets(t.begin(), t.end());
  c.system.matrix = &diagonal_only;
  const VecX b = random_rhs(diagonal_only.rows(), 6);
  VecX x = VecX::Zero(b.size());
  CgWorkspace w;
  const LinearSolveReport r = block_jacobi_cg(c.system, c.inverse, b, x, 1e-12, 10, w);
  EXPECT_TRUE(r.success);
  EXPECT_EQ(r.iterations, 1);
  EXPECT_LT((diagonal_only * x - b).norm(), 1e-13 * b.norm());
}

TEST(BlockJacobiCg, ReportsNegativeCurvatureAndAPreconditionerOfTheWrongSize) {
  Chain c = chain(700, 7, /*shift=*/40.0);  // diagonal blocks with negative eigenvalues
  std::vector<Mat6> identity(c.diagonal.size(), Mat6::Identity());
  const VecX b = random_rhs(c.matrix.rows(), 8);
  VecX x = VecX::Zero(b.size());
  CgWorkspace w;
  const LinearSolveReport r = block_jacobi_cg(c.system, identity, b, x, 1e-12, 200, w);
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.message.find("non-positive curvature"), std::string::npos) << r.message;
  identity.pop_back();
  EXPECT_THROW(block_jacobi_cg(c.system, identity, b, x, 1e-12, 10, w), std::invalid_argument);
}

}  // namespace
}  // namespace fascia
