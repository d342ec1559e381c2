#pragma once
/// @file
/// Linear solvers behind one interface (polysolve's `Solver::create` style): chosen by name,
/// `prepare` with a system, then `solve`. Every solve checks and reports its own residual
/// \f$\|A x - b\| / \|b\|\f$, so a singular or ill-conditioned system can never give a silently
/// wrong answer (SPEC section 6b, item 1).

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "fascia/math/types.hpp"
#include "fascia/assembly/block_sparse_matrix.hpp"
#include "fascia/assembly/compact_symmetric_blocks.hpp"
#include "fascia/model/solver_options.hpp"

namespace fascia {

/// The system to solve: an assembled matrix (needed by the direct and assembled-CG solvers)
/// and/or an operator y = A x (matrix-free CG), with the 6x6 diagonal blocks for preconditioning.
struct LinearSystem {
  const SparseMatrix* matrix = nullptr;
  /// The same matrix as blocks, when it is symmetric: multiply() then uses it (threaded, 3x3
  /// blocks between FEM and shell nodes: CompactSymmetricBlocks) instead of the sparse matrix.
  const CompactSymmetricBlocks* symmetric_blocks = nullptr;
  std::function<void(const VecX&, VecX&)> apply;
  std::vector<Mat6> block_diagonal;
  int size() const;
  void multiply(const VecX& x, VecX& y) const;
};

struct LinearSolveReport {
  bool success = false;
  int iterations = 0;             ///< CG iterations, or refinement steps of the direct solver
  double relative_residual = 0.0; ///< \f$\|A x - b\| / \|b\|\f$ measured after the solve
  int tiny_pivots = 0;            ///< direct solver: pivots at the regularisation level
  /// Direct LDLT: negative pivots, i.e. the number of negative eigenvalues of the (shifted,
  /// scaled) matrix by Sylvester's law of inertia: directions in which the energy decreases.
  int negative_pivots = 0;
  std::string message;
};

struct LinearSolverOptions {
  LinearSolverKind kind = LinearSolverKind::Cholmod;  ///< model/solver_options.hpp
  PreconditionerKind preconditioner = PreconditionerKind::BlockJacobi;
  double tolerance = 1e-12;                ///< relative residual required
  int max_iterations = 0;                  ///< CG; 0 = 10 x size
};

class LinearSolver {
 public:
  virtual ~LinearSolver() = default;
  /// Prepares for systems of this sparsity (symbolic analysis); called when the pattern changes.
  virtual void analyze_pattern(const LinearSystem& system) { (void)system; }
  /// Numeric preparation (factorisation, preconditioner) for this system. The system must stay
  /// alive until the last solve.
  virtual void factorize(const LinearSystem& system) = 0;
  /// Direct LDLT: the number of negative pivots of the last factorisation (the negative
  /// eigenvalues of the matrix, Sylvester's law of inertia); 0 for solvers that do not know it.
  virtual int negative_pivots() const { return 0; }
  /// Numeric factorisations made so far (direct solvers; 0 for CG's preconditioners).
  virtual int factorizations() const { return 0; }
  /// Solves A x = b (x is also the initial guess of iterative solvers).
  virtual LinearSolveReport solve(const VecX& b, VecX& x) = 0;
  /// True if the solver needs an assembled system (`LinearSystem::matrix` or its blocks).
  virtual bool needs_matrix() const = 0;
  /// True if it reads `LinearSystem::matrix`, the compressed sparse copy, itself (a
  /// factorisation); a solver that only forms products works on the blocks, and the copy is not
  /// made for it.
  virtual bool needs_compressed_matrix() const { return needs_matrix(); }
  virtual std::string name() const = 0;
  /// True if the solver can work either on the assembled matrix or matrix-free and lets the
  /// integrator choose (use_matrix_free).
  virtual bool storage_is_automatic() const { return false; }
  virtual void use_matrix_free(bool matrix_free) { (void)matrix_free; }
};

/// Creates the solver of this kind.
std::unique_ptr<LinearSolver> make_linear_solver(const LinearSolverOptions& options);

}  // namespace fascia
