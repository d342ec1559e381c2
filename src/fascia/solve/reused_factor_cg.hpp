#pragma once
/// @file
/// `linear_solver: ldlt_reused`: conjugate gradient on the current matrix, preconditioned by the
/// sparse factorisation (`cholmod`) of an earlier one.
///
/// In a time loop the system matrix \f$M + h^2 K\f$ changes little from one step to the next, and
/// its factorisation costs several times the rest of a step (measured on the liver ligament:
/// 33 of 41 ms). With the factor of a recent matrix as preconditioner, CG on today's matrix
/// converges in a few iterations, each one back-substitution and one product. When CG does not
/// reach the tolerance within `linear_max_iterations` (the configuration has drifted too far
/// from the factorised one), the current matrix is factorised and the system solved directly:
/// every solve meets the tolerance, as with `cholmod`, and the answer is that of `cholmod` to it. After
/// a failed CG the next solves are direct without trying CG (1, 2, 4, ... up to kMaxBackoff in
/// a row of failures), so that a system whose matrix changes too fast for a reused factor costs
/// little more than `cholmod`.
///
/// CG needs a symmetric positive definite matrix and preconditioner: use it with
/// `geometric_stiffness: off` (M + h^2 K with the material stiffness, as the interactive mode
/// does) or where the tangent stays positive definite. A CG that meets negative curvature
/// also falls back to the direct solve.

#include "fascia/solve/conjugate_gradient.hpp"
#include "fascia/solve/direct_solver.hpp"

namespace fascia {

class ReusedFactorCg final : public LinearSolver {
 public:
  /// `options.max_iterations`: CG's budget before a new factorisation (0: kDefaultBudget).
  explicit ReusedFactorCg(const LinearSolverOptions& options);
  static constexpr int kDefaultBudget = 25;
  static constexpr int kMaxBackoff = 16;
  /// Takes the system for the next solves; factorises it only if no factor is held yet.
  void factorize(const LinearSystem& system) override;
  LinearSolveReport solve(const VecX& b, VecX& x) override;
  /// Of the factor held (an earlier matrix's, or this one's after a fallback).
  int negative_pivots() const override { return m_factor.negative_pivots(); }
  int factorizations() const override { return m_factor.factorizations(); }
  bool needs_matrix() const override { return true; }
  std::string name() const override { return "ldlt_reused"; }

 private:
  /// Factorises the current system and solves with it directly (refined to the tolerance).
  LinearSolveReport solve_with_new_factor(const VecX& b, VecX& x);

  LinearSolverOptions m_options;
  SparseCholesky m_factor;
  const LinearSystem* m_system = nullptr;
  bool m_factor_is_current = false;  ///< the factor is of m_system's present values
  int m_backoff = 0;                 ///< direct solves after the last failed CG (0: CG worked)
  int m_direct_solves_left = 0;      ///< direct solves to make before trying CG again
  CgWorkspace m_work;
};

}  // namespace fascia
