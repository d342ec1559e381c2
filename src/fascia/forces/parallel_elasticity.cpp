#include "fascia/forces/parallel_elasticity.hpp"

#include <cmath>
#include <stdexcept>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "fascia/forces/elastic_point_kernel.hpp"
#include "fascia/forces/enhanced_strain.hpp"
#include "fascia/math/rotation.hpp"

namespace fascia {

namespace {

int current_thread() {
#ifdef _OPENMP
  return omp_get_thread_num();
#else
  return 0;
#endif
}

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

/// Per-thread scratch of one point's neighbours.
struct PointScratch {
  std::vector<Vec3> lever;
  std::vector<Mat3> T;
  std::vector<Mat96> AB;
  void reserve(int n) {
    lever.resize(n);
    T.resize(n);
    AB.resize(n);
  }
};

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
  for (int b = 0; b < static_cast<int>(model.bodies.size()); ++b) m_covered[b] = kernel_handles_body(model, b);
  m_chunk_energy.assign(m_tables.chunk_count(), 0.0);
  m_frame_partial.assign(m_tables.slot_count(), Vec6::Zero());
  m_magnitude_partial.assign(m_tables.slot_count(), Vec6::Zero());
  m_pair_partial.assign(m_tables.pair_slot_count(), Mat6::Zero());
  const int n = max_neighbours(m_tables);
#pragma omp parallel
  t_scratch.reserve(n);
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

void ParallelElasticity::evaluate(const FrameRotations& r, const ElasticRequest& rq) {
  const ElasticTables& t = m_tables;
  if (t.empty()) return;
  const kernel::FrameState fs = kernel::frame_state(r);
  const bool gradient = rq.gradient != nullptr, magnitude = rq.gradient_magnitude != nullptr;
  const bool hessian = rq.hessian != nullptr;
  const GeometricStiffness mode = rq.geometric;
  for_each_chunk([&](int c, int begin, int end, PointScratch& scratch) {
    if (gradient)
      for (int k = t.chunk_slot_begin[c]; k < t.chunk_slot_begin[c + 1]; ++k) m_frame_partial[k].setZero();
    if (magnitude)
      for (int k = t.chunk_slot_begin[c]; k < t.chunk_slot_begin[c + 1]; ++k) m_magnitude_partial[k].setZero();
    if (hessian)
      for (int k = t.chunk_pair_begin[c]; k < t.chunk_pair_begin[c + 1]; ++k) m_pair_partial[k].setZero();
    double energy = 0.0;
    for (int s = begin; s < end; ++s) {
      const PointState p = point_state(t, s, fs);
      const double v = t.volume[s];
      energy += v * p.W;
      const int first = t.entry_offset[s], n = t.entry_offset[s + 1] - first;
      const Vec3* a = levers(t, s, r, scratch);
      if (gradient || hessian)
        for (int k = 0; k < n; ++k) {
          const int e = first + k;
          const Mat3& C = r.relative[t.entry_frame[e]];
          const Vec6 f = v * deformation_gradient_jacobian_transpose(a[k], kernel::rest_gradient(t, e), t.weight[e], C, p.P);
          if (gradient) m_frame_partial[t.entry_slot[e]] += f;
          if (magnitude) m_magnitude_partial[t.entry_slot[e]] += f.cwiseAbs();
          if (hessian && mode != GeometricStiffness::Off) {
            Mat6& block = m_pair_partial[t.pair_table[t.pair_table_offset[s] + k * n + k]];
            block.bottomRightCorner<3, 3>() += v * rotational_block(a[k], kernel::rest_gradient(t, e), t.weight[e], C, p.P);
            if (mode == GeometricStiffness::Full) block.bottomRightCorner<3, 3>() -= 0.5 * skew(f.tail<3>());
          }
        }
      if (!hessian) continue;
      const Mat9 A = v * point_tangent_9(t, s, p, mode);
      for (int k = 0; k < n; ++k) {
        const int e = first + k;
        scratch.T[k] = kernel::rotation_lever(a[k], kernel::rest_gradient(t, e), t.weight[e], r.relative[t.entry_frame[e]]);
        scratch.AB[k] = kernel::tangent_times_jacobian(A, kernel::rest_gradient(t, e), scratch.T[k]);
      }
      const int* pairs = t.pair_table.data() + t.pair_table_offset[s];
      for (int k = 0; k < n; ++k) {
        const Vec3 g = kernel::rest_gradient(t, first + k);
        for (int l = k; l < n; ++l) {
          const Mat6 X = kernel::jacobian_transpose_times(g, scratch.T[k], scratch.AB[l]);
          m_pair_partial[pairs[k * n + l]] += X;
          if (l != k) m_pair_partial[pairs[l * n + k]] += X.transpose();
        }
      }
    }
    m_chunk_energy[c] = energy;
  });
  if (rq.energy)
    for (int c = 0; c < t.chunk_count(); ++c) *rq.energy += m_chunk_energy[c];
  if (gradient) reduce_frames(m_frame_partial, *rq.gradient);
  if (magnitude) reduce_frames(m_magnitude_partial, *rq.gradient_magnitude);
  if (hessian) {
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
