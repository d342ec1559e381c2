#pragma once
/// @file
/// Stabilisation of the gauge modes of frame models (SPEC section 6b, item 1).
///
/// Turning the frames of one grid layer about its normal moves no material point, so the
/// stiffness at rest is singular; under load these modes can even turn slightly unstable
/// (negative curvature of order the prestress), and Newton drifts along them. This term ties
/// each frame's rotation to the local rotation of the material at the points it influences:
/// with \f$M = C_i^T F_s\f$ (\f$C_i = R_i \bar R_i^T\f$) and \f$v = \mathrm{vee}(M) = \mathrm{axial}(M - M^T)\f$,
/// which vanishes when \f$C_i\f$ is the rotation of the polar decomposition of \f$F_s\f$,
/// \f[ U_{stab} = \tfrac12 \sum_s \sum_{i \in N(s)} \kappa\, \mu\, v_s\, w_{is}\, |v_{is}|^2 , \f]
/// \f$\mu\f$ the shear modulus of the body's law at rest and \f$\kappa\f$ a small relative factor
/// (default 1e-6). It is zero for rigid motions and for uniform stretches with frames that follow
/// the material, so the patch tests are untouched; elsewhere it changes the energy by a
/// fraction of order \f$\kappa\f$.
///
/// Gradient: \f$\kappa \mu v_s w_{is} J^T v\f$ with \f$\delta v = \mathrm{vee}(C_i^T \delta F) - (\mathrm{tr}(M) I - M)\, C_i^T \delta\theta_i\f$.
/// Hessian: exact, \f$\kappa\mu v_s w_{is}(J^T J + \sum_m v_m \nabla^2 v_m)\f$, the second term from
/// \f$\delta^2 (C_i^T F) = \delta^2 C_i^T F + 2\,\delta C_i^T \delta F + C_i^T \delta^2 F\f$.

#include <vector>

#include "fascia/forces/frame_elasticity.hpp"

namespace fascia {

/// Default relative stabilisation factor \f$\kappa\f$.
inline constexpr double kDefaultGaugeStabilization = 1e-6;

/// Adds the stabilisation's energy, gradient and Hessian per the request (hessian needs pattern).
void evaluate_gauge_stabilization(const Model& model, const State& state, const FrameRotations& rotations,
                                  const ElasticRequest& request);

/// y += H_stab x (matrix-free), and the diagonal blocks of H_stab.
void apply_gauge_stabilization_hessian(const Model& model, const State& state, const FrameRotations& rotations,
                                       GeometricStiffness mode, const VecX& x, VecX& y);
void add_gauge_stabilization_diagonal(const Model& model, const State& state, const FrameRotations& rotations,
                                      GeometricStiffness mode, std::vector<Mat6>& blocks);

}  // namespace fascia
