#pragma once
/// @file
/// Sparse direct solvers, safe on the semi-definite stiffness matrices of frame models.
///
/// The stiffness of a frame grid has zero-energy gauge modes (SPEC section 6b, item 1): turning
/// the frames of one layer about its normal moves no material point. A plain factorisation of
/// such a matrix returns garbage without any error. These solvers therefore
/// 1. scale the system symmetrically, \f$\hat A = D^{-1/2} A D^{-1/2}\f$ with \f$D = |diag(A)|\f$
///    (translations and rotations get comparable magnitudes);
/// 2. factorise \f$\hat A + \epsilon I\f$, a tiny Levenberg-Marquardt shift that makes the gauge
///    pivots harmless;
/// 3. refine on the unshifted system, \f$y \leftarrow y + (\hat A + \epsilon I)^{-1}(\hat b - \hat A y)\f$,
///    until the measured residual meets the tolerance. Components of the solution in the range
///    converge at the rate \f$\epsilon/(\lambda+\epsilon)\f$ per step; in a gauge direction the
///    right-hand side of a consistent system has no component, so nothing is added there.
/// The pivots that sit at the shift level are counted and reported, and the residual of every
/// solve is measured and returned.
///
/// `SparseLdlt` (Eigen's SimplicialLDLT, AMD ordering) and `SparseCholesky` (CHOLMOD,
/// solve/cholmod_factor.hpp) read the lower triangle of a symmetric matrix; `SparseLu` (Eigen's
/// SparseLU) takes the non-symmetric full geometric stiffness.

#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <string>

#include "fascia/solve/cholmod_factor.hpp"
#include "fascia/solve/linear_solver.hpp"

namespace fascia {

/// Relative shift \f$\epsilon\f$ of the scaled system.
inline constexpr double kDirectSolverShift = 1e-10;
/// Maximum refinement steps of a direct solve.
inline constexpr int kDirectSolverMaxRefinements = 50;

template <class Factorization>
class DirectSolver final : public LinearSolver {
 public:
  DirectSolver(const LinearSolverOptions& options, std::string name)
      : m_options(options), m_name(std::move(name)) {}

  void factorize(const LinearSystem& system) override {
    if (!system.matrix) throw std::invalid_argument(m_name + " needs an assembled matrix");
    m_matrix = system.matrix;
    const Eigen::Index n = m_matrix->rows();
    m_scale.resize(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      const double d = std::abs(m_matrix->coeff(i, i));
      m_scale[i] = d > 0.0 ? 1.0 / std::sqrt(d) : 1.0;
    }
    scale_matrix();
    for (Eigen::Index i = 0; i < n; ++i) m_scaled.coeffRef(i, i) += kDirectSolverShift;
    if (!m_analyzed || m_scaled.nonZeros() != m_analyzed_nonzeros) {
      m_factorization.analyzePattern(m_scaled);
      m_analyzed_nonzeros = m_scaled.nonZeros();
      m_analyzed = true;
    }
    m_factorization.factorize(m_scaled);
    ++m_factorizations;
    m_factorized = m_factorization.info() == Eigen::Success;
    m_tiny_pivots = 0;
    m_negative_pivots = 0;
    if (m_factorized) count_pivots();
  }

  LinearSolveReport solve(const VecX& b, VecX& x) override {
    LinearSolveReport report;
    report.tiny_pivots = m_tiny_pivots;
    report.negative_pivots = m_negative_pivots;
    x.setZero(b.size());
    if (!m_factorized) {
      report.message = m_name + " factorisation failed (matrix not finite?)";
      return report;
    }
    const double b_norm = b.norm();
    if (b_norm == 0.0) {
      report.success = true;
      return report;
    }
    VecX& y = m_refined;
    VecX& r = m_residual;
    y.setZero(b.size());
    r = b;
    double previous = INFINITY;
    for (int k = 0;; ++k) {
      report.relative_residual = r.norm() / b_norm;
      report.iterations = k;
      // Stop at the tolerance, or when a refinement no longer halves the residual (the
      // round-off level of an ill-conditioned system: more steps would only add noise).
      if (!std::isfinite(report.relative_residual) || report.relative_residual <= m_options.tolerance ||
          k == kDirectSolverMaxRefinements || report.relative_residual > 0.5 * previous)
        break;
      previous = report.relative_residual;
      m_work = m_scale.cwiseProduct(r);
      m_correction = m_factorization.solve(m_work);
      y += m_correction;
      x = m_scale.cwiseProduct(y);
      r = b;
      r.noalias() -= (*m_matrix) * x;  // as Eigen evaluates b - A x: no temporary, the same bits
    }
    report.success = std::isfinite(report.relative_residual) && report.relative_residual <= m_options.tolerance;
    if (!report.success)
      report.message = m_name + " solve reached a relative residual of " + std::to_string(report.relative_residual);
    return report;
  }

  /// One application of the factorisation's inverse, without refinement:
  /// \f$z = D^{-1/2} (\hat A + \epsilon I)^{-1} D^{-1/2} r\f$. A preconditioner for the matrices of
  /// later steps (ReusedFactorCg); needs a successful factorize().
  void apply_inverse(const VecX& r, VecX& z) {
    m_work = m_scale.cwiseProduct(r);
    z = m_factorization.solve(m_work);
    z.array() *= m_scale.array();
  }
  bool factorized() const { return m_factorized; }
  int factorizations() const override { return m_factorizations; }

  bool needs_matrix() const override { return true; }
  int negative_pivots() const override { return m_factorized ? m_negative_pivots : 0; }
  std::string name() const override { return m_name; }

 private:
  /// m_scaled = D A D with D = m_scale: in place when A has the pattern of the last matrix (the
  /// values copied and scaled, nothing allocated), else by a sparse product.
  void scale_matrix() {
    const SparseMatrix& a = *m_matrix;
    const bool same_pattern = a.isCompressed() && m_scaled.isCompressed() && m_scaled.rows() == a.rows() &&
                              m_scaled.cols() == a.cols() && m_scaled.nonZeros() == a.nonZeros() &&
                              std::equal(a.outerIndexPtr(), a.outerIndexPtr() + a.outerSize() + 1, m_scaled.outerIndexPtr()) &&
                              std::equal(a.innerIndexPtr(), a.innerIndexPtr() + a.nonZeros(), m_scaled.innerIndexPtr());
    if (!same_pattern) {
      m_scaled = m_scale.asDiagonal() * a * m_scale.asDiagonal();
      return;
    }
    for (Eigen::Index j = 0; j < a.outerSize(); ++j)
      for (Eigen::Index k = a.outerIndexPtr()[j]; k < a.outerIndexPtr()[j + 1]; ++k)
        m_scaled.valuePtr()[k] = (m_scale[a.innerIndexPtr()[k]] * a.valuePtr()[k]) * m_scale[j];
  }

  void count_pivots() {
    if constexpr (requires(const Factorization& f) { f.vectorD(); }) {
      const VecX& d = m_factorization.vectorD();
      for (Eigen::Index i = 0; i < d.size(); ++i) {
        if (std::abs(d[i]) < 1e3 * kDirectSolverShift) ++m_tiny_pivots;
        if (d[i] < 0.0) ++m_negative_pivots;
      }
    }
  }

  LinearSolverOptions m_options;
  std::string m_name;
  Factorization m_factorization;
  SparseMatrix m_scaled;
  VecX m_scale;
  VecX m_work;  ///< the scaled right-hand side of a solve with the factor
  VecX m_correction, m_refined, m_residual;  ///< solve's refinement: a step, its sum, the residual
  const SparseMatrix* m_matrix = nullptr;
  bool m_analyzed = false;
  bool m_factorized = false;
  Eigen::Index m_analyzed_nonzeros = 0;
  int m_tiny_pivots = 0;
  int m_negative_pivots = 0;
  int m_factorizations = 0;
};

using SparseLdlt = DirectSolver<SimplicialLdlt>;
/// CHOLMOD's Cholesky, Eigen's LDLT where the matrix is indefinite (cholmod_factor.hpp).
using SparseCholesky = DirectSolver<CholmodFactor>;
using SparseLu = DirectSolver<Eigen::SparseLU<SparseMatrix, Eigen::COLAMDOrdering<int>>>;

}  // namespace fascia
