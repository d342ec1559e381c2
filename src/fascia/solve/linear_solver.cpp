#include "fascia/solve/linear_solver.hpp"

#include <stdexcept>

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
    symmetric_blocks->multiply_symmetric(x, y);
  } else {
    y.noalias() = (*matrix) * x;
  }
}

std::unique_ptr<LinearSolver> make_linear_solver(const LinearSolverOptions& options) {
  if (options.kind == "ldlt") return std::make_unique<SparseLdlt>(options, "ldlt");
  if (options.kind == "lu") return std::make_unique<SparseLu>(options, "lu");
  if (options.kind == "ldlt_reused") return std::make_unique<ReusedFactorCg>(options);
  using Storage = ConjugateGradient::Storage;
  if (options.kind == "cg") return std::make_unique<ConjugateGradient>(options, Storage::Auto);
  if (options.kind == "cg_assembled") return std::make_unique<ConjugateGradient>(options, Storage::Assembled);
  if (options.kind == "cg_matrix_free") return std::make_unique<ConjugateGradient>(options, Storage::MatrixFree);
  throw std::invalid_argument("unknown linear solver '" + options.kind +
                              "' (expected ldlt, lu, cg, cg_assembled, cg_matrix_free or ldlt_reused)");
}

}  // namespace fascia
