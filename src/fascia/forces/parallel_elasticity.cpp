#include "fascia/forces/parallel_elasticity.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "fascia/forces/elastic_point_kernel.hpp"
#include "fascia/forces/enhanced_strain.hpp"
#include "fascia/forces/gauge_stabilization.hpp"
#include "fascia/math/rotation.hpp"

namespace fascia {

/// The stiffness of a run of points (elastic_tables.hpp) with N neighbours each, summed before it
/// is scattered: \f$B_s^T\f$ (6N x 9), \f$Y = B_s^T \mathbb{A}_s\f$ and \f$K = \sum_s Y B_s\f$. Fixed
/// sizes (on the stack) for small N, Eigen::Dynamic (in the thread's scratch) otherwise.
template <int N>
struct RunMatrices {
  static constexpr int kRows = N == Eigen::Dynamic ? Eigen::Dynamic : 6 * N;
  Eigen::Matrix<double, kRows, 9> Bt, Y;
  Eigen::Matrix<double, kRows, kRows> K;
  std::vector<Mat3> T;  ///< rotation levers, dynamic size only
  void resize(int n) {
    if constexpr (N == Eigen::Dynamic) {
      if (Bt.rows() == 6 * n) return;
      T.resize(n);
      Bt.resize(6 * n, 9);
      Y.resize(6 * n, 9);
      K.resize(6 * n, 6 * n);
    } else {
      (void)n;
    }
  }
};

/// Per-thread scratch of one point's neighbours.
struct PointScratch {
  std::vector<RunMatrices<Eigen::Dynamic>> run_by_count;  ///< for neighbour counts without a fixed size
  RunMatrices<Eigen::Dynamic>& run_matrices(int n) {
    if (static_cast<int>(run_by_count.size()) <= n) run_by_count.resize(n + 1);
    run_by_count[n].resize(n);
    return run_by_count[n];
  }
  std::vector<Vec3> lever;
  double stabilization_energy = 0.0;  ///< of the chunk being evaluated
  /// Work arrays of the stabilisation, one set per neighbour count so that their sizes never
  /// change once made (an Eigen resize to another size reallocates).
  std::vector<LocalStabilization> stabilization_by_count;
  std::vector<VecX> x_by_count, y_by_count;
  void reserve(int n) { lever.resize(n); }
  void prepare_stabilization(int n) {
    if (static_cast<int>(stabilization_by_count.size()) <= n) {
      stabilization_by_count.resize(n + 1);
      x_by_count.resize(n + 1);
      y_by_count.resize(n + 1);
    }
    LocalStabilization& l = stabilization_by_count[n];
    l.gradient.resize(6 * n);
    l.hessian.resize(6 * n, 6 * n);
    l.B.resize(9, 6 * n);
    l.J.resize(3, 6 * n);
    l.X.resize(3, 6 * n);
    l.Y.resize(n);
    x_by_count[n].resize(6 * n);
    y_by_count[n].resize(6 * n);
  }
  LocalStabilization& stabilization(int n) {
    if (static_cast<int>(stabilization_by_count.size()) <= n || stabilization_by_count[n].B.cols() != 6 * n)
      prepare_stabilization(n);
    return stabilization_by_count[n];
  }
};

namespace {


int max_threads() {
#ifdef _OPENMP
  return omp_get_max_threads();
#else
  return 1;
#endif
}

/// F, S, P and the energy density of one point.
struct PointState {
  Mat3 F, S, P;
  double W = 0.0;
};

PointState point_state(const ElasticTables& t, int s, const kernel::FrameState& f) {
  PointState p;
  const Mat3 H = kernel::displacement_gradient(t, s, f);
  p.F = Mat3::Identity() + H;
  const Mat3 E = green_strain(H);
  const int law = t.point_law[s];
  if (!std::isnan(t.lambda[law])) {
    kernel::stvk_stress(t.lambda[law], t.mu[law], E, p.S, p.W);
  } else {
    p.S = t.laws[law]->stress(E);
    p.W = t.laws[law]->energy(E);
  }
  p.P = p.F * p.S;
  return p;
}

bool is_stvk(const ElasticTables& t, int s) { return !std::isnan(t.lambda[t.point_law[s]]); }

/// The 9x9 tangent of a point in vec(dF).
Mat9 point_tangent_9(const ElasticTables& t, int s, const PointState& p, GeometricStiffness mode) {
  const int law = t.point_law[s];
  if (is_stvk(t, s)) return kernel::stvk_tangent(t.lambda[law], t.mu[law], p.F, p.S, mode == GeometricStiffness::Off);
  PointStress ps;
  ps.F = p.F;
  ps.E = green_strain(p.F - Mat3::Identity());
  ps.S = p.S;
  return point_tangent(*t.laws[law], ps, mode);
}

/// vec(dF) of point s for the generalised displacement x (levers a in `a`).
Mat3 point_variation(const ElasticTables& t, int s, const FrameRotations& r, const Vec3* a, const VecX& x) {
  Mat3 dF = Mat3::Zero();
  const int first = t.entry_offset[s];
  for (int e = first; e < t.entry_offset[s + 1]; ++e) {
    const int i = t.entry_frame[e];
    const Vec3 dx = x.segment<3>(6 * i), dtheta = x.segment<3>(6 * i + 3);
    dF.noalias() += (dx + dtheta.cross(a[e - first])) * kernel::rest_gradient(t, e).transpose();
    dF.noalias() += t.weight[e] * skew(dtheta) * r.relative[i];
  }
  return dF;
}

/// Rotational geometric block \f$G = \mathrm{sym}(T) - \mathrm{tr}(T) I\f$, \f$T = (a g^T + w C) P^T\f$.
Mat3 rotational_block(const Vec3& a, const Vec3& g, double w, const Mat3& C, const Mat3& P) {
  return rotation_hessian_of_trace((a * g.transpose() + w * C) * P.transpose());
}

thread_local PointScratch t_scratch;

int max_neighbours(const ElasticTables& t) {
  int n = 0;
  for (int s = 0; s < t.point_count(); ++s) n = std::max(n, t.entry_offset[s + 1] - t.entry_offset[s]);
  return n;
}

/// Fills the scratch levers \f$a_{is} = C_i \bar R_i \bar l_{is}\f$ of point s.
const Vec3* levers(const ElasticTables& t, int s, const FrameRotations& r, PointScratch& scratch) {
  const int first = t.entry_offset[s], n = t.entry_offset[s + 1] - first;
  if (static_cast<int>(scratch.lever.size()) < n) scratch.reserve(n);  // grows once per thread
  for (int k = 0; k < n; ++k)
    scratch.lever[k] = r.relative[t.entry_frame[first + k]] * kernel::rest_lever(t, first + k);
  return scratch.lever.data();
}

/// \f$K \mathrel{+}= B_s^T \mathbb{A} B_s\f$ for point s: \f$Y = B_s^T \mathbb{A}\f$ dense, then
/// \f$K \mathrel{+}= Y B_s\f$ from the nonzeros of \f$B_s\f$ (kernel::add_times_jacobian), both
/// vectorised along the 6N rows.
template <int N>
void accumulate_point_stiffness(const ElasticTables& t, int s, const FrameRotations& r, const Vec3* a,
                                const Mat9& A, RunMatrices<N>& m) {
  const int first = t.entry_offset[s], n = t.entry_offset[s + 1] - first;
  Mat3 T[N == Eigen::Dynamic ? 1 : N];
  Mat3* levers = N == Eigen::Dynamic ? m.T.data() : T;
  for (int k = 0; k < n; ++k) {
    const int e = first + k;
    const Vec3 g = kernel::rest_gradient(t, e);
    levers[k] = kernel::rotation_lever(a[k], g, t.weight[e], r.relative[t.entry_frame[e]]);
    kernel::write_jacobian_transpose(g, levers[k], m.Bt.template middleRows<6>(6 * k));
  }
  m.Y.noalias() = m.Bt.lazyProduct(A);  // coefficient-based: Eigen's GEMM packs its operands, too costly here
  for (int k = 0; k < n; ++k)
    kernel::add_times_jacobian(m.Y, kernel::rest_gradient(t, first + k), levers[k], m.K.template middleCols<6>(6 * k));
}

/// Adds a run's summed stiffness to the pair slots of its points (point s: the run's first).
template <int N>
void scatter_run_stiffness(const ElasticTables& t, int s, const RunMatrices<N>& m, std::vector<Mat6>& partial) {
  const int n = t.entry_offset[s + 1] - t.entry_offset[s];
  const int* pairs = t.pair_table.data() + t.pair_table_offset[s];
  for (int l = 0; l < n; ++l)
    for (int k = 0; k < n; ++k) partial[pairs[k * n + l]] += m.K.template block<6, 6>(6 * k, 6 * l);
}

}  // namespace

int kernel_threads() { return max_threads(); }

void set_kernel_threads(int n) {
#ifdef _OPENMP
  if (n > 0) omp_set_num_threads(n);  // otherwise OpenMP's own default (OMP_NUM_THREADS or all cores)
#else
  (void)n;
#endif
}

ParallelElasticity::ParallelElasticity(const Model& model, const AssemblyPattern& pattern)
    : m_model(model), m_tables(build_elastic_tables(model, pattern)) {
  m_covered.assign(model.bodies.size(), 0);
  m_stabilization.assign(model.bodies.size(), 0.0);
  for (int b = 0; b < static_cast<int>(model.bodies.size()); ++b) {
    m_covered[b] = kernel_handles_body(model, b);
    if (m_covered[b]) m_stabilization[b] = stabilization_stiffness(model.bodies[b]);
  }
  m_chunk_energy.assign(m_tables.chunk_count(), 0.0);
  m_frame_partial.assign(m_tables.slot_count(), Vec6::Zero());
  m_magnitude_partial.assign(m_tables.slot_count(), Vec6::Zero());
  m_pair_partial.assign(m_tables.pair_slot_count(), Mat6::Zero());
  const int n = max_neighbours(m_tables);
  std::vector<char> counts(n + 1, 0);
  for (int s = 0; s < m_tables.point_count(); ++s) counts[m_tables.entry_offset[s + 1] - m_tables.entry_offset[s]] = 1;
  const bool stabilized = std::any_of(m_stabilization.begin(), m_stabilization.end(), [](double k) { return k > 0.0; });
#pragma omp parallel
  {
    t_scratch.reserve(n);
    if (stabilized)
      for (int k = 1; k <= n; ++k)
        if (counts[k]) t_scratch.prepare_stabilization(k);
  }
}

template <class PointFn>
void ParallelElasticity::for_each_chunk(PointFn&& point) {
  const ElasticTables& t = m_tables;
#pragma omp parallel for schedule(dynamic, 1)
  for (int c = 0; c < t.chunk_count(); ++c) point(c, t.chunk_begin[c], t.chunk_begin[c + 1], t_scratch);
}

void ParallelElasticity::reduce_frames(const std::vector<Vec6>& partial, VecX& out) const {
  const ElasticTables& t = m_tables;
  const int frames = static_cast<int>(t.frame_slot_offset.size()) - 1;
#pragma omp parallel for schedule(static)
  for (int i = 0; i < frames; ++i) {
    if (t.frame_slot_offset[i] == t.frame_slot_offset[i + 1]) continue;
    Vec6 sum = Vec6::Zero();
    for (int k = t.frame_slot_offset[i]; k < t.frame_slot_offset[i + 1]; ++k) sum += partial[t.frame_slots[k]];
    out.segment<6>(6 * i) += sum;
  }
}

/// Kernel-local index (in the point's entry order) of the model-local neighbour q of point s.
static int kernel_local(const ElasticTables& t, int s, int q) {
  return t.entry_of_model_local[t.entry_offset[s] + q] - t.entry_offset[s];
}

template <int N>
void ParallelElasticity::add_point_stabilization(int s, const FrameRotations& r, double stiffness,
                                                 GeometricStiffness mode, const PotentialRequest& rq,
                                                 PointScratch& scratch, RunMatrices<N>& run) {
  const ElasticTables& t = m_tables;
  const int first = t.entry_offset[s], n = t.entry_offset[s + 1] - first;
  LocalStabilization& local = scratch.stabilization(n);
  local_stabilization(m_model.bodies[t.point_body[s]].points, t.point_index[s], r, stiffness, mode,
                      rq.hessian != nullptr, local);
  scratch.stabilization_energy += local.energy;
  if (rq.gradient)
    for (int q = 0; q < n; ++q)
      m_frame_partial[t.entry_slot[first + kernel_local(t, s, q)]] += local.gradient.segment<6>(6 * q);
  if (rq.hessian)
    for (int q = 0; q < n; ++q)
      for (int p = 0; p < n; ++p)
        run.K.template block<6, 6>(6 * kernel_local(t, s, p), 6 * kernel_local(t, s, q)) +=
            local.hessian.block<6, 6>(6 * p, 6 * q);
}

template <int N>
double ParallelElasticity::evaluate_run(int begin, int end, const FrameRotations& r, const kernel::FrameState& fs,
                                        const PotentialRequest& rq, PointScratch& scratch, RunMatrices<N>& run) {
  const ElasticTables& t = m_tables;
  const bool gradient = rq.gradient != nullptr, magnitude = rq.gradient_magnitude != nullptr;
  const bool hessian = rq.hessian != nullptr;
  const GeometricStiffness mode = rq.geometric;
  const bool forces = gradient || (hessian && mode == GeometricStiffness::Full);
  const bool rotational = hessian && mode != GeometricStiffness::Off;
  const int n = t.entry_offset[begin + 1] - t.entry_offset[begin];
  if (hessian) {
    run.resize(n);
    run.K.setZero();
  }
  double energy = 0.0;
  for (int s = begin; s < end; ++s) {
    const PointState p = point_state(t, s, fs);
    const double v = t.volume[s];
    energy += v * p.W;
    const int first = t.entry_offset[s];
    const Vec3* a = levers(t, s, r, scratch);
    if (forces || rotational)
      for (int k = 0; k < n; ++k) {
        const int e = first + k;
        const Mat3& C = r.relative[t.entry_frame[e]];
        Vec6 f = Vec6::Zero();
        if (forces) f = v * deformation_gradient_jacobian_transpose(a[k], kernel::rest_gradient(t, e), t.weight[e], C, p.P);
        if (gradient) m_frame_partial[t.entry_slot[e]] += f;
        if (magnitude) m_magnitude_partial[t.entry_slot[e]] += f.cwiseAbs();
        if (rotational) {
          auto block = run.K.template block<3, 3>(6 * k + 3, 6 * k + 3);
          block += v * rotational_block(a[k], kernel::rest_gradient(t, e), t.weight[e], C, p.P);
          if (mode == GeometricStiffness::Full) block -= 0.5 * skew(f.tail<3>());
        }
      }
    const double k_stab = m_stabilization[t.point_body[s]];
    if (k_stab > 0.0) add_point_stabilization(s, r, k_stab, mode, rq, scratch, run);
    if (!hessian) continue;
    const Mat9 A = v * point_tangent_9(t, s, p, mode);
    accumulate_point_stiffness(t, s, r, a, A, run);
  }
  if (hessian) scatter_run_stiffness(t, begin, run, m_pair_partial);
  return energy;
}

template <int N>
double ParallelElasticity::evaluate_fixed_run(int begin, int end, const FrameRotations& r,
                                              const kernel::FrameState& fs, const PotentialRequest& rq,
                                              PointScratch& scratch) {
  RunMatrices<N> run;
  return evaluate_run(begin, end, r, fs, rq, scratch, run);
}

double ParallelElasticity::evaluate_any_run(int begin, int end, const FrameRotations& r, const kernel::FrameState& fs,
                                            const PotentialRequest& rq, PointScratch& scratch) {
  switch (m_tables.entry_offset[begin + 1] - m_tables.entry_offset[begin]) {
    case 1: return evaluate_fixed_run<1>(begin, end, r, fs, rq, scratch);
    case 2: return evaluate_fixed_run<2>(begin, end, r, fs, rq, scratch);
    case 3: return evaluate_fixed_run<3>(begin, end, r, fs, rq, scratch);
    case 4: return evaluate_fixed_run<4>(begin, end, r, fs, rq, scratch);
    case 5: return evaluate_fixed_run<5>(begin, end, r, fs, rq, scratch);
    case 6: return evaluate_fixed_run<6>(begin, end, r, fs, rq, scratch);
    case 7: return evaluate_fixed_run<7>(begin, end, r, fs, rq, scratch);
    case 8: return evaluate_fixed_run<8>(begin, end, r, fs, rq, scratch);
    default: {
      const int n = m_tables.entry_offset[begin + 1] - m_tables.entry_offset[begin];
      return evaluate_run(begin, end, r, fs, rq, scratch, scratch.run_matrices(n));
    }
  }
}

void ParallelElasticity::evaluate(const FrameRotations& r, const PotentialRequest& rq) {
  const ElasticTables& t = m_tables;
  if (t.empty()) return;
  const kernel::FrameState fs = kernel::frame_state(r);
  for_each_chunk([&](int c, int, int, PointScratch& scratch) {
    if (rq.gradient)
      for (int k = t.chunk_slot_begin[c]; k < t.chunk_slot_begin[c + 1]; ++k) m_frame_partial[k].setZero();
    if (rq.gradient_magnitude)
      for (int k = t.chunk_slot_begin[c]; k < t.chunk_slot_begin[c + 1]; ++k) m_magnitude_partial[k].setZero();
    if (rq.hessian)
      for (int k = t.chunk_pair_begin[c]; k < t.chunk_pair_begin[c + 1]; ++k) m_pair_partial[k].setZero();
    double energy = 0.0;
    for (int run = t.chunk_run_begin[c]; run < t.chunk_run_begin[c + 1]; ++run)
      energy += evaluate_any_run(t.run_begin[run], t.run_begin[run + 1], r, fs, rq, scratch);
    m_chunk_energy[c] = energy + scratch.stabilization_energy;
    scratch.stabilization_energy = 0.0;
  });
  if (rq.energy)
    for (int c = 0; c < t.chunk_count(); ++c) *rq.energy += m_chunk_energy[c];
  if (rq.gradient) reduce_frames(m_frame_partial, *rq.gradient);
  if (rq.gradient_magnitude) reduce_frames(m_magnitude_partial, *rq.gradient_magnitude);
  if (rq.hessian) {
    BlockSparseMatrix& K = *rq.hessian;
    const int blocks = static_cast<int>(t.block_slot_offset.size()) - 1;
#pragma omp parallel for schedule(static)
    for (int b = 0; b < blocks; ++b)
      for (int k = t.block_slot_offset[b]; k < t.block_slot_offset[b + 1]; ++k) K.block(b) += m_pair_partial[t.block_slots[k]];
  }
}

void ParallelElasticity::apply_hessian(const FrameRotations& r, GeometricStiffness mode, const VecX& x, VecX& y) {
  if (mode == GeometricStiffness::Full)
    throw std::invalid_argument("matrix-free stiffness is symmetric: use geometric_stiffness symmetric or off");
  const ElasticTables& t = m_tables;
  if (t.empty()) return;
  const kernel::FrameState fs = kernel::frame_state(r);
  for_each_chunk([&](int c, int begin, int end, PointScratch& scratch) {
    for (int k = t.chunk_slot_begin[c]; k < t.chunk_slot_begin[c + 1]; ++k) m_frame_partial[k].setZero();
    for (int s = begin; s < end; ++s) {
      const PointState p = point_state(t, s, fs);
      const double v = t.volume[s];
      const Vec3* a = levers(t, s, r, scratch);
      const Mat3 dF = point_variation(t, s, r, a, x);
      Mat3 dP;
      const int law = t.point_law[s];
      if (is_stvk(t, s)) {
        const Mat3 dE = 0.5 * (p.F.transpose() * dF + dF.transpose() * p.F);
        Mat3 dS = 2.0 * t.mu[law] * dE;
        dS.diagonal().array() += t.lambda[law] * dE.trace();
        dP = p.F * dS;
        if (mode != GeometricStiffness::Off) dP += dF * p.S;
      } else {
        const Vec9 q = point_tangent_9(t, s, p, mode) * Eigen::Map<const Vec9>(dF.data());
        dP = Eigen::Map<const Mat3>(q.data());
      }
      dP *= v;
      const int first = t.entry_offset[s];
      for (int e = first; e < t.entry_offset[s + 1]; ++e) {
        const int i = t.entry_frame[e];
        const Mat3& C = r.relative[i];
        const Vec3 g = kernel::rest_gradient(t, e);
        Vec6 f = deformation_gradient_jacobian_transpose(a[e - first], g, t.weight[e], C, dP);
        if (mode != GeometricStiffness::Off)
          f.tail<3>() += v * rotational_block(a[e - first], g, t.weight[e], C, p.P) * x.segment<3>(6 * i + 3);
        m_frame_partial[t.entry_slot[e]] += f;
      }
      const double k_stab = m_stabilization[t.point_body[s]];
      if (k_stab > 0.0) {
        const int n = t.entry_offset[s + 1] - first;
        LocalStabilization& local = scratch.stabilization(n);
        VecX &xl = scratch.x_by_count[n], &yl = scratch.y_by_count[n];
        for (int q = 0; q < n; ++q) xl.segment<6>(6 * q) = x.segment<6>(6 * t.entry_frame[t.entry_of_model_local[first + q]]);
        yl.setZero();
        local_stabilization(m_model.bodies[t.point_body[s]].points, t.point_index[s], r, k_stab, mode, true, local,
                            &xl, &yl);
        for (int q = 0; q < n; ++q) m_frame_partial[t.entry_slot[t.entry_of_model_local[first + q]]] += yl.segment<6>(6 * q);
      }
    }
  });
  reduce_frames(m_frame_partial, y);
}

void ParallelElasticity::add_hessian_diagonal(const FrameRotations& r, GeometricStiffness mode,
                                              std::vector<Mat6>& blocks) {
  const ElasticTables& t = m_tables;
  if (t.empty()) return;
  const kernel::FrameState fs = kernel::frame_state(r);
  // Diagonal blocks of each point go to its (k, k) pair slots; only those are reduced.
  for_each_chunk([&](int c, int begin, int end, PointScratch& scratch) {
    for (int k = t.chunk_pair_begin[c]; k < t.chunk_pair_begin[c + 1]; ++k) m_pair_partial[k].setZero();
    for (int s = begin; s < end; ++s) {
      const PointState p = point_state(t, s, fs);
      const double v = t.volume[s];
      const Vec3* a = levers(t, s, r, scratch);
      const Mat9 A = v * point_tangent_9(t, s, p, mode);
      const int first = t.entry_offset[s], n = t.entry_offset[s + 1] - first;
      for (int k = 0; k < n; ++k) {
        const int e = first + k;
        const Mat3& C = r.relative[t.entry_frame[e]];
        const Vec3 g = kernel::rest_gradient(t, e);
        const Mat96 B = deformation_gradient_jacobian(a[k], g, t.weight[e], C);
        Mat6& block = m_pair_partial[t.pair_table[t.pair_table_offset[s] + k * n + k]];
        block.noalias() += B.transpose() * A * B;
        if (mode != GeometricStiffness::Off)
          block.bottomRightCorner<3, 3>() += v * rotational_block(a[k], g, t.weight[e], C, p.P);
      }
      const double k_stab = m_stabilization[t.point_body[s]];
      if (k_stab > 0.0) {
        LocalStabilization& local = scratch.stabilization(n);
        local_stabilization(m_model.bodies[t.point_body[s]].points, t.point_index[s], r, k_stab, mode, true, local);
        for (int q = 0; q < n; ++q) {
          const int k = kernel_local(t, s, q);
          m_pair_partial[t.pair_table[t.pair_table_offset[s] + k * n + k]] += local.hessian.block<6, 6>(6 * q, 6 * q);
        }
      }
    }
  });
  const int frames = m_model.frame_count();
#pragma omp parallel for schedule(static)
  for (int i = 0; i < frames; ++i) {
    const int b = t.diagonal_block[i];
    for (int k = t.block_slot_offset[b]; k < t.block_slot_offset[b + 1]; ++k) blocks[i] += m_pair_partial[t.block_slots[k]];
  }
}

}  // namespace fascia
