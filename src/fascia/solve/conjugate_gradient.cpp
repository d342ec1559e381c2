#include "fascia/solve/conjugate_gradient.hpp"

#include "fascia/solve/block_jacobi_cg.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <string>

namespace fascia {

namespace {

/// Inverse of a symmetric 6x6 block; a block that is not positive definite falls back to the
/// inverse of its diagonal (and a zero diagonal entry to 1).
Mat6 safe_block_inverse(const Mat6& block, bool diagonal_only) {
  if (!diagonal_only) {
    Eigen::LLT<Mat6> llt(0.5 * (block + block.transpose()));
    if (llt.info() == Eigen::Success) return llt.solve(Mat6::Identity());
  }
  Mat6 inv = Mat6::Zero();
  for (int k = 0; k < 6; ++k) inv(k, k) = block(k, k) > 0.0 ? 1.0 / block(k, k) : 1.0;
  return inv;
}

}  // namespace

void ConjugateGradient::factorize(const LinearSystem& system) {
  m_system = &system;
  const bool diagonal_only = m_options.preconditioner == PreconditionerKind::Jacobi;
  const int blocks = static_cast<int>(system.block_diagonal.size());
  m_block_inverse.resize(system.block_diagonal.size());
#pragma omp parallel for schedule(static) if (blocks >= kThreadedCgBlocks)
  for (int i = 0; i < blocks; ++i)
    m_block_inverse[static_cast<std::size_t>(i)] = safe_block_inverse(system.block_diagonal[static_cast<std::size_t>(i)], diagonal_only);
}

bool start_cg(const VecX& b, VecX& x, CgWorkspace& work, LinearSolveReport& report) {
  const Eigen::Index n = b.size();
  if (x.size() != n) x.setZero(n);
  if (b.norm() == 0.0) {
    x.setZero();
    report.success = true;
    return true;
  }
  work.r.resize(n);
  work.z.resize(n);
  work.p.resize(n);
  work.Ap.resize(n);
  return false;
}

void finish_cg(const LinearSystem& system, const VecX& b, const VecX& x, double tolerance, int iterations,
               CgWorkspace& work, LinearSolveReport& report) {
  system.multiply(x, work.Ap);
  report.relative_residual = (b - work.Ap).norm() / b.norm();  // expression: no temporary
  report.iterations = iterations;
  // The recursive residual met the tolerance; accept a true residual within a small factor of it.
  report.success = std::isfinite(report.relative_residual) && report.relative_residual <= 10.0 * tolerance;
  if (!report.success && report.message.empty())
    report.message = "conjugate gradient stopped after " + std::to_string(iterations) +
                     " iterations at a relative residual of " + std::to_string(report.relative_residual);
}

LinearSolveReport preconditioned_cg(const LinearSystem& system, const Preconditioner& precondition, const VecX& b,
                                    VecX& x, double tolerance, int max_iterations, CgWorkspace& work) {
  LinearSolveReport report;
  if (start_cg(b, x, work, report)) return report;
  const double b_norm = b.norm();
  VecX &r = work.r, &z = work.z, &p = work.p, &Ap = work.Ap;
  system.multiply(x, Ap);
  r = b - Ap;
  precondition(r, z);
  p = z;
  double rz = r.dot(z);
  int k = 0;
  for (; k < max_iterations; ++k) {
    if (r.norm() <= tolerance * b_norm) break;
    system.multiply(p, Ap);
    const double pAp = p.dot(Ap);
    if (!(pAp > 0.0)) {
      report.message = "conjugate gradient met a direction of non-positive curvature";
      break;
    }
    const double alpha = rz / pAp;
    x += alpha * p;
    r -= alpha * Ap;
    precondition(r, z);
    const double rz_new = r.dot(z);
    p = z + (rz_new / rz) * p;  // coefficient-wise: no temporary
    rz = rz_new;
  }
  finish_cg(system, b, x, tolerance, k, work, report);
  return report;
}

LinearSolveReport ConjugateGradient::solve(const VecX& b, VecX& x) {
  const int max_it = m_options.max_iterations > 0 ? m_options.max_iterations : 10 * static_cast<int>(b.size());
  return block_jacobi_cg(*m_system, m_block_inverse, b, x, m_options.tolerance, max_it, m_work);
}

}  // namespace fascia
