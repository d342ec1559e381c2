#pragma once
/// @file
/// Stabilisation of the gauge modes of frame models (SPEC section 6b, item 1).
///
/// Turning the frames of one grid layer about its normal moves no material point, so the
/// stiffness at rest is singular; under load these modes can even turn slightly unstable
/// (negative curvature of the order of the prestress), and Newton drifts along them. This term
/// ties the frames' rotations to the local rotation of the material: at each integration point,
/// the blend of its frames' rotations \f$\bar C_s = \sum_i w_{is} C_i\f$ (\f$C_i = R_i \bar R_i^T\f$)
/// is compared with the material rotation through \f$m_s = \mathrm{vee}(\bar C_s^T F_s) =
/// \mathrm{axial}(\bar C_s^T F_s - F_s^T \bar C_s)\f$, which vanishes when \f$\bar C_s\f$ is the rotation
/// of the polar decomposition of \f$F_s\f$ (to first order in the stretch):
/// \f[ U_{stab} = \tfrac12 \sum_s \kappa\, \mu\, v_s\, |m_s|^2 , \f]
/// \f$\mu\f$ the shear modulus of the body's law at rest and \f$\kappa\f$ a small relative factor
/// (default 1e-7; scene key `gauge_stabilization`). A gauge mode changes \f$\bar C_s\f$ but not \f$F_s\f$, so it is penalised. Rigid
/// motions, uniform stretches with frames that follow the material, and any linear field of
/// rotations (bending: weights reproduce linear fields, so the blend equals the material
/// rotation) give \f$m_s = 0\f$: the term does not stiffen the physics it should not touch.
/// (An earlier per-frame form, \f$\sum_i w_{is} |\mathrm{vee}(C_i^T F_s)|^2\f$, penalised the variation
/// of the rotation across a cell and stiffened a cantilever by 12 % at \f$\kappa = 10^{-4}\f$.)
///
/// Gradient: \f$\kappa \mu v_s J^T m_s\f$ with
/// \f$\delta m = \mathrm{vee}(\bar C^T \delta F) - \sum_i w_i (\mathrm{tr}(M_i) I - M_i)\, C_i^T \delta\theta_i\f$,
/// \f$M_i = C_i^T F\f$. Hessian: exact, \f$\kappa\mu v_s (J^T J + \sum_c m_c \nabla^2 m_c)\f$, the
/// second term from \f$\delta^2(\bar C^T F) = \delta^2 \bar C^T F + 2\,\delta \bar C^T \delta F + \bar C^T \delta^2 F\f$.

#include <vector>

#include "fascia/forces/frame_elasticity.hpp"

namespace fascia {

/// Default relative stabilisation factor \f$\kappa\f$. Measured on the figure 6-7 cantilever
/// (25 x 5 x 5 trilinear frames, steel): the tip deflection moves by 1.8e-3 (relative) at
/// \kappa = 1e-6, 1.6e-4 at 1e-7 and 1.6e-5 at 1e-8, and Newton stalls along the gauge modes at
/// 1e-9; 1e-7 keeps a factor 100 of margin on both sides.
inline constexpr double kDefaultGaugeStabilization = 1e-7;

/// \f$\kappa\mu\f$ of a body (0: no stabilisation): \f$\mu\f$ the largest shear entry of its law's
/// tangent at rest (a rod's uniaxial law may drop the shear in its section's plane).
double stabilization_stiffness(const Body& body);

/// Energy, gradient and Hessian of the stabilisation of one integration point over its n
/// neighbours (local DOF 6 k .. 6 k + 5 for neighbour k), with the work arrays of the
/// computation: reused from point to point, they allocate only when a point has more
/// neighbours than any before.
struct LocalStabilization {
  double energy = 0.0;
  VecX gradient;
  MatX hessian;
  Eigen::Matrix<double, 9, Eigen::Dynamic> B;
  Eigen::Matrix<double, 3, Eigen::Dynamic> J, X;
  std::vector<Mat3> Y;
};

/// The stabilisation of point s of table t (stiffness from stabilization_stiffness). With
/// `apply_x` (local DOF values), adds H x to `apply_y` instead of forming H.
void local_stabilization(const IntegrationTable& t, int s, const FrameRotations& r, double stiffness,
                         GeometricStiffness mode, bool want_hessian, LocalStabilization& out,
                         const VecX* apply_x = nullptr, VecX* apply_y = nullptr);

/// The summed stabilisation of a run of points with the same frames (run_stabilization).
struct RunStabilizationSum {
  double energy = 0.0;
  VecX gradient;
  MatX hessian;
  MatX gauss_newton;  ///< work: the stacked \f$\sqrt{c_s} J_s\f$ of up to kStackedPoints points
};

/// Points whose Gauss-Newton factors are stacked before one product (run_stabilization).
inline constexpr int kStackedPoints = 32;

/// The summed stabilisation of points [begin, end) of t, consecutive and with the same frames
/// (a cell's points, or a simplex's with linear weights): the same as local_stabilization summed
/// over them, with the Gauss-Newton parts \f$\sum_s c_s J_s^T J_s\f$ formed as \f$G^T G\f$ of the
/// stacked \f$\sqrt{c_s} J_s\f$ (one product for 32 points instead of 32 small ones) and the other
/// Hessian terms added into the sum directly (no 6n x 6n matrix a point).
void run_stabilization(const IntegrationTable& t, int begin, int end, const FrameRotations& r, double stiffness,
                       GeometricStiffness mode, bool want_hessian, LocalStabilization& work, RunStabilizationSum& sum);

/// Adds the stabilisation's energy, gradient and Hessian of `body` (kAllBodies: every body) per
/// the request (the Hessian through the stencil table of the body's integration points).
void evaluate_gauge_stabilization(const Model& model, const State& state, const FrameRotations& rotations,
                                  const PotentialRequest& request, int body = kAllBodies);
/// The same with the caller's work storage (forces/force_scratch.hpp): no allocation once warm.
void evaluate_gauge_stabilization(const Model& model, const State& state, const FrameRotations& rotations,
                                  const PotentialRequest& request, int body, ForceScratch& scratch);

/// y += H_stab x (matrix-free), and the diagonal blocks of H_stab, of `body` or every body.
void apply_gauge_stabilization_hessian(const Model& model, const State& state, const FrameRotations& rotations,
                                       GeometricStiffness mode, const VecX& x, VecX& y, int body = kAllBodies);
void add_gauge_stabilization_diagonal(const Model& model, const State& state, const FrameRotations& rotations,
                                      GeometricStiffness mode, std::vector<Mat6>& blocks, int body = kAllBodies);

}  // namespace fascia
