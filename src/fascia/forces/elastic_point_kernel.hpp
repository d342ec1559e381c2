#pragma once
/// @file
/// The per-point arithmetic of the threaded elasticity kernel, on the flat tables of
/// forces/elastic_tables.hpp: displacement gradient, Saint Venant-Kirchhoff stress and its 9x9
/// tangent in closed form. Same formulas as forces/frame_kinematics.hpp and
/// forces/enhanced_strain.hpp (plain points), written for fixed-size, allocation-free use.

#include "fascia/forces/elastic_tables.hpp"
#include "fascia/forces/frame_kinematics.hpp"

namespace fascia::kernel {

/// Per-frame quantities of a state the kernel reads: \f$u_i\f$, \f$C_i\f$, \f$D_i = C_i - I\f$.
struct FrameState {
  const Vec3* displacement;
  const Mat3* relative;
  const Mat3* relative_minus_identity;
};

inline FrameState frame_state(const FrameRotations& r) {
  return {r.displacement.data(), r.relative.data(), r.relative_minus_identity.data()};
}

inline Vec3 rest_gradient(const ElasticTables& t, int e) { return Vec3(t.gx[e], t.gy[e], t.gz[e]); }
inline Vec3 rest_lever(const ElasticTables& t, int e) { return Vec3(t.rx[e], t.ry[e], t.rz[e]); }

/// \f$H_s = \sum_i [(u_i + D_i \bar R_i \bar l_{is}) g_{is}^T + w_{is} D_i]\f$ (frame_kinematics.hpp).
inline Mat3 displacement_gradient(const ElasticTables& t, int s, const FrameState& f) {
  Mat3 H = Mat3::Zero();
  for (int e = t.entry_offset[s]; e < t.entry_offset[s + 1]; ++e) {
    const int i = t.entry_frame[e];
    const Mat3& D = f.relative_minus_identity[i];
    H.noalias() += (f.displacement[i] + D * rest_lever(t, e)) * rest_gradient(t, e).transpose();
    H.noalias() += t.weight[e] * D;
  }
  return H;
}

/// StVK: \f$S = \lambda\,\mathrm{tr}(E) I + 2\mu E\f$, \f$W = \tfrac12\lambda\,\mathrm{tr}(E)^2 + \mu E:E\f$.
inline void stvk_stress(double lambda, double mu, const Mat3& E, Mat3& S, double& W) {
  const double tr = E.trace();
  S = 2.0 * mu * E;
  S.diagonal().array() += lambda * tr;
  W = 0.5 * lambda * tr * tr + mu * E.squaredNorm();
}

/// The 9x9 tangent \f$\mathbb{A} = L^T \mathbb{C} L\f$ (+ \f$S \otimes I\f$ unless `material_only`) of
/// StVK in vec(dF) (columns stacked), in closed form: its 3x3 block (b, a) is
/// \f$\lambda F_b F_a^T + \mu (\delta_{ab} F F^T + F_a F_b^T) + S_{ba} I\f$, \f$F_a\f$ the columns of F
/// (from \f$\delta W = \lambda\,\mathrm{tr}(\delta E)\,\mathrm{tr}(\Delta E) + 2\mu\,\delta E : \Delta E\f$,
/// \f$\delta E = \mathrm{sym}(F^T \delta F)\f$).
inline Mat9 stvk_tangent(double lambda, double mu, const Mat3& F, const Mat3& S, bool material_only) {
  Mat9 A;
  const Mat3 FFt = F * F.transpose();
  for (int b = 0; b < 3; ++b)
    for (int a = 0; a < 3; ++a) {
      Mat3 block = lambda * F.col(b) * F.col(a).transpose() + mu * F.col(a) * F.col(b).transpose();
      if (a == b) block += mu * FFt;
      if (!material_only) block.diagonal().array() += S(b, a);
      A.block<3, 3>(3 * b, 3 * a) = block;
    }
  return A;
}

/// \f$T_{is} = a_{is} g_{is}^T + w_{is} C_i\f$: the rotation part of \f$B_{is}\f$ is
/// \f$\delta F = [\delta\theta]_\times T\f$, so column j of \f$\delta F\f$ is \f$\delta\theta \times T_{:j}\f$.
inline Mat3 rotation_lever(const Vec3& a, const Vec3& g, double w, const Mat3& C) {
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

}  // namespace fascia::kernel
