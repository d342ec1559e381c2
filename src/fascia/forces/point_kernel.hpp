#pragma once
/// @file
/// The frame elasticity of one integration point and of one of its entries (a point and one of
/// its frames), written once on flat arrays and compiled both for the CPU and by nvcc for the
/// device. Every evaluator of the frame elasticity calls these functions: the reference one
/// (forces/frame_elasticity.cpp, through forces/frame_kinematics.hpp), the threaded CPU kernel
/// (forces/parallel_elasticity.cpp) and the CUDA backend (gpu/device_math.hpp, gpu_kernels.cu).
/// The evaluators differ only in how they loop over points (plain loops, OpenMP chunks, CUDA
/// threads) and where they add the results (the matrix, per-chunk slots, per-entry partials).
///
/// SPEC section 2: with \f$a_{is} = C_i \bar R_i \bar l_{is}\f$ (the lever arm), \f$C_i = R_i \bar R_i^T\f$
/// and \f$D_i = C_i - I\f$, a point's displacement gradient is
/// \f$H_s = \sum_i [(u_i + D_i \bar R_i \bar l_{is}) g_{is}^T + w_{is} D_i]\f$ and a variation
/// \f$\delta q_i = (\delta x_i, \delta\theta_i)\f$ gives
/// \f$\delta F_s = \sum_i (\delta x_i + \delta\theta_i \times a_{is}) g_{is}^T + w_{is} [\delta\theta_i]_\times C_i\f$.
///
/// Plain C++ on raw pointers (math/flat_matrix.hpp conventions: 3x3 matrices column-major, as
/// Eigen's Mat3::data(); vec() stacks columns); no Eigen, no allocation, no CUDA types.

#include "fascia/math/flat_matrix.hpp"

namespace fascia::kernel {

/// The per-point and per-entry tables the kernel reads (host or device memory).
struct PointTables {
  const int* entry_offset = nullptr;  ///< entries of point s: [entry_offset[s], entry_offset[s + 1])
  const int* entry_frame = nullptr;   ///< frame of each entry
  const double* weight = nullptr;     ///< \f$w_{is}\f$
  const double* gradient = nullptr;   ///< \f$g_{is}\f$, 3 per entry
  /// \f$\bar R_i \bar l_{is} = \bar p_s - \bar x_i\f$, 3 per entry: the rest lever, from which the
  /// lever arm of a state is \f$a_{is} = C_i \bar R_i \bar l_{is}\f$.
  const double* rest_lever = nullptr;
  const double* volume = nullptr;     ///< per point
};

/// The frames' part of a state the kernel reads (forces/frame_kinematics.hpp FrameRotations).
struct FrameStates {
  const double* u = nullptr;  ///< displacement \f$u_i\f$, 3 per frame
  const double* C = nullptr;  ///< \f$C_i = R_i \bar R_i^T\f$, 9 per frame
  const double* D = nullptr;  ///< \f$D_i = C_i - I\f$ (from the relative quaternion, no cancellation), 9 per frame
};

// ---------------------------------------------------------------- one entry

/// \f$H \mathrel{+}= (u + D \bar r) g^T + w D\f$: one entry's part of the displacement gradient, from
/// the frame's u and D and the entry's rest lever \f$\bar r\f$, gradient g and weight w.
FASCIA_HD void add_entry_displacement_gradient(const double* u, const double* D, const double* rest_lever,
                                               const double* g, double w, double* H) {
  double moved[3];
  flat::mat_vec(D, rest_lever, moved);
  for (int k = 0; k < 3; ++k) moved[k] = u[k] + moved[k];
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) H[3 * c + r] += moved[r] * g[c];
  for (int k = 0; k < 9; ++k) H[k] += w * D[k];
}

/// \f$B^T \mathrm{vec}(Q)\f$ of one entry times `scale`, into out[6]: the generalised force
/// \f$(Q g,\; a \times Q g + w \sum_j c_j \times q_j)\f$ of a stress-like Q (\f$c_j, q_j\f$ the
/// columns of C and Q).
FASCIA_HD void entry_force(const double* a, const double* g, double w, const double* C, const double* Q,
                           double scale, double* out) {
  double Qg[3];
  flat::mat_vec(Q, g, Qg);
  double spin[3] = {0.0, 0.0, 0.0};
  for (int j = 0; j < 3; ++j) {
    double c[3];
    flat::cross(C + 3 * j, Q + 3 * j, c);
    for (int k = 0; k < 3; ++k) spin[k] += c[k];
  }
  double aQg[3];
  flat::cross(a, Qg, aQg);
  for (int k = 0; k < 3; ++k) {
    out[k] = scale * Qg[k];
    out[3 + k] = scale * (aQg[k] + w * spin[k]);
  }
}

/// \f$\delta F \mathrel{+}= B\,\delta q\f$ of one entry: \f$(\delta x + \delta\theta \times a) g^T + w [\delta\theta]_\times C\f$,
/// dq = (dx, dtheta).
FASCIA_HD void add_entry_variation(const double* a, const double* g, double w, const double* C, const double* dq,
                                   double* dF) {
  double ta[3], W[9], WC[9];
  flat::cross(dq + 3, a, ta);
  flat::skew(dq + 3, W);
  flat::mat_mul(W, C, WC);
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) dF[3 * c + r] += (dq[r] + ta[r]) * g[c] + w * WC[3 * c + r];
}

/// The entry's rotational geometric block \f$G = \mathrm{sym}(T) - \mathrm{tr}(T) I\f$,
/// \f$T = (a g^T + w C) P^T\f$ (the Hessian of \f$P : \delta F\f$ in the frame's rotation), into G[9].
FASCIA_HD void entry_geometric_block(const double* a, const double* g, double w, const double* C, const double* P,
                                     double* G) {
  double M[9];
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) M[3 * c + r] = a[r] * g[c] + w * C[3 * c + r];
  double T[9];
  flat::mat_mul_bt(M, P, T);
  const double tr = flat::trace(T);
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) G[3 * c + r] = 0.5 * (T[3 * c + r] + T[3 * r + c]);
  G[0] -= tr;
  G[4] -= tr;
  G[8] -= tr;
}

// ---------------------------------------------------------------- one point

/// The lever arm \f$a = C_i \bar R_i \bar l_{is}\f$ of entry e, into a[3].
FASCIA_HD void entry_lever(const PointTables& t, const FrameStates& f, int e, double* a) {
  flat::mat_vec(f.C + 9 * t.entry_frame[e], t.rest_lever + 3 * e, a);
}

/// The displacement gradient \f$H_s\f$ of point s, into H[9].
FASCIA_HD void point_displacement_gradient(const PointTables& t, const FrameStates& f, int s, double* H) {
  for (int k = 0; k < 9; ++k) H[k] = 0.0;
  for (int e = t.entry_offset[s]; e < t.entry_offset[s + 1]; ++e) {
    const int i = t.entry_frame[e];
    add_entry_displacement_gradient(f.u + 3 * i, f.D + 9 * i, t.rest_lever + 3 * e, t.gradient + 3 * e, t.weight[e], H);
  }
}

/// Green-Lagrange strain \f$E = \tfrac12 (H + H^T + H^T H)\f$.
FASCIA_HD void green_strain(const double* H, double* E) {
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) {
      const double hth = H[3 * r] * H[3 * c] + H[3 * r + 1] * H[3 * c + 1] + H[3 * r + 2] * H[3 * c + 2];
      E[3 * c + r] = 0.5 * (H[3 * c + r] + H[3 * r + c] + hth);
    }
}

/// Saint Venant-Kirchhoff: \f$S = \lambda\,\mathrm{tr}(E) I + 2\mu E\f$, \f$W = \tfrac12\lambda\,\mathrm{tr}(E)^2 + \mu E:E\f$.
FASCIA_HD void stvk_stress(double lambda, double mu, const double* E, double* S, double* W) {
  const double tr = flat::trace(E);
  double ee = 0.0;
  for (int k = 0; k < 9; ++k) {
    S[k] = 2.0 * mu * E[k];
    ee += E[k] * E[k];
  }
  S[0] += lambda * tr;
  S[4] += lambda * tr;
  S[8] += lambda * tr;
  *W = 0.5 * lambda * tr * tr + mu * ee;
}

/// StVK at F = I + H: F, E, S, the first Piola-Kirchhoff stress P = F S and the energy density W.
FASCIA_HD void stvk_point(const double* H, double lambda, double mu, double* F, double* E, double* S, double* P,
                          double* W) {
  for (int k = 0; k < 9; ++k) F[k] = H[k];
  F[0] += 1.0;
  F[4] += 1.0;
  F[8] += 1.0;
  green_strain(H, E);
  stvk_stress(lambda, mu, E, S, W);
  flat::mat_mul(F, S, P);
}

/// The 9x9 tangent \f$\mathbb{A} = \partial P / \partial F\f$ of StVK in vec(dF), column-major into A[81],
/// without the geometric term \f$S \otimes I\f$ when `material_only`: its 3x3 block (b, a) is
/// \f$\lambda F_b F_a^T + \mu (\delta_{ab} F F^T + F_a F_b^T) + S_{ba} I\f$, \f$F_a\f$ the columns of F
/// (from \f$\delta W = \lambda\,\mathrm{tr}(\delta E)\,\mathrm{tr}(\Delta E) + 2\mu\,\delta E : \Delta E\f$,
/// \f$\delta E = \mathrm{sym}(F^T \delta F)\f$).
FASCIA_HD void stvk_tangent(double lambda, double mu, const double* F, const double* S, bool material_only,
                            double* A) {
  double FFt[9];
  flat::mat_mul_bt(F, F, FFt);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      const double* Fa = F + 3 * a;
      const double* Fb = F + 3 * b;
      for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) {
          double v = lambda * Fb[i] * Fa[j] + mu * Fa[i] * Fb[j];
          if (a == b) v += mu * FFt[3 * j + i];
          if (!material_only && i == j) v += S[3 * a + b];
          A[9 * (3 * a + j) + 3 * b + i] = v;
        }
    }
}

/// \f$\delta P = \mathbb{A}\,\delta F\f$ of StVK without forming \f$\mathbb{A}\f$: \f$F \delta S\f$
/// (+ \f$\delta F S\f$ with the geometric term), \f$\delta S = \lambda\,\mathrm{tr}(\delta E) I + 2\mu\,\delta E\f$,
/// \f$\delta E = \mathrm{sym}(F^T \delta F)\f$.
FASCIA_HD void stvk_tangent_apply(const double* F, const double* S, double lambda, double mu, bool geometric,
                                  const double* dF, double* dP) {
  double FtdF[9];
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r)
      FtdF[3 * c + r] = F[3 * r] * dF[3 * c] + F[3 * r + 1] * dF[3 * c + 1] + F[3 * r + 2] * dF[3 * c + 2];
  double dS[9];
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) dS[3 * c + r] = mu * (FtdF[3 * c + r] + FtdF[3 * r + c]);
  const double tr = flat::trace(FtdF);
  dS[0] += lambda * tr;
  dS[4] += lambda * tr;
  dS[8] += lambda * tr;
  flat::mat_mul(F, dS, dP);
  if (geometric) {
    double dFS[9];
    flat::mat_mul(dF, S, dFS);
    for (int k = 0; k < 9; ++k) dP[k] += dFS[k];
  }
}

/// \f$\delta F_s = \sum_i B_{is}\,\delta q_i\f$ of point s for the generalised displacement x (6 per
/// frame), into dF[9]; `levers` holds the point's lever arms (3 per entry, in entry order).
FASCIA_HD void point_variation(const PointTables& t, const FrameStates& f, int s, const double* levers,
                               const double* x, double* dF) {
  for (int k = 0; k < 9; ++k) dF[k] = 0.0;
  const int first = t.entry_offset[s];
  for (int e = first; e < t.entry_offset[s + 1]; ++e) {
    const int i = t.entry_frame[e];
    add_entry_variation(levers + 3 * (e - first), t.gradient + 3 * e, t.weight[e], f.C + 9 * i, x + 6 * i, dF);
  }
}

}  // namespace fascia::kernel
