#include "fascia/forces/gauge_stabilization.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "fascia/forces/ordered_parallel.hpp"
#include "fascia/math/rotation.hpp"
#include "fascia/model/state.hpp"

namespace fascia {

namespace {

/// vee(X) = axial(X - X^T) = (X21 - X12, X02 - X20, X10 - X01).
Vec3 vee(const Mat3& X) { return Vec3(X(2, 1) - X(1, 2), X(0, 2) - X(2, 0), X(1, 0) - X(0, 1)); }

/// The 3x9 matrix of dF -> vee(C^T dF) on column-stacked vec(dF).
Eigen::Matrix<double, 3, 9> vee_of_rotated(const Mat3& C) {
  // (C^T dF)(r, c) = C.col(r) . dF.col(c); dF.col(c) occupies vec entries [3c, 3c + 3).
  Eigen::Matrix<double, 3, 9> V = Eigen::Matrix<double, 3, 9>::Zero();
  V.block<1, 3>(0, 3) = C.col(2).transpose();   // X21
  V.block<1, 3>(0, 6) -= C.col(1).transpose();  // - X12
  V.block<1, 3>(1, 6) = C.col(0).transpose();   // X02
  V.block<1, 3>(1, 0) -= C.col(2).transpose();  // - X20
  V.block<1, 3>(2, 0) = C.col(1).transpose();   // X10
  V.block<1, 3>(2, 3) -= C.col(0).transpose();  // - X01
  return V;
}

}  // namespace

namespace {

/// Energy and gradient alone, without forming B or J: \f$J^T m = B^T (V^T m) + J_r^T m\f$ with
/// \f$V\f$ = vee_of_rotated(\f$\bar C\f$) (3x9) and \f$J_r\f$ the blend's own rotation part; B^T of a
/// 9-vector is deformation_gradient_jacobian_transpose, O(n) instead of the 9 x 6n product.
void stabilization_gradient(const IntegrationTable& t, int s, const FrameRotations& r, double c, const Mat3& F,
                            LocalStabilization& out) {
  const int first = t.begin(s), n = t.end(s) - first;
  Mat3 C_blend = Mat3::Zero();
  for (int k = 0; k < n; ++k) C_blend += t.weight[first + k] * r.relative[t.frame[first + k]];
  const Vec3 m = vee(C_blend.transpose() * F);
  out.energy = 0.5 * c * m.squaredNorm();
  const Vec9 y = vee_of_rotated(C_blend).transpose() * m;
  const Eigen::Map<const Mat3> Q(y.data());
  for (int k = 0; k < n; ++k) {
    const int e = first + k;
    const Mat3& C = r.relative[t.frame[e]];
    const Mat3 M = C.transpose() * F;
    Vec6 g = deformation_gradient_jacobian_transpose(lever_arm(t, e, r), t.gradient[e], t.weight[e], C, Q);
    g.tail<3>() -= t.weight[e] * C * ((M.trace() * Mat3::Identity() - M).transpose() * m);
    out.gradient.segment<6>(6 * k) = c * g;
  }
}

}  // namespace

namespace {

/// local_stabilization, with two more ways out: `apply_x` (H x added to `apply_y`), or
/// `second_order` (a run's sum): the Hessian's terms other than the Gauss-Newton c J^T J are added
/// to *second_order, and J is left in out.J for the caller to stack (run_stabilization).
void point_stabilization(const IntegrationTable& t, int s, const FrameRotations& r, double stiffness,
                         GeometricStiffness mode, bool want_hessian, LocalStabilization& out, const VecX* apply_x,
                         VecX* apply_y, MatX* second_order) {
  const int first = t.begin(s);
  const int n = t.end(s) - first;
  out.energy = 0.0;
  out.gradient.setZero(6 * n);
  const bool form = want_hessian && !apply_x;
  if (form && !second_order) out.hessian.setZero(6 * n, 6 * n);
  MatX& H = second_order ? *second_order : out.hessian;
  const double c = stiffness * t.volume[s];
  if (c == 0.0) return;
  const Mat3 F = Mat3::Identity() + displacement_gradient(t, s, r);
  if (!want_hessian) return stabilization_gradient(t, s, r, c, F, out);
  auto& B = out.B;
  B.resize(9, 6 * n);
  std::vector<Mat3>& Y = out.Y;
  Y.resize(n);
  Mat3 C_blend = Mat3::Zero();
  for (int k = 0; k < n; ++k) {
    const int e = first + k;
    const Vec3 a = lever_arm(t, e, r);
    const Mat3& C = r.relative[t.frame[e]];
    B.middleCols<6>(6 * k) = deformation_gradient_jacobian(a, t.gradient[e], t.weight[e], C);
    Y[k] = a * t.gradient[e].transpose() + t.weight[e] * C;
    C_blend += t.weight[e] * C;
  }
  // m = vee(Cb^T F): the point's blended frame rotation against the material rotation.
  const Vec3 m = vee(C_blend.transpose() * F);
  auto& J = out.J;
  J.noalias() = vee_of_rotated(C_blend).lazyProduct(B);  // 3 x 9 x 6n: GEMM packing would dominate
  for (int k = 0; k < n; ++k) {
    const int e = first + k;
    const Mat3& C = r.relative[t.frame[e]];
    const Mat3 M = C.transpose() * F;
    J.middleCols<3>(6 * k + 3) -= t.weight[e] * (M.trace() * Mat3::Identity() - M) * C.transpose();
  }
  out.energy = 0.5 * c * m.squaredNorm();
  out.gradient.noalias() = c * J.transpose() * m;
  if (!want_hessian) return;

  const Mat3 P_eff = C_blend * skew(m);  // C_b^T d2F term, as the elasticity's with P = C_b [m]x
  const Mat3 tail_base = skew(m).transpose();
  if (apply_x) {
    const VecX& x = *apply_x;
    VecX& y = *apply_y;
    y.noalias() += c * J.transpose() * (J * x);
    if (mode == GeometricStiffness::Off) return;
    for (int l = 0; l < n; ++l) {
      const int e = first + l;
      const Mat3& C = r.relative[t.frame[e]];
      const double w = t.weight[e];
      Mat3 block = rotation_hessian_of_trace(Y[l] * P_eff.transpose()) +
                   w * rotation_hessian_of_trace(F * tail_base * C.transpose());
      y.segment<3>(6 * l + 3) += c * block * x.segment<3>(6 * l + 3);
      const Mat3 tail = w * tail_base * C.transpose();
      const Vec3 x_theta = x.segment<3>(6 * l + 3);
      Vec3 Xx = Vec3::Zero();
      for (int q = 0; q < 6 * n; ++q) {
        const Eigen::Map<const Mat3> dF(B.col(q).data());
        const Vec3 Xq = vee(dF * tail);
        Xx += Xq * x[q];
        y[q] += c * Xq.dot(x_theta);
      }
      y.segment<3>(6 * l + 3) += c * Xx;
    }
    return;
  }
  if (!second_order) H.noalias() += c * J.transpose() * J;
  if (mode == GeometricStiffness::Off) return;
  auto& X = out.X;
  X.resize(3, 6 * n);
  for (int l = 0; l < n; ++l) {
    const int e = first + l;
    const Mat3& C = r.relative[t.frame[e]];
    const double w = t.weight[e];
    // Cb^T d2F (every neighbour's rotation) and d2Cb^T F (w_l Z C_l).
    H.block<3, 3>(6 * l + 3, 6 * l + 3) +=
        c * (rotation_hessian_of_trace(Y[l] * P_eff.transpose()) +
             w * rotation_hessian_of_trace(F * tail_base * C.transpose()));
    // 2 dCb^T dF: rows theta_l against every local DOF, and the transpose.
    const Mat3 tail = w * tail_base * C.transpose();
    for (int q = 0; q < 6 * n; ++q) {
      const Eigen::Map<const Mat3> dF(B.col(q).data());
      X.col(q) = vee(dF * tail);
    }
    H.middleRows<3>(6 * l + 3) += c * X;
    H.middleCols<3>(6 * l + 3) += c * X.transpose();
  }
  if (mode == GeometricStiffness::Full)
    for (int l = 0; l < n; ++l)
      H.block<3, 3>(6 * l + 3, 6 * l + 3) -= 0.5 * skew(out.gradient.segment<3>(6 * l + 3));
}

}  // namespace

void local_stabilization(const IntegrationTable& t, int s, const FrameRotations& r, double stiffness,
                         GeometricStiffness mode, bool want_hessian, LocalStabilization& out, const VecX* apply_x,
                         VecX* apply_y) {
  point_stabilization(t, s, r, stiffness, mode, want_hessian, out, apply_x, apply_y, nullptr);
}

void run_stabilization(const IntegrationTable& t, int begin, int end, const FrameRotations& r, double stiffness,
                       GeometricStiffness mode, bool want_hessian, LocalStabilization& work, RunStabilizationSum& sum) {
  const int n = t.end(begin) - t.begin(begin);
  sum.energy = 0.0;
  sum.gradient.setZero(6 * n);
  if (want_hessian) {
    sum.hessian.setZero(6 * n, 6 * n);
    sum.gauss_newton.resize(3 * kStackedPoints, 6 * n);
  }
  int rows = 0;
  const auto add_stacked = [&] {
    const auto G = sum.gauss_newton.topRows(rows);
    sum.hessian.noalias() += G.transpose() * G;
    rows = 0;
  };
  for (int s = begin; s < end; ++s) {
    point_stabilization(t, s, r, stiffness, mode, want_hessian, work, nullptr, nullptr,
                        want_hessian ? &sum.hessian : nullptr);
    sum.energy += work.energy;
    sum.gradient += work.gradient;
    const double c = stiffness * t.volume[s];
    if (!want_hessian || c == 0.0) continue;
    sum.gauss_newton.middleRows<3>(rows) = std::sqrt(c) * work.J;
    rows += 3;
    if (rows == sum.gauss_newton.rows()) add_stacked();
  }
  if (rows > 0) add_stacked();
}

double stabilization_stiffness(const Body& body) {
  if (body.gauge_stabilization == 0.0 || !body.law) return 0.0;
  // The shear modulus at rest: the largest shear entry, since a condensed law (a rod's uniaxial
  // stress, material/condensed_law.hpp) may drop the shear in the plane of the section.
  const Mat6 C = body.law->tangent(Mat3::Zero());
  return body.gauge_stabilization * std::max({C(3, 3), C(4, 4), C(5, 5)});
}

namespace {

template <class Fn>
void for_each_stabilized_point(const Model& model, int only_body, Fn&& fn) {
  for (std::size_t b = 0; b < model.bodies.size(); ++b) {
    if (!selects(only_body, b)) continue;
    const Body& body = model.bodies[b];
    const double k = stabilization_stiffness(body);
    if (k == 0.0) continue;
    for (int s = 0; s < body.points.size(); ++s) fn(static_cast<int>(b), body, s, k);
  }
}

}  // namespace

namespace {

/// The starts of the runs of same_frame_runs (work storage of evaluate_gauge_stabilization).
struct SameFrameRuns {
  std::vector<int> start;
};

/// Starts of the runs of consecutive points of `t` whose frame lists are equal (and end).
void same_frame_runs(const IntegrationTable& t, std::vector<int>& start) {
  start.clear();
  for (int s = 0; s < t.size(); ++s) {
    const bool same = s > 0 && t.end(s) - t.begin(s) == t.end(s - 1) - t.begin(s - 1) &&
                      std::equal(t.frame.begin() + t.begin(s), t.frame.begin() + t.end(s), t.frame.begin() + t.begin(s - 1));
    if (!same) start.push_back(s);
  }
  start.push_back(t.size());
}

}  // namespace

void evaluate_gauge_stabilization(const Model& model, const State& state, const FrameRotations& r,
                                  const PotentialRequest& rq, int only_body) {
  ForceScratch scratch;
  evaluate_gauge_stabilization(model, state, r, rq, only_body, scratch);
}

void evaluate_gauge_stabilization(const Model& model, const State& /*state*/, const FrameRotations& r,
                                  const PotentialRequest& rq, int only_body, ForceScratch& scratch) {
  // Runs of points with the same frames (a cell's points, with trilinear or linear weights) are
  // summed on threads and added in run order (forces/ordered_parallel.hpp): one scatter a run.
  // The buffers are reused from call to call (no allocation once grown).
  std::vector<RunStabilizationSum>& results = scratch.get<std::vector<RunStabilizationSum>>();
  std::vector<int>& run = scratch.get<SameFrameRuns>().start;
  PerThread<LocalStabilization>& locals = scratch.get<PerThread<LocalStabilization>>().for_team();
  BodyStencilBlocks blocks(rq.pattern, StencilKind::IntegrationPoints);
  const bool hessian = rq.hessian != nullptr;
  for (std::size_t b = 0; b < model.bodies.size(); ++b) {
    if (!selects(only_body, b)) continue;
    const Body& body = model.bodies[b];
    const double k = stabilization_stiffness(body);
    if (k == 0.0) continue;
    const IntegrationTable& t = body.points;
    same_frame_runs(t, run);
    const auto frames_of = [&](int j) { return t.end(run[j]) - t.begin(run[j]); };
    evaluate_in_order(
        static_cast<int>(run.size()) - 1, t.size() >= kParallelWork, results,
        [&](int j) {
          const long n = 6L * frames_of(j);
          return hessian ? n * n : n;
        },
        [&](int j, RunStabilizationSum& sum) {
          run_stabilization(t, run[j], run[j + 1], r, k, rq.geometric, hessian, locals.mine(), sum);
        },
        [&](int j, const RunStabilizationSum& sum) {
          if (rq.energy) *rq.energy += sum.energy;
          const int first = t.begin(run[j]), n = frames_of(j);
          if (rq.gradient)
            for (int q = 0; q < n; ++q) rq.gradient->segment<6>(6 * t.frame[first + q]) += sum.gradient.segment<6>(6 * q);
          if (hessian) {
            const int* pairs = blocks.of(static_cast<int>(b), run[j]);
            for (int p = 0; p < n; ++p)
              for (int q = 0; q < n; ++q) rq.hessian->block(pairs[p * n + q]) += sum.hessian.block<6, 6>(6 * p, 6 * q);
          }
        });
  }
}

void apply_gauge_stabilization_hessian(const Model& model, const State& /*state*/, const FrameRotations& r,
                                       GeometricStiffness mode, const VecX& x, VecX& y, int only_body) {
  if (mode == GeometricStiffness::Full)
    throw std::invalid_argument("matrix-free stiffness is symmetric: use geometric_stiffness symmetric or off");
  LocalStabilization local;
  VecX xl, yl;
  for_each_stabilized_point(model, only_body, [&](int, const Body& body, int s, double k) {
    const IntegrationTable& t = body.points;
    const int first = t.begin(s), n = t.end(s) - first;
    xl.resize(6 * n);
    for (int q = 0; q < n; ++q) xl.segment<6>(6 * q) = x.segment<6>(6 * t.frame[first + q]);
    yl.setZero(6 * n);
    local_stabilization(t, s, r, k, mode, true, local, &xl, &yl);
    for (int q = 0; q < n; ++q) y.segment<6>(6 * t.frame[first + q]) += yl.segment<6>(6 * q);
  });
}

void add_gauge_stabilization_diagonal(const Model& model, const State& /*state*/, const FrameRotations& r,
                                      GeometricStiffness mode, std::vector<Mat6>& blocks, int only_body) {
  LocalStabilization local;
  for_each_stabilized_point(model, only_body, [&](int, const Body& body, int s, double k) {
    const IntegrationTable& t = body.points;
    local_stabilization(t, s, r, k, mode, true, local);
    const int first = t.begin(s), n = t.end(s) - first;
    for (int q = 0; q < n; ++q) blocks[t.frame[first + q]] += local.hessian.block<6, 6>(6 * q, 6 * q);
  });
}

}  // namespace fascia
