// CHOLMOD's factorisation behind the direct solver (solve/cholmod_factor.hpp): the solution of
// Eigen's LDLT, the supernodal factor where the fill is large, the exact inertia of indefinite
// matrices (through the LDLT fallback or CHOLMOD's simplicial LDLT), and the gauge guarantees of
// DirectSolver (a tiny pivot per zero-energy mode, the residual met) on a singular system.
#include <gtest/gtest.h>

#include <SuiteSparse_config.h>
#include <malloc.h>
#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <memory>
#include <numbers>
#include <vector>

#include "fascia/solve/cholmod_block_cache.hpp"
#include "fascia/solve/direct_solver.hpp"

namespace fascia {
namespace {

/// Relative agreement of two direct solutions of a well-conditioned system (round-off).
constexpr double kSolutionAgreement = 1e-11;
/// Relative agreement of the log-determinants (the sum of the logs of the pivots).
constexpr double kLogDetAgreement = 1e-11;

/// The 7-point Laplacian on an n^3 grid with Dirichlet boundaries, minus `shift` I. Its
/// eigenvalues are sum over the axes of 2 - 2 cos(k pi / (n + 1)), k = 1..n.
SparseMatrix grid_laplacian(int n, double shift) {
  std::vector<Eigen::Triplet<double>> t;
  const auto index = [n](int i, int j, int k) { return (k * n + j) * n + i; };
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const int r = index(i, j, k);
        t.emplace_back(r, r, 6.0 - shift);
        if (i + 1 < n) t.emplace_back(r, index(i + 1, j, k), -1.0), t.emplace_back(index(i + 1, j, k), r, -1.0);
        if (j + 1 < n) t.emplace_back(r, index(i, j + 1, k), -1.0), t.emplace_back(index(i, j + 1, k), r, -1.0);
        if (k + 1 < n) t.emplace_back(r, index(i, j, k + 1), -1.0), t.emplace_back(index(i, j, k + 1), r, -1.0);
      }
  SparseMatrix a(n * n * n, n * n * n);
  a.setFromTriplets(t.begin(), t.end());
  a.makeCompressed();
  return a;
}

/// The number of eigenvalues of grid_laplacian(n, shift) below zero, counted from the closed form.
int eigenvalues_below_shift(int n, double shift) {
  std::vector<double> axis;
  for (int k = 1; k <= n; ++k) axis.push_back(2.0 - 2.0 * std::cos(k * std::numbers::pi / (n + 1)));
  int count = 0;
  for (const double a : axis)
    for (const double b : axis)
      for (const double c : axis) count += a + b + c < shift;
  return count;
}

VecX some_right_hand_side(Eigen::Index n) {
  VecX b(n);
  for (Eigen::Index i = 0; i < n; ++i) b[i] = std::sin(0.37 * static_cast<double>(i) + 0.1);
  return b;
}

double log_abs_determinant(const VecX& pivots) { return pivots.array().abs().log().sum(); }
int negative_count(const VecX& pivots) { return static_cast<int>((pivots.array() < 0.0).count()); }

TEST(CholmodFactor, SupernodalFactorGivesTheSolutionAndDeterminantOfLdlt) {
  const SparseMatrix a = grid_laplacian(14, 0.0);  // 2,744 unknowns: enough fill for supernodes
  const VecX b = some_right_hand_side(a.rows());
  CholmodFactor cholmod;
  cholmod.analyzePattern(a);
  cholmod.factorize(a);
  ASSERT_EQ(cholmod.info(), Eigen::Success);
  EXPECT_TRUE(cholmod.supernodal());
  EXPECT_FALSE(cholmod.used_ldlt());
  SimplicialLdlt ldlt(a);
  ASSERT_EQ(ldlt.info(), Eigen::Success);
  const VecX reference = ldlt.solve(b);
  EXPECT_LT((cholmod.solve(b) - reference).norm() / reference.norm(), kSolutionAgreement);
  const double log_det = log_abs_determinant(ldlt.vectorD());
  EXPECT_NEAR(log_abs_determinant(cholmod.vectorD()), log_det, kLogDetAgreement * std::abs(log_det));
  EXPECT_EQ(negative_count(cholmod.vectorD()), 0);
}

TEST(CholmodFactor, IndefiniteMatrixHasTheExactInertiaAndTheLdltSolution) {
  const int n = 14;
  const double shift = 1.3;  // between eigenvalues: none of them is near zero
  const SparseMatrix a = grid_laplacian(n, shift);
  const VecX b = some_right_hand_side(a.rows());
  const int expected_negative = eigenvalues_below_shift(n, shift);
  ASSERT_GT(expected_negative, 10);
  CholmodFactor cholmod;
  cholmod.factorize(a);
  ASSERT_EQ(cholmod.info(), Eigen::Success);
  EXPECT_TRUE(cholmod.used_ldlt());  // the supernodal LLᵀ stopped; Eigen's LDLT took over
  EXPECT_EQ(negative_count(cholmod.vectorD()), expected_negative);
  const VecX x = cholmod.solve(b);
  EXPECT_LT((a * x - b).norm() / b.norm(), 1e-10);

  // The next matrix is positive definite: back to CHOLMOD's factor, which must be valid again
  // after the failed one.
  const SparseMatrix spd = grid_laplacian(n, 0.0);
  cholmod.factorize(spd);  // the LDLT first (the last matrix was indefinite), no negative pivot
  ASSERT_EQ(cholmod.info(), Eigen::Success);
  EXPECT_EQ(negative_count(cholmod.vectorD()), 0);
  cholmod.factorize(spd);
  ASSERT_EQ(cholmod.info(), Eigen::Success);
  EXPECT_FALSE(cholmod.used_ldlt());
  EXPECT_TRUE(cholmod.supernodal());
  const VecX y = cholmod.solve(b);
  EXPECT_LT((spd * y - b).norm() / b.norm(), 1e-12);
}

TEST(CholmodFactor, SmallSparseMatrixTakesTheSimplicialFactorWithItsInertia) {
  const int n = 4;  // 64 unknowns: too little fill for supernodes
  const double shift = 2.5;
  const SparseMatrix a = grid_laplacian(n, shift);
  CholmodFactor cholmod;
  cholmod.factorize(a);
  ASSERT_EQ(cholmod.info(), Eigen::Success);
  EXPECT_FALSE(cholmod.supernodal());
  EXPECT_EQ(negative_count(cholmod.vectorD()), eigenvalues_below_shift(n, shift));
  const VecX b = some_right_hand_side(a.rows());
  EXPECT_LT((a * cholmod.solve(b) - b).norm() / b.norm(), 1e-12);
}

TEST(CholmodFactor, NonFiniteMatrixFailsWithoutAnAnswer) {
  SparseMatrix a = grid_laplacian(6, 0.0);
  a.coeffRef(5, 5) = std::numeric_limits<double>::quiet_NaN();
  CholmodFactor cholmod;
  cholmod.factorize(a);
  EXPECT_NE(cholmod.info(), Eigen::Success);
  LinearSolverOptions o;
  SparseCholesky solver(o, "cholmod");
  LinearSystem system;
  system.matrix = &a;
  solver.factorize(system);
  VecX x;
  const LinearSolveReport r = solver.solve(some_right_hand_side(a.rows()), x);
  EXPECT_FALSE(r.success);
  EXPECT_FALSE(r.message.empty());
}

/// The Neumann Laplacian of an n^3 grid (singular: the constants), as a stand-in for a frame
/// model's gauge mode: DirectSolver's shift makes its pivot tiny, and a consistent right-hand
/// side is solved to the tolerance. (The round-off of that last pivot grows with the grid:
/// 1.8e-8 at n = 6, 5e-8 at n = 8, 2.5e-7 at n = 14, against the tiny-pivot threshold 1e-7.)
SparseMatrix neumann_laplacian(int n) {
  SparseMatrix a = grid_laplacian(n, 0.0);
  for (Eigen::Index j = 0; j < a.outerSize(); ++j) {
    double off = 0.0;
    for (SparseMatrix::InnerIterator it(a, j); it; ++it)
      if (it.row() != j) off += it.value();
    a.coeffRef(j, j) = -off;
  }
  return a;
}

TEST(CholmodFactor, DirectSolverCountsTheGaugePivotAndMeetsTheTolerance) {
  const SparseMatrix a = neumann_laplacian(8);  // 512 unknowns: CHOLMOD goes supernodal
  VecX b = some_right_hand_side(a.rows());
  b.array() -= b.mean();  // consistent: orthogonal to the null space
  LinearSystem system;
  system.matrix = &a;
  LinearSolverOptions o;
  for (const bool cholmod : {true, false}) {
    SCOPED_TRACE(cholmod ? "cholmod" : "ldlt");
    std::unique_ptr<LinearSolver> solver;
    if (cholmod) solver = std::make_unique<SparseCholesky>(o, "cholmod");
    else solver = std::make_unique<SparseLdlt>(o, "ldlt");
    solver->factorize(system);
    VecX x;
    const LinearSolveReport r = solver->solve(b, x);
    EXPECT_TRUE(r.success) << r.message;
    EXPECT_LE(r.relative_residual, o.tolerance);
    EXPECT_EQ(r.tiny_pivots, 1);
    EXPECT_EQ(r.negative_pivots, 0);
  }
}

long minor_page_faults() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_minflt;
}

/// CHOLMOD's temporaries come from the block cache (solve/cholmod_block_cache.hpp): with glibc
/// made to serve every block of 128 KiB or more by a fresh mmap (as its moving thresholds did on
/// the liver), refactorising the same matrix again and again faults in few new pages: 410 in 10
/// factorisations with the cache (its blocks under 256 KiB still come by mmap here), 9,310
/// without it (measured with the cache's install commented out).
TEST(CholmodFactor, RepeatedFactorisationsReuseTheirTemporaries) {
  mallopt(M_MMAP_THRESHOLD, 128 * 1024);  // this test's process only
  const SparseMatrix a = grid_laplacian(22, 0.0);  // 10,648 unknowns, supernodal
  CholmodFactor cholmod;
  cholmod.analyzePattern(a);
  for (int k = 0; k < 3; ++k) cholmod.factorize(a);  // warm: the blocks exist
  ASSERT_EQ(cholmod.info(), Eigen::Success);
  const long before = minor_page_faults();
  for (int k = 0; k < 10; ++k) cholmod.factorize(a);
  const long faults = minor_page_faults() - before;
  ASSERT_EQ(cholmod.info(), Eigen::Success);
  EXPECT_LT(faults, 1500) << faults << " page faults in 10 factorisations";
}

/// The cache's allocator: blocks keep their contents' size and alignment, calloc zeroes a reused
/// block, realloc keeps the contents, and a block from the C library is freed by it.
TEST(CholmodBlockCache, AllocatesLikeTheCLibrary) {
  use_block_cache_for_cholmod();
  SuiteSparse_config_struct& c = SuiteSparse_config;
  constexpr std::size_t kBytes = 3 * kCachedBlockBytes;
  auto* p = static_cast<unsigned char*>(c.malloc_func(kBytes));
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(p) % 16, 0u);
  std::memset(p, 0xAB, kBytes);
  c.free_func(p);
  auto* q = static_cast<unsigned char*>(c.calloc_func(kBytes / 8, 8));  // the same block, zeroed
  ASSERT_NE(q, nullptr);
  EXPECT_EQ(q, p);
  EXPECT_TRUE(std::all_of(q, q + kBytes, [](unsigned char b) { return b == 0; }));
  q[0] = 7;
  q[kBytes - 1] = 9;
  auto* r = static_cast<unsigned char*>(c.realloc_func(q, 2 * kBytes));
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(r[0], 7);
  EXPECT_EQ(r[kBytes - 1], 9);
  c.free_func(r);
  void* foreign = std::malloc(kBytes);  // not the cache's: handed back to free
  c.free_func(foreign);
  EXPECT_EQ(c.malloc_func(SIZE_MAX), nullptr);
}

}  // namespace
}  // namespace fascia
