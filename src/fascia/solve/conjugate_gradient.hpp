#pragma once
/// @file
/// Preconditioned conjugate gradient, assembled or matrix-free, with a Jacobi or 6x6
/// block-Jacobi preconditioner. On the consistent semi-definite systems of frame models (gauge
/// modes that loads at material points never excite) CG converges in the range of the matrix.

#include "fascia/solve/linear_solver.hpp"

namespace fascia {

class ConjugateGradient final : public LinearSolver {
 public:
  /// How CG gets its products: on the assembled matrix, matrix-free, or chosen by the integrator
  /// for the problem size (MechanicalSystem::assembly_pays_off; assembled until told).
  enum class Storage { Assembled, MatrixFree, Auto };
  ConjugateGradient(const LinearSolverOptions& options, Storage storage)
      : m_options(options), m_storage(storage), m_matrix_free(storage == Storage::MatrixFree) {}
  void factorize(const LinearSystem& system) override;
  LinearSolveReport solve(const VecX& b, VecX& x) override;
  bool needs_matrix() const override { return !m_matrix_free; }
  std::string name() const override { return m_matrix_free ? "cg_matrix_free" : "cg_assembled"; }
  bool storage_is_automatic() const override { return m_storage == Storage::Auto; }
  void use_matrix_free(bool matrix_free) override {
    if (m_storage == Storage::Auto) m_matrix_free = matrix_free;
  }

 private:
  void precondition(const VecX& r, VecX& z) const;

  LinearSolverOptions m_options;
  Storage m_storage;
  bool m_matrix_free;
  const LinearSystem* m_system = nullptr;
  std::vector<Mat6> m_block_inverse;  ///< inverse diagonal blocks (or their diagonal inverses)
};

}  // namespace fascia
