#pragma once
/// @file
/// Preconditioned conjugate gradient, assembled or matrix-free, with a Jacobi or 6x6
/// block-Jacobi preconditioner. On the consistent semi-definite systems of frame models (gauge
/// modes that loads at material points never excite) CG converges in the range of the matrix.

#include "fascia/solve/linear_solver.hpp"

namespace fascia {

class ConjugateGradient final : public LinearSolver {
 public:
  ConjugateGradient(const LinearSolverOptions& options, bool matrix_free)
      : m_options(options), m_matrix_free(matrix_free) {}
  void factorize(const LinearSystem& system) override;
  LinearSolveReport solve(const VecX& b, VecX& x) override;
  bool needs_matrix() const override { return !m_matrix_free; }
  std::string name() const override { return m_matrix_free ? "cg_matrix_free" : "cg"; }

 private:
  void precondition(const VecX& r, VecX& z) const;

  LinearSolverOptions m_options;
  bool m_matrix_free;
  const LinearSystem* m_system = nullptr;
  std::vector<Mat6> m_block_inverse;  ///< inverse diagonal blocks (or their diagonal inverses)
};

}  // namespace fascia
