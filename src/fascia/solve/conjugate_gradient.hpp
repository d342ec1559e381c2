#pragma once
/// @file
/// Preconditioned conjugate gradient, assembled or matrix-free, with a Jacobi or 6x6
/// block-Jacobi preconditioner. On the consistent semi-definite systems of frame models (gauge
/// modes that loads at material points never excite) CG converges in the range of the matrix.

#include <functional>
#include <vector>

#include "fascia/solve/linear_solver.hpp"

namespace fascia {

/// z = M^-1 r for a symmetric positive definite preconditioner M.
using Preconditioner = std::function<void(const VecX& r, VecX& z)>;

/// Work vectors of one CG solve, kept between solves (no allocation once sized).
struct CgWorkspace {
  VecX r, z, p, Ap;
  std::vector<double> partial;  ///< block_jacobi_cg's sums of its chunks
};

/// The start that every CG solve shares: sizes x (zero if it has not the size of b) and the work
/// vectors; for b = 0 sets x = 0 and returns true (solved, `report` a success).
bool start_cg(const VecX& b, VecX& x, CgWorkspace& work, LinearSolveReport& report);
/// The end that every CG solve shares: the true residual |b - A x| / |b| (the recursive one
/// drifts; `work.Ap` is overwritten), the iterations, success when the true residual is within
/// 10 x tolerance, and a message for a stop short of it.
void finish_cg(const LinearSystem& system, const VecX& b, const VecX& x, double tolerance, int iterations,
               CgWorkspace& work, LinearSolveReport& report);

/// Preconditioned CG on `system` from the initial guess x, until the recursive residual is at
/// most `tolerance` |b| or after `max_iterations`; the report holds the true residual, measured
/// after the loop, and success means it is within 10 x tolerance.
LinearSolveReport preconditioned_cg(const LinearSystem& system, const Preconditioner& precondition, const VecX& b,
                                    VecX& x, double tolerance, int max_iterations, CgWorkspace& work);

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
  bool needs_compressed_matrix() const override { return false; }
  std::string name() const override { return m_matrix_free ? "cg_matrix_free" : "cg_assembled"; }
  bool storage_is_automatic() const override { return m_storage == Storage::Auto; }
  void use_matrix_free(bool matrix_free) override {
    if (m_storage == Storage::Auto) m_matrix_free = matrix_free;
  }

 private:
  LinearSolverOptions m_options;
  Storage m_storage;
  bool m_matrix_free;
  const LinearSystem* m_system = nullptr;
  std::vector<Mat6> m_block_inverse;  ///< inverse diagonal blocks (or their diagonal inverses)
  CgWorkspace m_work;
};

}  // namespace fascia
