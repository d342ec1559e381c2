#include "fascia/forces/gauge_stabilization.hpp"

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

/// Energy, gradient and Hessian of the stabilisation of one integration point, over its n
/// neighbours (local DOF 6 k .. 6 k + 5 for neighbour k).
struct LocalStabilization {
  double energy = 0.0;
  VecX gradient;
  MatX hessian;
};

void local_stabilization(const IntegrationTable& t, int s, const State& state, const FrameRotations& r,
                         double stiffness, GeometricStiffness mode, bool want_hessian, LocalStabilization& out) {
  const int first = t.begin(s);
  const int n = t.end(s) - first;
  out.energy = 0.0;
  out.gradient.setZero(6 * n);
  if (want_hessian) out.hessian.setZero(6 * n, 6 * n);
  const Mat3 F = deformation_gradient(t, s, state, r);
  Eigen::Matrix<double, 9, Eigen::Dynamic> B(9, 6 * n);
  std::vector<Mat3> Y(n);
  for (int k = 0; k < n; ++k) {
    const int e = first + k;
    const Vec3 a = lever_arm(t, e, r);
    const Mat3& C = r.relative[t.frame[e]];
    B.middleCols<6>(6 * k) = deformation_gradient_jacobian(a, t.gradient[e], t.weight[e], C);
    Y[k] = a * t.gradient[e].transpose() + t.weight[e] * C;
  }
  for (int k = 0; k < n; ++k) {
    const int e = first + k;
    const double c = stiffness * t.volume[s] * t.weight[e];
    if (c == 0.0) continue;
    const Mat3& C = r.relative[t.frame[e]];
    const Mat3 M = C.transpose() * F;
    const Vec3 v = vee(M);
    const Mat3 T = M.trace() * Mat3::Identity() - M;
    Eigen::Matrix<double, 3, Eigen::Dynamic> J = vee_of_rotated(C) * B;
    J.middleCols<3>(6 * k + 3) -= T * C.transpose();
    out.energy += 0.5 * c * v.squaredNorm();
    const VecX g = c * J.transpose() * v;
    out.gradient += g;
    if (!want_hessian) continue;
    out.hessian.noalias() += c * J.transpose() * J;
    if (mode == GeometricStiffness::Off) continue;
    // C_i^T d2F: for every neighbour l, a rotational block as in the elasticity with P = C [v]x.
    const Mat3 P_eff = C * skew(v);
    for (int l = 0; l < n; ++l)
      out.hessian.block<3, 3>(6 * l + 3, 6 * l + 3) += c * rotation_hessian_of_trace(Y[l] * P_eff.transpose());
    // d2C_i^T F: rotational block of frame k.
    out.hessian.block<3, 3>(6 * k + 3, 6 * k + 3) +=
        c * rotation_hessian_of_trace(F * skew(v).transpose() * C.transpose());
    // 2 dC_i^T dF: rows theta_k against every local DOF, and the transpose.
    Eigen::Matrix<double, 3, Eigen::Dynamic> X(3, 6 * n);
    const Mat3 tail = skew(v).transpose() * C.transpose();
    for (int m = 0; m < 6 * n; ++m) {
      const Eigen::Map<const Mat3> dF(B.col(m).data());
      X.col(m) = vee(dF * tail);
    }
    out.hessian.middleRows<3>(6 * k + 3) += c * X;
    out.hessian.middleCols<3>(6 * k + 3) += c * X.transpose();
    if (mode == GeometricStiffness::Full)
      for (int l = 0; l < n; ++l)
        out.hessian.block<3, 3>(6 * l + 3, 6 * l + 3) -= 0.5 * skew(g.segment<3>(6 * l + 3));
  }
}

double stabilization_stiffness(const Body& body) {
  return body.gauge_stabilization * body.law->tangent(Mat3::Zero())(3, 3);
}

template <class Fn>
void for_each_stabilized_point(const Model& model, Fn&& fn) {
  for (std::size_t b = 0; b < model.bodies.size(); ++b) {
    const Body& body = model.bodies[b];
    const double k = stabilization_stiffness(body);
    if (k == 0.0) continue;
    for (int s = 0; s < body.points.size(); ++s) fn(static_cast<int>(b), body, s, k);
  }
}

}  // namespace

void evaluate_gauge_stabilization(const Model& model, const State& state, const FrameRotations& r,
                                  const ElasticRequest& rq) {
  LocalStabilization local;
  for_each_stabilized_point(model, [&](int b, const Body& body, int s, double k) {
    const IntegrationTable& t = body.points;
    local_stabilization(t, s, state, r, k, rq.geometric, rq.hessian != nullptr, local);
    if (rq.energy) *rq.energy += local.energy;
    const int first = t.begin(s), n = t.end(s) - first;
    if (rq.gradient)
      for (int q = 0; q < n; ++q) rq.gradient->segment<6>(6 * t.frame[first + q]) += local.gradient.segment<6>(6 * q);
    if (rq.hessian) {
      const int* pairs = rq.pattern->pair_block[b].data() + rq.pattern->pair_offset[b][s];
      for (int p = 0; p < n; ++p)
        for (int q = 0; q < n; ++q) rq.hessian->block(pairs[p * n + q]) += local.hessian.block<6, 6>(6 * p, 6 * q);
    }
  });
}

void apply_gauge_stabilization_hessian(const Model& model, const State& state, const FrameRotations& r,
                                       GeometricStiffness mode, const VecX& x, VecX& y) {
  LocalStabilization local;
  VecX xl;
  for_each_stabilized_point(model, [&](int, const Body& body, int s, double k) {
    const IntegrationTable& t = body.points;
    local_stabilization(t, s, state, r, k, mode, true, local);
    const int first = t.begin(s), n = t.end(s) - first;
    xl.resize(6 * n);
    for (int q = 0; q < n; ++q) xl.segment<6>(6 * q) = x.segment<6>(6 * t.frame[first + q]);
    const VecX yl = local.hessian * xl;
    for (int q = 0; q < n; ++q) y.segment<6>(6 * t.frame[first + q]) += yl.segment<6>(6 * q);
  });
}

void add_gauge_stabilization_diagonal(const Model& model, const State& state, const FrameRotations& r,
                                      GeometricStiffness mode, std::vector<Mat6>& blocks) {
  LocalStabilization local;
  for_each_stabilized_point(model, [&](int, const Body& body, int s, double k) {
    const IntegrationTable& t = body.points;
    local_stabilization(t, s, state, r, k, mode, true, local);
    const int first = t.begin(s), n = t.end(s) - first;
    for (int q = 0; q < n; ++q) blocks[t.frame[first + q]] += local.hessian.block<6, 6>(6 * q, 6 * q);
  });
}

}  // namespace fascia
