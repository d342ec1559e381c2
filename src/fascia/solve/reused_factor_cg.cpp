#include "fascia/solve/reused_factor_cg.hpp"

#include <algorithm>

namespace fascia {

ReusedFactorCg::ReusedFactorCg(const LinearSolverOptions& options) : m_options(options), m_factor(options, "cholmod") {}

void ReusedFactorCg::factorize(const LinearSystem& system) {
  if (!system.matrix) throw std::invalid_argument("ldlt_reused needs an assembled matrix");
  m_system = &system;
  m_factor_is_current = false;
  if (!m_factor.factorized()) {
    m_factor.factorize(system);
    m_factor_is_current = true;
  }
}

LinearSolveReport ReusedFactorCg::solve_with_new_factor(const VecX& b, VecX& x) {
  m_factor.factorize(*m_system);
  m_factor_is_current = true;
  return m_factor.solve(b, x);
}

LinearSolveReport ReusedFactorCg::solve(const VecX& b, VecX& x) {
  if (m_factor_is_current) return m_factor.solve(b, x);
  if (!m_factor.factorized()) return solve_with_new_factor(b, x);
  if (m_direct_solves_left > 0) {
    --m_direct_solves_left;
    return solve_with_new_factor(b, x);
  }
  const int budget = m_options.max_iterations > 0 ? m_options.max_iterations : kDefaultBudget;
  LinearSolveReport cg = preconditioned_cg(
      *m_system, [this](const VecX& r, VecX& z) { m_factor.apply_inverse(r, z); }, b, x, m_options.tolerance, budget,
      m_work);
  if (cg.success) {
    m_backoff = 0;
    return cg;
  }
  // The factor no longer fits the matrix: a new one, and the direct solve. Where even a factor one
  // solve old does not fit (stiff ties that turn with their frames, measured on the liver), the
  // next solves go direct without trying CG first, twice as many after each failure in a row.
  m_backoff = std::min(m_backoff == 0 ? 1 : 2 * m_backoff, kMaxBackoff);
  m_direct_solves_left = m_backoff;
  LinearSolveReport direct = solve_with_new_factor(b, x);
  direct.iterations += cg.iterations;
  return direct;
}

}  // namespace fascia
