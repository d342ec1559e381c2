#include "fascia/solve/block_jacobi_cg.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace fascia {

namespace {

constexpr int kChunkBlocks = 64;  ///< blocks a chunk: the unit of the threaded passes and of their sums

/// Two sums over the blocks, `pass(i, first, second)` adding block i's terms to the two 6-vector
/// accumulators of its chunk: the chunks on threads, their sums added in chunk order (the lanes
/// of a chunk's accumulators last).
template <class Pass>
std::pair<double, double> chunked_sums(int blocks, std::vector<double>& partial, Pass&& pass) {
  const int chunks = (blocks + kChunkBlocks - 1) / kChunkBlocks;
  partial.resize(2 * static_cast<std::size_t>(chunks));
  const auto chunk = [&](int c) {
    Vec6 first = Vec6::Zero(), second = Vec6::Zero();
    const int end = std::min(blocks, (c + 1) * kChunkBlocks);
    for (int i = c * kChunkBlocks; i < end; ++i) pass(i, first, second);
    partial[2 * static_cast<std::size_t>(c)] = first.sum();
    partial[2 * static_cast<std::size_t>(c) + 1] = second.sum();
  };
  // A small system makes no parallel region at all: even an inactive one costs about a
  // microsecond, a fifth of an iteration of Table 3's 72-frame beam.
  if (blocks >= kThreadedCgBlocks) {
#pragma omp parallel for schedule(static)
    for (int c = 0; c < chunks; ++c) chunk(c);
  } else {
    for (int c = 0; c < chunks; ++c) chunk(c);
  }
  double a = 0.0, b = 0.0;
  for (int c = 0; c < chunks; ++c) {
    a += partial[2 * static_cast<std::size_t>(c)];
    b += partial[2 * static_cast<std::size_t>(c) + 1];
  }
  return {a, b};
}

/// `update(i)` for every block, on threads.
template <class Update>
void for_each_block(int blocks, Update&& update) {
  if (blocks >= kThreadedCgBlocks) {
#pragma omp parallel for schedule(static)
    for (int i = 0; i < blocks; ++i) update(i);
  } else {
    for (int i = 0; i < blocks; ++i) update(i);
  }
}

}  // namespace

LinearSolveReport block_jacobi_cg(const LinearSystem& system, const std::vector<Mat6>& block_inverse, const VecX& b,
                                  VecX& x, double tolerance, int max_iterations, CgWorkspace& work) {
  LinearSolveReport report;
  const int blocks = static_cast<int>(block_inverse.size());
  if (6 * static_cast<Eigen::Index>(blocks) != b.size())
    throw std::invalid_argument("block_jacobi_cg: the preconditioner does not fit the system");
  if (start_cg(b, x, work, report)) return report;
  const double b_norm = b.norm();
  VecX &r = work.r, &z = work.z, &p = work.p, &Ap = work.Ap;
  system.multiply(x, Ap);
  // Block i's new residual ri: r and z = M⁻¹ r stored, r·z and r·r accumulated.
  const auto set_residual = [&](int i, const Vec6& ri, Vec6& zr, Vec6& rr_i) {
    const Vec6 zi = block_inverse[static_cast<std::size_t>(i)] * ri;
    r.segment<6>(6 * i) = ri;
    z.segment<6>(6 * i) = zi;
    zr += ri.cwiseProduct(zi);
    rr_i += ri.cwiseProduct(ri);
  };
  // r = b - A x, z = M⁻¹ r, p = z.
  auto [rz, rr] = chunked_sums(blocks, work.partial, [&](int i, Vec6& zr, Vec6& rr_i) {
    set_residual(i, b.segment<6>(6 * i) - Ap.segment<6>(6 * i), zr, rr_i);
    p.segment<6>(6 * i) = z.segment<6>(6 * i);
  });
  int k = 0;
  for (; k < max_iterations; ++k) {
    if (std::sqrt(rr) <= tolerance * b_norm) break;
    system.multiply(p, Ap);
    const double pAp = chunked_sums(blocks, work.partial, [&](int i, Vec6& s, Vec6&) {
                         s += p.segment<6>(6 * i).cwiseProduct(Ap.segment<6>(6 * i));
                       }).first;
    if (!(pAp > 0.0)) {
      report.message = "conjugate gradient met a direction of non-positive curvature";
      break;
    }
    const double alpha = rz / pAp;
    const auto [rz_new, rr_new] = chunked_sums(blocks, work.partial, [&](int i, Vec6& zr, Vec6& rr_i) {
      x.segment<6>(6 * i) += alpha * p.segment<6>(6 * i);
      set_residual(i, r.segment<6>(6 * i) - alpha * Ap.segment<6>(6 * i), zr, rr_i);
    });
    const double beta = rz_new / rz;
    for_each_block(blocks, [&](int i) { p.segment<6>(6 * i) = z.segment<6>(6 * i) + beta * p.segment<6>(6 * i); });
    rz = rz_new;
    rr = rr_new;
  }
  finish_cg(system, b, x, tolerance, k, work, report);
  return report;
}

}  // namespace fascia
