#include "fascia/solve/linear_solver.hpp"

#include <stdexcept>
#include <string>

#include "fascia/solve/conjugate_gradient.hpp"
#include "fascia/solve/direct_solver.hpp"
#include "fascia/solve/reused_factor_cg.hpp"

namespace fascia {

int LinearSystem::size() const {
  if (matrix) return static_cast<int>(matrix->rows());
  return 6 * static_cast<int>(block_diagonal.size());
}

void LinearSystem::multiply(const VecX& x, VecX& y) const {
  if (apply) {
    apply(x, y);
  } else if (symmetric_blocks) {
    symmetric_blocks->multiply(x, y);
  } else {
    y.noalias() = (*matrix) * x;
  }
}

std::unique_ptr<LinearSolver> make_linear_solver(const LinearSolverOptions& options) {
  using Storage = ConjugateGradient::Storage;
  switch (options.kind) {
    case LinearSolverKind::Ldlt: return std::make_unique<SparseLdlt>(options, "ldlt");
    case LinearSolverKind::Cholmod: return std::make_unique<SparseCholesky>(options, "cholmod");
    case LinearSolverKind::Lu: return std::make_unique<SparseLu>(options, "lu");
    case LinearSolverKind::LdltReused: return std::make_unique<ReusedFactorCg>(options);
    case LinearSolverKind::Cg: return std::make_unique<ConjugateGradient>(options, Storage::Auto);
    case LinearSolverKind::CgAssembled: return std::make_unique<ConjugateGradient>(options, Storage::Assembled);
    case LinearSolverKind::CgMatrixFree: return std::make_unique<ConjugateGradient>(options, Storage::MatrixFree);
  }
  throw std::invalid_argument("make_linear_solver: unknown LinearSolverKind " +
                              std::to_string(static_cast<int>(options.kind)));
}

}  // namespace fascia
