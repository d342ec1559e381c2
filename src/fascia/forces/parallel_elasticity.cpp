#include "fascia/forces/parallel_elasticity.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "fascia/forces/elastic_entry.hpp"
#include "fascia/forces/enhanced_strain.hpp"
#include "fascia/forces/force_scratch.hpp"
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
  /// The sums of a run's stabilisation, one per neighbour count (sized by prepare_stabilization).
  std::vector<RunStabilizationSum> run_stabilization_by_count;
  RunStabilizationSum& run_stabilization(int n) {
    if (static_cast<int>(run_stabilization_by_count.size()) <= n) run_stabilization_by_count.resize(n + 1);
    return run_stabilization_by_count[n];
  }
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
    RunStabilizationSum& sum = run_stabilization(n);
    sum.gradient.resize(6 * n);
    sum.hessian.resize(6 * n, 6 * n);
    sum.gauss_newton.resize(3 * kStackedPoints, 6 * n);
  }
  LocalStabilization& stabilization(int n) {
    if (static_cast<int>(stabilization_by_count.size()) <= n || stabilization_by_count[n].B.cols() != 6 * n)
      prepare_stabilization(n);
    return stabilization_by_count[n];
  }
};

namespace {

/// F, S, P and the energy density of one point.
struct PointState {
  Mat3 F, S, P;
  double W = 0.0;
};

PointState point_state(const ElasticTables& t, int s, const kernel::FrameStates& f) {
  PointState p;
  Mat3 H, E;
  kernel::point_displacement_gradient(t.view(), f, s, H.data());
  const int law = t.point_law[s];
  if (!std::isnan(t.lambda[law])) {
    kernel::stvk_point(H.data(), t.lambda[law], t.mu[law], p.F.data(), E.data(), p.S.data(), p.P.data(), &p.W);
    return p;
  }
  p.F = Mat3::Identity() + H;
  kernel::green_strain(H.data(), E.data());
  p.S = t.laws[law]->stress(E);
  p.W = t.laws[law]->energy(E);
  p.P = p.F * p.S;
  return p;
}

bool is_stvk(const ElasticTables& t, int s) { return !std::isnan(t.lambda[t.point_law[s]]); }

/// The 9x9 tangent of a point in vec(dF).
Mat9 point_tangent_9(const ElasticTables& t, int s, const PointState& p, GeometricStiffness mode) {
  const int law = t.point_law[s];
  Mat9 A;
  if (is_stvk(t, s)) {
    kernel::stvk_tangent(t.lambda[law], t.mu[law], p.F.data(), p.S.data(), mode == GeometricStiffness::Off, A.data());
    return A;
  }
  PointStress ps;
  ps.F = p.F;
  ps.E = green_strain(p.F - Mat3::Identity());
  ps.S = p.S;
  return point_tangent(*t.laws[law], ps, mode);
}

Vec3 rest_gradient(const ElasticTables& t, int e) { return Eigen::Map<const Vec3>(t.gradient.data() + 3 * e); }

/// \f$T_{is} = a_{is} g_{is}^T + w_{is} C_i\f$: the rotation part of \f$B_{is}\f$ is
/// \f$\delta F = [\delta\theta]_\times T\f$, so column j of \f$\delta F\f$ is \f$\delta\theta \times T_{:j}\f$.
Mat3 rotation_lever(const Vec3& a, const Vec3& g, double w, const Mat3& C) {
  Mat3 T = a * g.transpose();
  T.noalias() += w * C;
  return T;
}

/// \f$X \mathrel{+}= Y B\f$ (X: 6 columns, Y: 9 columns, any rows) from the nonzeros of B: translation
/// column c is \f$\sum_m g_m Y_{:, 3m + c}\f$ (dF = e_c g^T); rotation column d is
/// \f$\sum_m Y_{:, 3m:3m+3} (e_d \times T_{:m})\f$ (dF = [e_d]_\times T), 3 and 6 terms instead of 9.
template <class YMat, class XCols>
EIGEN_ALWAYS_INLINE void add_times_jacobian(const YMat& Y, const Vec3& g, const Mat3& T, XCols&& X) {
  for (int c = 0; c < 3; ++c) X.col(c) += g[0] * Y.col(c) + g[1] * Y.col(3 + c) + g[2] * Y.col(6 + c);
  for (int m = 0; m < 3; ++m) {
    const Vec3 t = T.col(m);
    X.col(3) += t.y() * Y.col(3 * m + 2) - t.z() * Y.col(3 * m + 1);
    X.col(4) += t.z() * Y.col(3 * m) - t.x() * Y.col(3 * m + 2);
    X.col(5) += t.x() * Y.col(3 * m + 1) - t.y() * Y.col(3 * m);
  }
}

/// Writes \f$B^T\f$ of one neighbour (6x9) into `Bt6`: translation row c holds g at vec(dF)
/// indices 3j + c, rotation row d holds vec([e_d]_\times T).
template <class Rows>
EIGEN_ALWAYS_INLINE void write_jacobian_transpose(const Vec3& g, const Mat3& T, Rows&& Bt6) {
  Bt6.setZero();
  for (int j = 0; j < 3; ++j) {
    for (int c = 0; c < 3; ++c) Bt6(c, 3 * j + c) = g[j];
    Bt6(3, 3 * j + 1) = -T(2, j);
    Bt6(3, 3 * j + 2) = T(1, j);
    Bt6(4, 3 * j + 0) = T(2, j);
    Bt6(4, 3 * j + 2) = -T(0, j);
    Bt6(5, 3 * j + 0) = -T(1, j);
    Bt6(5, 3 * j + 1) = T(0, j);
  }
}

int max_neighbours(const ElasticTables& t) {
  int n = 0;
  for (int s = 0; s < t.point_count(); ++s) n = std::max(n, t.entry_offset[s + 1] - t.entry_offset[s]);
  return n;
}

/// Fills the scratch levers \f$a_{is} = C_i \bar R_i \bar l_{is}\f$ of point s.
const Vec3* levers(const ElasticTables& t, int s, const kernel::FrameStates& f, PointScratch& scratch) {
  const int first = t.entry_offset[s], n = t.entry_offset[s + 1] - first;
  if (static_cast<int>(scratch.lever.size()) < n) scratch.reserve(n);  // grows once per thread
  const kernel::PointTables view = t.view();
  for (int k = 0; k < n; ++k) kernel::entry_lever(view, f, first + k, scratch.lever[k].data());
  return scratch.lever.data();
}

/// \f$K \mathrel{+}= B_s^T \mathbb{A} B_s\f$ for point s: \f$Y = B_s^T \mathbb{A}\f$ dense, then
/// \f$K \mathrel{+}= Y B_s\f$ from the nonzeros of \f$B_s\f$ (add_times_jacobian), both
/// vectorised along the 6N rows.
template <int N>
void accumulate_point_stiffness(const ElasticTables& t, int s, const FrameRotations& r, const Vec3* a,
                                const Mat9& A, RunMatrices<N>& m) {
  const int first = t.entry_offset[s], n = t.entry_offset[s + 1] - first;
  Mat3 T[N == Eigen::Dynamic ? 1 : N];
  Mat3* levers = N == Eigen::Dynamic ? m.T.data() : T;
  for (int k = 0; k < n; ++k) {
    const int e = first + k;
    const Vec3 g = rest_gradient(t, e);
    levers[k] = rotation_lever(a[k], g, t.weight[e], r.relative[t.entry_frame[e]]);
    write_jacobian_transpose(g, levers[k], m.Bt.template middleRows<6>(6 * k));
  }
  m.Y.noalias() = m.Bt.lazyProduct(A);  // coefficient-based: Eigen's GEMM packs its operands, too costly here
  for (int k = 0; k < n; ++k)
    add_times_jacobian(m.Y, rest_gradient(t, first + k), levers[k], m.K.template middleCols<6>(6 * k));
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

int kernel_threads() { return team_size(); }

void set_kernel_threads(int n) {
#ifdef _OPENMP
  if (n > 0) omp_set_num_threads(n);  // otherwise OpenMP's own default (OMP_NUM_THREADS or all cores)
#else
  (void)n;
#endif
}

/// Kernel-local index (in the point's entry order) of the model-local neighbour q of point s.
static int kernel_local(const ElasticTables& t, int s, int q) {
  return t.entry_of_model_local[t.entry_offset[s] + q] - t.entry_offset[s];
}

/// Per kernel point s: 1 if it follows point s - 1 in the same body's table with the same number of
/// neighbours in the same table order, so that a run of such points is one range of that table.
static std::vector<char> continues_table_range(const ElasticTables& t) {
  std::vector<char> out(static_cast<std::size_t>(t.point_count()), 0);
  for (int s = 1; s < t.point_count(); ++s) {
    const int n = t.entry_offset[s + 1] - t.entry_offset[s];
    bool same = t.point_body[s] == t.point_body[s - 1] && t.point_index[s] == t.point_index[s - 1] + 1 &&
                n == t.entry_offset[s] - t.entry_offset[s - 1];
    for (int q = 0; same && q < n; ++q) same = kernel_local(t, s, q) == kernel_local(t, s - 1, q);
    out[static_cast<std::size_t>(s)] = same;
  }
  return out;
}

ParallelElasticity::ParallelElasticity(const Model& model, const AssemblyPattern& pattern)
    : m_model(model), m_tables(build_elastic_tables(model, pattern)) {
  m_covered.assign(model.bodies.size(), 0);
  m_stabilization.assign(model.bodies.size(), 0.0);
  for (int b = 0; b < static_cast<int>(model.bodies.size()); ++b) {
    m_covered[b] = kernel_handles_body(model, b);
    if (m_covered[b]) m_stabilization[b] = stabilization_stiffness(model.bodies[b]);
  }
  m_max_neighbours = max_neighbours(m_tables);
  m_neighbour_counts.assign(m_max_neighbours + 1, 0);
  for (int s = 0; s < m_tables.point_count(); ++s)
    if (m_stabilization[m_tables.point_body[s]] > 0.0)
      m_neighbour_counts[m_tables.entry_offset[s + 1] - m_tables.entry_offset[s]] = 1;
  m_continues_table_range = continues_table_range(m_tables);
}

ElasticWorkspace::ElasticWorkspace() = default;
ElasticWorkspace::ElasticWorkspace(ElasticWorkspace&&) noexcept = default;
ElasticWorkspace& ElasticWorkspace::operator=(ElasticWorkspace&&) noexcept = default;
ElasticWorkspace::~ElasticWorkspace() = default;

void ParallelElasticity::prepare_scratch(PointScratch& scratch) const {
  scratch.reserve(m_max_neighbours);
  for (int k = 1; k <= m_max_neighbours; ++k)
    if (m_neighbour_counts[k]) scratch.prepare_stabilization(k);
}

ElasticWorkspace ParallelElasticity::make_workspace() const {
  ElasticWorkspace work;
  work.chunk_energy.assign(m_tables.chunk_count(), 0.0);
  work.frame_partial.assign(m_tables.slot_count(), Vec6::Zero());
  work.magnitude_partial.assign(m_tables.slot_count(), Vec6::Zero());
  work.pair_partial.assign(m_tables.pair_slot_count(), Mat6::Zero());
  return work;
}

template <class PointFn>
void ParallelElasticity::for_each_chunk(ElasticWorkspace& work, PointFn&& point) const {
  const ElasticTables& t = m_tables;
  // One scratch per thread of the team, made the first time a team of that size runs.
  while (static_cast<int>(work.threads.size()) < team_size()) {
    work.threads.push_back(std::make_unique<PointScratch>());
    prepare_scratch(*work.threads.back());
  }
#pragma omp parallel for schedule(dynamic, 1)
  for (int c = 0; c < t.chunk_count(); ++c) point(c, t.chunk_begin[c], t.chunk_begin[c + 1], *work.threads[thread_index()]);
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

template <int N>
void ParallelElasticity::add_point_stabilization(int s, const FrameRotations& r, double stiffness,
                                                 GeometricStiffness mode, const PotentialRequest& rq,
                                                 PointScratch& scratch, RunMatrices<N>& run,
                                                 ElasticWorkspace& work) const {
  const ElasticTables& t = m_tables;
  const int first = t.entry_offset[s], n = t.entry_offset[s + 1] - first;
  LocalStabilization& local = scratch.stabilization(n);
  local_stabilization(m_model.bodies[t.point_body[s]].points, t.point_index[s], r, stiffness, mode,
                      rq.hessian != nullptr, local);
  scratch.stabilization_energy += local.energy;
  if (rq.gradient)
    for (int q = 0; q < n; ++q)
      work.frame_partial[t.entry_slot[first + kernel_local(t, s, q)]] += local.gradient.segment<6>(6 * q);
  if (rq.hessian)
    for (int q = 0; q < n; ++q)
      for (int p = 0; p < n; ++p)
        run.K.template block<6, 6>(6 * kernel_local(t, s, p), 6 * kernel_local(t, s, q)) +=
            local.hessian.block<6, 6>(6 * p, 6 * q);
}

template <int N>
void ParallelElasticity::add_run_stabilization(int begin, int end, const FrameRotations& r, double stiffness,
                                               GeometricStiffness mode, const PotentialRequest& rq,
                                               PointScratch& scratch, RunMatrices<N>& run,
                                               ElasticWorkspace& work) const {
  const ElasticTables& t = m_tables;
  const bool one_range = end - begin >= 2 && std::all_of(m_continues_table_range.begin() + begin + 1,
                                                         m_continues_table_range.begin() + end,
                                                         [](char c) { return c != 0; });
  if (!one_range) {
    for (int s = begin; s < end; ++s) add_point_stabilization(s, r, stiffness, mode, rq, scratch, run, work);
    return;
  }
  const int first = t.entry_offset[begin], n = t.entry_offset[begin + 1] - first;
  RunStabilizationSum& sum = scratch.run_stabilization(n);
  run_stabilization(m_model.bodies[t.point_body[begin]].points, t.point_index[begin], t.point_index[begin] + (end - begin),
                    r, stiffness, mode, rq.hessian != nullptr, scratch.stabilization(n), sum);
  scratch.stabilization_energy += sum.energy;
  if (rq.gradient)
    for (int q = 0; q < n; ++q) work.frame_partial[t.entry_slot[first + kernel_local(t, begin, q)]] += sum.gradient.segment<6>(6 * q);
  if (rq.hessian)
    for (int q = 0; q < n; ++q)
      for (int p = 0; p < n; ++p)
        run.K.template block<6, 6>(6 * kernel_local(t, begin, p), 6 * kernel_local(t, begin, q)) +=
            sum.hessian.block<6, 6>(6 * p, 6 * q);
}

template <int N>
double ParallelElasticity::evaluate_run(int begin, int end, const FrameRotations& r, const kernel::FrameStates& fs,
                                        const PotentialRequest& rq, PointScratch& scratch, RunMatrices<N>& run,
                                        ElasticWorkspace& work) const {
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
    const Vec3* a = levers(t, s, fs, scratch);
    if (forces || rotational)
      for (int k = 0; k < n; ++k) {
        const int e = first + k;
        const Mat3& C = r.relative[t.entry_frame[e]];
        Vec6 f = Vec6::Zero();
        if (forces) f = v * deformation_gradient_jacobian_transpose(a[k], rest_gradient(t, e), t.weight[e], C, p.P);
        if (gradient) work.frame_partial[t.entry_slot[e]] += f;
        if (magnitude) work.magnitude_partial[t.entry_slot[e]] += f.cwiseAbs();
        if (rotational) {
          auto block = run.K.template block<3, 3>(6 * k + 3, 6 * k + 3);
          block += v * rotational_geometric_block(a[k], rest_gradient(t, e), t.weight[e], C, p.P);
          if (mode == GeometricStiffness::Full) block -= 0.5 * skew(f.tail<3>());
        }
      }
    if (!hessian) continue;
    const Mat9 A = v * point_tangent_9(t, s, p, mode);
    accumulate_point_stiffness(t, s, r, a, A, run);
  }
  // The stabilisation of the run's points, summed (a body's points all have one stiffness).
  for (int s = begin; s < end;) {
    int last = s + 1;
    while (last < end && t.point_body[last] == t.point_body[s]) ++last;
    const double k_stab = m_stabilization[t.point_body[s]];
    if (k_stab > 0.0) add_run_stabilization(s, last, r, k_stab, mode, rq, scratch, run, work);
    s = last;
  }
  if (hessian) scatter_run_stiffness(t, begin, run, work.pair_partial);
  return energy;
}

template <int N>
double ParallelElasticity::evaluate_fixed_run(int begin, int end, const FrameRotations& r,
                                              const kernel::FrameStates& fs, const PotentialRequest& rq,
                                              PointScratch& scratch, ElasticWorkspace& work) const {
  RunMatrices<N> run;
  return evaluate_run(begin, end, r, fs, rq, scratch, run, work);
}

double ParallelElasticity::evaluate_any_run(int begin, int end, const FrameRotations& r, const kernel::FrameStates& fs,
                                            const PotentialRequest& rq, PointScratch& scratch,
                                            ElasticWorkspace& work) const {
  switch (m_tables.entry_offset[begin + 1] - m_tables.entry_offset[begin]) {
    case 1: return evaluate_fixed_run<1>(begin, end, r, fs, rq, scratch, work);
    case 2: return evaluate_fixed_run<2>(begin, end, r, fs, rq, scratch, work);
    case 3: return evaluate_fixed_run<3>(begin, end, r, fs, rq, scratch, work);
    case 4: return evaluate_fixed_run<4>(begin, end, r, fs, rq, scratch, work);
    case 5: return evaluate_fixed_run<5>(begin, end, r, fs, rq, scratch, work);
    case 6: return evaluate_fixed_run<6>(begin, end, r, fs, rq, scratch, work);
    case 7: return evaluate_fixed_run<7>(begin, end, r, fs, rq, scratch, work);
    case 8: return evaluate_fixed_run<8>(begin, end, r, fs, rq, scratch, work);
    default: {
      const int n = m_tables.entry_offset[begin + 1] - m_tables.entry_offset[begin];
      return evaluate_run(begin, end, r, fs, rq, scratch, scratch.run_matrices(n), work);
    }
  }
}

void ParallelElasticity::evaluate(const FrameRotations& r, const PotentialRequest& rq, ElasticWorkspace& work) const {
  const ElasticTables& t = m_tables;
  if (t.empty()) return;
  const kernel::FrameStates fs = frame_states(r);
  for_each_chunk(work, [&](int c, int, int, PointScratch& scratch) {
    if (rq.gradient)
      for (int k = t.chunk_slot_begin[c]; k < t.chunk_slot_begin[c + 1]; ++k) work.frame_partial[k].setZero();
    if (rq.gradient_magnitude)
      for (int k = t.chunk_slot_begin[c]; k < t.chunk_slot_begin[c + 1]; ++k) work.magnitude_partial[k].setZero();
    if (rq.hessian)
      for (int k = t.chunk_pair_begin[c]; k < t.chunk_pair_begin[c + 1]; ++k) work.pair_partial[k].setZero();
    double energy = 0.0;
    for (int run = t.chunk_run_begin[c]; run < t.chunk_run_begin[c + 1]; ++run)
      energy += evaluate_any_run(t.run_begin[run], t.run_begin[run + 1], r, fs, rq, scratch, work);
    work.chunk_energy[c] = energy + scratch.stabilization_energy;
    scratch.stabilization_energy = 0.0;
  });
  if (rq.energy)
    for (int c = 0; c < t.chunk_count(); ++c) *rq.energy += work.chunk_energy[c];
  if (rq.gradient) reduce_frames(work.frame_partial, *rq.gradient);
  if (rq.gradient_magnitude) reduce_frames(work.magnitude_partial, *rq.gradient_magnitude);
  if (rq.hessian) {
    BlockSparseMatrix& K = *rq.hessian;
    const int blocks = static_cast<int>(t.block_slot_offset.size()) - 1;
#pragma omp parallel for schedule(static)
    for (int b = 0; b < blocks; ++b)
      for (int k = t.block_slot_offset[b]; k < t.block_slot_offset[b + 1]; ++k) K.block(b) += work.pair_partial[t.block_slots[k]];
  }
}

void ParallelElasticity::apply_hessian(const FrameRotations& r, GeometricStiffness mode, const VecX& x, VecX& y,
                                       ElasticWorkspace& work) const {
  if (mode == GeometricStiffness::Full)
    throw std::invalid_argument("matrix-free stiffness is symmetric: use geometric_stiffness symmetric or off");
  const ElasticTables& t = m_tables;
  if (t.empty()) return;
  const kernel::FrameStates fs = frame_states(r);
  for_each_chunk(work, [&](int c, int begin, int end, PointScratch& scratch) {
    for (int k = t.chunk_slot_begin[c]; k < t.chunk_slot_begin[c + 1]; ++k) work.frame_partial[k].setZero();
    for (int s = begin; s < end; ++s) {
      const PointState p = point_state(t, s, fs);
      const double v = t.volume[s];
      const Vec3* a = levers(t, s, fs, scratch);
      Mat3 dF, dP;
      kernel::point_variation(t.view(), fs, s, a[0].data(), x.data(), dF.data());
      const int law = t.point_law[s];
      if (is_stvk(t, s)) {
        kernel::stvk_tangent_apply(p.F.data(), p.S.data(), t.lambda[law], t.mu[law], mode != GeometricStiffness::Off,
                                   dF.data(), dP.data());
      } else {
        const Vec9 q = point_tangent_9(t, s, p, mode) * Eigen::Map<const Vec9>(dF.data());
        dP = Eigen::Map<const Mat3>(q.data());
      }
      const int first = t.entry_offset[s];
      for (int e = first; e < t.entry_offset[s + 1]; ++e) {
        const int i = t.entry_frame[e];
        const Mat3& C = r.relative[i];
        const Vec3 g = rest_gradient(t, e);
        Vec6 f = v * deformation_gradient_jacobian_transpose(a[e - first], g, t.weight[e], C, dP);
        if (mode != GeometricStiffness::Off)
          f.tail<3>() += v * rotational_geometric_block(a[e - first], g, t.weight[e], C, p.P) * x.segment<3>(6 * i + 3);
        work.frame_partial[t.entry_slot[e]] += f;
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
        for (int q = 0; q < n; ++q) work.frame_partial[t.entry_slot[t.entry_of_model_local[first + q]]] += yl.segment<6>(6 * q);
      }
    }
  });
  reduce_frames(work.frame_partial, y);
}

void ParallelElasticity::add_hessian_diagonal(const FrameRotations& r, GeometricStiffness mode,
                                              std::vector<Mat6>& blocks, ElasticWorkspace& work) const {
  const ElasticTables& t = m_tables;
  if (t.empty()) return;
  const kernel::FrameStates fs = frame_states(r);
  // Diagonal blocks of each point go to its (k, k) pair slots; only those are reduced.
  for_each_chunk(work, [&](int c, int begin, int end, PointScratch& scratch) {
    for (int k = t.chunk_pair_begin[c]; k < t.chunk_pair_begin[c + 1]; ++k) work.pair_partial[k].setZero();
    for (int s = begin; s < end; ++s) {
      const PointState p = point_state(t, s, fs);
      const double v = t.volume[s];
      const Vec3* a = levers(t, s, fs, scratch);
      const Mat9 A = v * point_tangent_9(t, s, p, mode);
      const int first = t.entry_offset[s], n = t.entry_offset[s + 1] - first;
      for (int k = 0; k < n; ++k) {
        const int e = first + k;
        const Mat3& C = r.relative[t.entry_frame[e]];
        const Mat96 B = deformation_gradient_jacobian(a[k], rest_gradient(t, e), t.weight[e], C);
        Mat6& block = work.pair_partial[t.pair_table[t.pair_table_offset[s] + k * n + k]];
        block.noalias() += B.transpose() * A * B;
        if (mode != GeometricStiffness::Off)
          block.bottomRightCorner<3, 3>() += v * rotational_geometric_block(a[k], rest_gradient(t, e), t.weight[e], C, p.P);
      }
      const double k_stab = m_stabilization[t.point_body[s]];
      if (k_stab > 0.0) {
        LocalStabilization& local = scratch.stabilization(n);
        local_stabilization(m_model.bodies[t.point_body[s]].points, t.point_index[s], r, k_stab, mode, true, local);
        for (int q = 0; q < n; ++q) {
          const int k = kernel_local(t, s, q);
          work.pair_partial[t.pair_table[t.pair_table_offset[s] + k * n + k]] += local.hessian.block<6, 6>(6 * q, 6 * q);
        }
      }
    }
  });
  const int frames = m_model.frame_count();
#pragma omp parallel for schedule(static)
  for (int i = 0; i < frames; ++i) {
    const int b = t.diagonal_block[i];
    for (int k = t.block_slot_offset[b]; k < t.block_slot_offset[b + 1]; ++k) blocks[i] += work.pair_partial[t.block_slots[k]];
  }
}

}  // namespace fascia
