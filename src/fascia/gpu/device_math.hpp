#pragma once
/// @file
/// The per-item mathematics of the CUDA backend (SPEC figure 14), written once as
/// `__host__ __device__` functions on flat arrays so that the same code runs in the kernels
/// (gpu_kernels.cu) and on the CPU (flat_tables.cpp's FlatReference, tests/gpu), where it is
/// checked against forces/frame_elasticity to round-off. The elasticity of a point and of an
/// entry is forces/point_kernel.hpp's, the one kernel of every evaluator; this file adds the
/// backend's passes over it (per-entry partials), the quaternions, the per-frame reductions, the
/// loads, the mass and the implicit Euler step. Plain C++: no Eigen, no CUDA types.
///
/// Conventions: 3x3 matrices are 9 doubles in column-major order (vec() stacks columns, as
/// Eigen and frame_kinematics.hpp do: element (r, c) is m[3 c + r]); 6x6 blocks are 36 doubles
/// column-major; quaternions are (w, x, y, z); frame i owns DOF [6 i, 6 i + 6) (translation,
/// then world rotation increment).

#include <cmath>

#include "fascia/forces/point_kernel.hpp"

namespace fascia::gpu {

using flat::cross;
using flat::mat_mul;
using flat::mat_mul_bt;
using flat::mat_vec;
using flat::skew;

/// The flat tables of the device scheme (uploaded once), as raw pointers (host or device).
struct TableView {
  int frames = 0;
  int points = 0;
  int entries = 0;
  // per entry
  const int* entry_frame = nullptr;        ///< global frame index
  const double* weight = nullptr;          ///< w
  const double* gradient = nullptr;        ///< g, 3 per entry
  const double* rest_lever = nullptr;      ///< Rrest l-bar, 3 per entry
  // per point
  const int* point_offset = nullptr;       ///< entries of point s: [offset[s], offset[s+1])
  const double* volume = nullptr;
  const double* lambda = nullptr;          ///< StVK Lame parameters of the point's body
  const double* mu = nullptr;
  // per frame
  const int* slot_offset = nullptr;        ///< indirection: entries of frame i are slots[slot_offset[i] ..]
  const int* slots = nullptr;              ///< entry indices, ascending within a frame
  const double* rest_quat = nullptr;       ///< 4 per frame
  const double* mass = nullptr;            ///< lumped mass m_i
  const double* first_moment = nullptr;    ///< c_i, 3 per frame (rest frame axes)
  const double* inertia = nullptr;         ///< J_i, 9 per frame (rest frame axes)
  const double* frame_force = nullptr;     ///< sum of the model's frame forces, 3 per frame
  const unsigned char* prescribed = nullptr;  ///< 6 per frame
  double gravity[3] = {0.0, 0.0, 0.0};
};

/// Per-frame kinematic quantities of a state (frame_kinematics.hpp FrameRotations).
struct FrameView {
  const double* u = nullptr;      ///< displacement, 3 per frame
  const double* R = nullptr;      ///< 9 per frame
  const double* Rrest = nullptr;  ///< 9 per frame
  const double* C = nullptr;      ///< R Rrest^T
  const double* D = nullptr;      ///< C - I (from the relative quaternion)
};

/// The point and entry tables as forces/point_kernel.hpp reads them.
FASCIA_HD kernel::PointTables point_tables(const TableView& t) {
  kernel::PointTables p;
  p.entry_offset = t.point_offset;
  p.entry_frame = t.entry_frame;
  p.weight = t.weight;
  p.gradient = t.gradient;
  p.rest_lever = t.rest_lever;
  p.volume = t.volume;
  return p;
}

FASCIA_HD kernel::FrameStates frame_states(const FrameView& f) {
  kernel::FrameStates s;
  s.u = f.u;
  s.C = f.C;
  s.D = f.D;
  return s;
}

// ---------------------------------------------------------------- quaternions (w, x, y, z)

/// Eigen's Quaternion::toRotationMatrix.
FASCIA_HD void quat_to_matrix(const double* q, double* R) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  const double tx = 2 * x, ty = 2 * y, tz = 2 * z;
  const double twx = tx * w, twy = ty * w, twz = tz * w;
  const double txx = tx * x, txy = ty * x, txz = tz * x;
  const double tyy = ty * y, tyz = tz * y, tzz = tz * z;
  R[0] = 1 - (tyy + tzz); R[3] = txy - twz;       R[6] = txz + twy;
  R[1] = txy + twz;       R[4] = 1 - (txx + tzz); R[7] = tyz - twx;
  R[2] = txz - twy;       R[5] = tyz + twx;       R[8] = 1 - (txx + tyy);
}

FASCIA_HD void quat_mul(const double* a, const double* b, double* c) {
  c[0] = a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3];
  c[1] = a[0] * b[1] + b[0] * a[1] + (a[2] * b[3] - a[3] * b[2]);
  c[2] = a[0] * b[2] + b[0] * a[2] + (a[3] * b[1] - a[1] * b[3]);
  c[3] = a[0] * b[3] + b[0] * a[3] + (a[1] * b[2] - a[2] * b[1]);
}

FASCIA_HD void quat_normalize(double* q) {
  const double n = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (n > 0.0)
    for (int k = 0; k < 4; ++k) q[k] /= n;
}

/// math/rotation.cpp quat_from_rotation_vector.
FASCIA_HD void quat_from_rotation_vector(const double* theta, double* q) {
  const double angle = sqrt(theta[0] * theta[0] + theta[1] * theta[1] + theta[2] * theta[2]);
  const double half = 0.5 * angle;
  const double s = angle < 1e-8 ? 0.5 - angle * angle / 48.0 : sin(half) / angle;
  q[0] = cos(half);
  q[1] = s * theta[0];
  q[2] = s * theta[1];
  q[3] = s * theta[2];
}

/// math/rotation.cpp rotation_vector_from_quat.
FASCIA_HD void rotation_vector_from_quat(const double* q_in, double* theta) {
  double q[4] = {q_in[0], q_in[1], q_in[2], q_in[3]};
  quat_normalize(q);
  if (q[0] < 0.0)
    for (int k = 0; k < 4; ++k) q[k] = -q[k];
  const double s = sqrt(q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (s < 1e-12) {
    for (int k = 0; k < 3; ++k) theta[k] = 2.0 * q[1 + k] / q[0];
    return;
  }
  const double f = 2.0 * atan2(s, q[0]) / s;
  for (int k = 0; k < 3; ++k) theta[k] = f * q[1 + k];
}

/// q <- normalize(exp(dtheta) q) (math/rotation.cpp apply_rotation_increment).
FASCIA_HD void apply_rotation_increment(double* q, const double* dtheta) {
  double e[4], out[4];
  quat_from_rotation_vector(dtheta, e);
  quat_mul(e, q, out);
  quat_normalize(out);
  for (int k = 0; k < 4; ++k) q[k] = out[k];
}

// ---------------------------------------------------------------- (a) per frame

/// R, Rrest, C = R Rrest^T and D = C - I of frame i (FrameRotations::update).
FASCIA_HD void frame_rotations(int i, const double* quat, const double* rest_quat, double* R, double* Rrest,
                               double* C, double* D) {
  const double* q = quat + 4 * i;
  const double* q0 = rest_quat + 4 * i;
  quat_to_matrix(q, R + 9 * i);
  quat_to_matrix(q0, Rrest + 9 * i);
  mat_mul_bt(R + 9 * i, Rrest + 9 * i, C + 9 * i);
  const double q0c[4] = {q0[0], -q0[1], -q0[2], -q0[3]};
  double rel[4];
  quat_mul(q, q0c, rel);
  quat_normalize(rel);
  double V[9], VV[9];
  skew(rel + 1, V);
  mat_mul(V, V, VV);
  for (int k = 0; k < 9; ++k) D[9 * i + k] = 2.0 * rel[0] * V[k] + 2.0 * VV[k];
}

/// The lever arm a = C_i Rrest_i l-bar of entry e.
FASCIA_HD void lever_arm(const TableView& t, const FrameView& f, int e, double* a) {
  kernel::entry_lever(point_tables(t), frame_states(f), e, a);
}

// ---------------------------------------------------------------- (b) per integration point

/// Pass 1 of the gradient at point s: F, S, P (stored 9 per point), v W, and the per-entry
/// partial forces v B^T vec(P) (6 per entry, written at `partial + 6 e`).
FASCIA_HD void point_stress_and_forces(const TableView& t, const FrameView& f, int s, double* F_out, double* S_out,
                                       double* P_out, double* energy_out, double* partial) {
  double H[9], F[9], E[9], S[9], P[9], W;
  kernel::point_displacement_gradient(point_tables(t), frame_states(f), s, H);
  kernel::stvk_point(H, t.lambda[s], t.mu[s], F, E, S, P, &W);
  const double v = t.volume[s];
  for (int k = 0; k < 9; ++k) {
    F_out[9 * s + k] = F[k];
    S_out[9 * s + k] = S[k];
    P_out[9 * s + k] = P[k];
  }
  energy_out[s] = v * W;
  for (int e = t.point_offset[s]; e < t.point_offset[s + 1]; ++e) {
    double a[3];
    lever_arm(t, f, e, a);
    kernel::entry_force(a, t.gradient + 3 * e, t.weight[e], f.C + 9 * t.entry_frame[e], P, v, partial + 6 * e);
  }
}

/// dq of frame i from x, zero on prescribed DOF when `mask` is given.
FASCIA_HD void frame_dq(const double* x, const unsigned char* mask, int i, double* dq) {
  for (int k = 0; k < 6; ++k) dq[k] = (mask && mask[6 * i + k]) ? 0.0 : x[6 * i + k];
}

/// Pass 1 of y = K x at point s (apply_elastic_hessian): dF = sum_k B_k x_k, dP = v A dF, partials
/// B^T dP (+ v G dtheta with the geometric term), 6 per entry.
FASCIA_HD void point_hessian_partials(const TableView& t, const FrameView& f, int s, const double* F,
                                      const double* S, const double* P, bool geometric, const double* x,
                                      const unsigned char* mask, double* partial) {
  double dF[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
  for (int e = t.point_offset[s]; e < t.point_offset[s + 1]; ++e) {
    const int i = t.entry_frame[e];
    double dq[6], a[3];
    frame_dq(x, mask, i, dq);
    lever_arm(t, f, e, a);
    kernel::add_entry_variation(a, t.gradient + 3 * e, t.weight[e], f.C + 9 * i, dq, dF);
  }
  double dP[9];
  const double v = t.volume[s];
  kernel::stvk_tangent_apply(F + 9 * s, S + 9 * s, t.lambda[s], t.mu[s], geometric, dF, dP);
  for (int k = 0; k < 9; ++k) dP[k] *= v;
  for (int e = t.point_offset[s]; e < t.point_offset[s + 1]; ++e) {
    const int i = t.entry_frame[e];
    double a[3];
    lever_arm(t, f, e, a);
    double* out = partial + 6 * e;
    kernel::entry_force(a, t.gradient + 3 * e, t.weight[e], f.C + 9 * i, dP, 1.0, out);
    if (geometric) {
      double G[9], dq[6], Gx[3];
      kernel::entry_geometric_block(a, t.gradient + 3 * e, t.weight[e], f.C + 9 * i, P + 9 * s, G);
      frame_dq(x, mask, i, dq);
      mat_vec(G, dq + 3, Gx);
      for (int k = 0; k < 3; ++k) out[3 + k] += v * Gx[k];
    }
  }
}

/// Pass 1 of the diagonal blocks at point s (add_elastic_hessian_diagonal): per entry the 6x6
/// block v B^T A B (+ v G in the rotation block), 36 per entry, column-major.
FASCIA_HD void point_diagonal_partials(const TableView& t, const FrameView& f, int s, const double* F,
                                       const double* S, const double* P, bool geometric, double* partial) {
  const double v = t.volume[s];
  for (int e = t.point_offset[s]; e < t.point_offset[s + 1]; ++e) {
    const int i = t.entry_frame[e];
    const double* C = f.C + 9 * i;
    const double* g = t.gradient + 3 * e;
    const double w = t.weight[e];
    double a[3];
    lever_arm(t, f, e, a);
    double* block = partial + 36 * e;
    for (int col = 0; col < 6; ++col) {
      double dF[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
      double unit[6] = {0, 0, 0, 0, 0, 0};
      unit[col] = 1.0;
      kernel::add_entry_variation(a, g, w, C, unit, dF);
      double dP[9];
      kernel::stvk_tangent_apply(F + 9 * s, S + 9 * s, t.lambda[s], t.mu[s], geometric, dF, dP);
      kernel::entry_force(a, g, w, C, dP, v, block + 6 * col);
    }
    if (geometric) {
      double G[9];
      kernel::entry_geometric_block(a, g, w, C, P + 9 * s, G);
      for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) block[6 * (3 + c) + 3 + r] += v * G[3 * c + r];
    }
  }
}

// ---------------------------------------------------------------- (c) per frame reductions

/// out[0..width) = sum over frame i's entries (ascending entry order) of partial[width e ..].
FASCIA_HD void reduce_frame(const TableView& t, int i, const double* partial, int width, double* out) {
  for (int k = 0; k < width; ++k) out[k] = 0.0;
  for (int j = t.slot_offset[i]; j < t.slot_offset[i + 1]; ++j) {
    const double* p = partial + static_cast<long long>(width) * t.slots[j];
    for (int k = 0; k < width; ++k) out[k] += p[k];
  }
}

/// Gradient of the external loads of frame i (forces/external_loads.cpp: gravity with the
/// frame's first moment, frame forces), added to grad[6]; returns the frame's potential.
FASCIA_HD double external_frame_gradient(const TableView& t, const FrameView& f, int i, double* grad) {
  const double* g = t.gravity;
  const double m = t.mass[i];
  double b[3], b_rest[3], tg[3];
  mat_vec(f.R + 9 * i, t.first_moment + 3 * i, b);
  mat_vec(f.Rrest + 9 * i, t.first_moment + 3 * i, b_rest);
  cross(b, g, tg);
  const double* u = f.u + 3 * i;
  const double* ff = t.frame_force + 3 * i;
  double energy = 0.0;
  for (int k = 0; k < 3; ++k) {
    grad[k] -= m * g[k] + ff[k];
    grad[3 + k] -= tg[k];
    energy -= g[k] * (m * u[k] + b[k] - b_rest[k]) + ff[k] * u[k];
  }
  return energy;
}

/// Rotational block of the gravity's load stiffness of frame i (Symmetric mode): 9 doubles.
FASCIA_HD void external_frame_stiffness(const TableView& t, const FrameView& f, int i, double* h) {
  const double* g = t.gravity;
  double b[3];
  mat_vec(f.R + 9 * i, t.first_moment + 3 * i, b);
  const double fb = g[0] * b[0] + g[1] * b[1] + g[2] * b[2];
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) h[3 * c + r] = -0.5 * (b[r] * g[c] + g[r] * b[c]);
  h[0] += fb; h[4] += fb; h[8] += fb;
}

/// Lumped 6x6 mass block of frame i (forces/mass.cpp lumped_mass), column-major.
FASCIA_HD void lumped_mass_block(const TableView& t, const FrameView& f, int i, double* M) {
  const double* R = f.R + 9 * i;
  double b[3], B[9], RJ[9], RJR[9];
  mat_vec(R, t.first_moment + 3 * i, b);
  skew(b, B);
  mat_mul(R, t.inertia + 9 * i, RJ);
  mat_mul_bt(RJ, R, RJR);
  for (int k = 0; k < 36; ++k) M[k] = 0.0;
  for (int d = 0; d < 3; ++d) M[6 * d + d] = t.mass[i];
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) {
      M[6 * (3 + c) + r] = -B[3 * c + r];          // top right: -[b]x
      M[6 * c + 3 + r] = B[3 * c + r];             // bottom left: [b]x
      M[6 * (3 + c) + 3 + r] = RJR[3 * c + r];     // bottom right: R J R^T
    }
}

FASCIA_HD void block_apply(const double* M, const double* x, double* y) {  // y = M x, 6x6
  for (int r = 0; r < 6; ++r) {
    double s = 0.0;
    for (int c = 0; c < 6; ++c) s += M[6 * c + r] * x[c];
    y[r] = s;
  }
}

/// conjugate_gradient.cpp safe_block_inverse: the inverse of a symmetric 6x6 block by Cholesky
/// of its symmetric part; a block that is not positive definite (or `diagonal_only`) falls back
/// to the inverse of its diagonal (a non-positive diagonal entry to 1).
FASCIA_HD void safe_block_inverse(const double* A, bool diagonal_only, double* inv) {
  bool ok = !diagonal_only;
  double L[36];
  if (ok) {
    for (int c = 0; c < 6; ++c)
      for (int r = 0; r < 6; ++r) L[6 * c + r] = 0.5 * (A[6 * c + r] + A[6 * r + c]);
    for (int j = 0; j < 6 && ok; ++j) {
      double d = L[6 * j + j];
      for (int k = 0; k < j; ++k) d -= L[6 * k + j] * L[6 * k + j];
      if (!(d > 0.0)) {
        ok = false;
        break;
      }
      d = sqrt(d);
      L[6 * j + j] = d;
      for (int r = j + 1; r < 6; ++r) {
        double v = L[6 * j + r];
        for (int k = 0; k < j; ++k) v -= L[6 * k + r] * L[6 * k + j];
        L[6 * j + r] = v / d;
      }
    }
  }
  if (ok) {
    for (int c = 0; c < 6; ++c) {
      double y[6];
      for (int r = 0; r < 6; ++r) {  // L y = e_c
        double v = r == c ? 1.0 : 0.0;
        for (int k = 0; k < r; ++k) v -= L[6 * k + r] * y[k];
        y[r] = v / L[6 * r + r];
      }
      for (int r = 5; r >= 0; --r) {  // L^T x = y
        double v = y[r];
        for (int k = r + 1; k < 6; ++k) v -= L[6 * r + k] * inv[6 * c + k];
        inv[6 * c + r] = v / L[6 * r + r];
      }
    }
    return;
  }
  for (int k = 0; k < 36; ++k) inv[k] = 0.0;
  for (int k = 0; k < 6; ++k) inv[6 * k + k] = A[6 * k + k] > 0.0 ? 1.0 / A[6 * k + k] : 1.0;
}

// ---------------------------------------------------------------- (f) implicit Euler per frame

/// Velocities of the prescribed DOF of frame i (implicit_euler.cpp prescribed_velocities):
/// target_u (3 per frame) on prescribed translations, and for rotations the target quaternion
/// (4 per frame; all zero: keep the start orientation, i.e. zero angular velocity).
FASCIA_HD void prescribed_frame_velocity(const TableView& t, int i, const double* u0, const double* q0,
                                         const double* target_u, const double* target_q, double h, double* v) {
  const unsigned char* m = t.prescribed + 6 * i;
  for (int d = 0; d < 3; ++d)
    if (m[d]) v[6 * i + d] = (target_u[3 * i + d] - u0[3 * i + d]) / h;
  if (!(m[3] || m[4] || m[5])) return;
  const double* tq = target_q + 4 * i;
  double theta[3] = {0.0, 0.0, 0.0};
  if (tq[0] != 0.0 || tq[1] != 0.0 || tq[2] != 0.0 || tq[3] != 0.0) {
    const double* q = q0 + 4 * i;
    const double qc[4] = {q[0], -q[1], -q[2], -q[3]};
    double rel[4];
    quat_mul(tq, qc, rel);
    rotation_vector_from_quat(rel, theta);
  }
  for (int d = 0; d < 3; ++d)
    if (m[3 + d]) v[6 * i + 3 + d] = theta[d] / h;
}

/// q = q0 (+) h v for frame i (state.cpp apply_increment).
FASCIA_HD void advance_frame(int i, const double* u0, const double* q0, const double* v, double h, double* u,
                             double* q) {
  for (int d = 0; d < 3; ++d) u[3 * i + d] = u0[3 * i + d] + h * v[6 * i + d];
  for (int k = 0; k < 4; ++k) q[4 * i + k] = q0[4 * i + k];
  const double dtheta[3] = {h * v[6 * i + 3], h * v[6 * i + 4], h * v[6 * i + 5]};
  apply_rotation_increment(q + 4 * i, dtheta);
}

}  // namespace fascia::gpu

namespace fascia::gpu {

/// Rotation block (3x3) of the external load stiffness times dtheta; zero without the geometric term.
FASCIA_HD void external_stiffness_apply(const TableView& t, const FrameView& f, int i, bool geometric,
                                        const double* dq, double* y6) {
  for (int k = 0; k < 6; ++k) y6[k] = 0.0;
  if (!geometric) return;
  double h[9];
  external_frame_stiffness(t, f, i, h);
  mat_vec(h, dq + 3, y6 + 3);
}

/// y_i of the masked system (c_M M + c_K K) x (mechanical_system.cpp linear_system, matrix-free):
/// `Kx` is the reduced elastic product of frame i at the masked x, `M` the frame's mass block.
FASCIA_HD void system_frame(const TableView& t, const FrameView& f, int i, bool geometric, const double* x,
                            const double* Kx, const double* M, double c_mass, double c_stiffness, double* y) {
  double xf[6], ext[6], Mx[6];
  frame_dq(x, t.prescribed, i, xf);
  external_stiffness_apply(t, f, i, geometric, xf, ext);
  block_apply(M, xf, Mx);
  for (int k = 0; k < 6; ++k) {
    double v = c_stiffness * (Kx[k] + ext[k]);
    if (c_mass != 0.0) v += c_mass * Mx[k];
    y[6 * i + k] = t.prescribed[6 * i + k] ? x[6 * i + k] : v;
  }
}

/// The preconditioner block of frame i: inverse of the masked c_K (K_ii + K_ext,ii) + c_M M_i.
FASCIA_HD void preconditioner_frame(const TableView& t, const FrameView& f, int i, bool geometric,
                                    const double* K_diag, const double* M, double c_mass, double c_stiffness,
                                    bool diagonal_only, double* inv) {
  double A[36];
  for (int k = 0; k < 36; ++k) A[k] = c_stiffness * K_diag[k];
  if (geometric) {
    double h[9];
    external_frame_stiffness(t, f, i, h);
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) A[6 * (3 + c) + 3 + r] += c_stiffness * h[3 * c + r];
  }
  if (c_mass != 0.0)
    for (int k = 0; k < 36; ++k) A[k] += c_mass * M[k];
  const unsigned char* m = t.prescribed + 6 * i;
  for (int a = 0; a < 6; ++a)
    if (m[a]) {
      for (int k = 0; k < 6; ++k) {
        A[6 * k + a] = 0.0;
        A[6 * a + k] = 0.0;
      }
      A[6 * a + a] = 1.0;
    }
  safe_block_inverse(A, diagonal_only, inv);
}

/// Residual of the implicit Euler step at frame i (implicit_euler.cpp):
/// r = M (v - v0) + h grad + h alpha M v + h beta K v, zero on prescribed DOF.
/// `grad` and `Kv` are frame i's 6 values (elastic reduced plus external).
FASCIA_HD void residual_frame(const TableView& t, int i, const double* v, const double* v0, const double* grad,
                              const double* Kv, const double* M, double h, double alpha, double beta, double* r) {
  double dv[6], Mdv[6], Mv[6];
  for (int k = 0; k < 6; ++k) dv[k] = v[6 * i + k] - v0[6 * i + k];
  block_apply(M, dv, Mdv);
  block_apply(M, v + 6 * i, Mv);
  for (int k = 0; k < 6; ++k) {
    double value = Mdv[k] + h * grad[k];
    if (alpha != 0.0) value += h * alpha * Mv[k];
    if (beta != 0.0) value += h * beta * Kv[k];
    r[6 * i + k] = t.prescribed[6 * i + k] ? 0.0 : value;
  }
}

}  // namespace fascia::gpu
