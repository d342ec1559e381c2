#pragma once
/// @file
/// Elastic energy, internal forces and tangent stiffness of the frame-based bodies
/// (SPEC sections 3-4).
///
/// Energy \f$U = \sum_s v_s W(E_s)\f$ with \f$E_s = \tfrac12 (F_s^T F_s - I)\f$. With the first
/// Piola-Kirchhoff stress \f$P = F S\f$, \f$\delta U = \sum_s v_s P_s : \delta F_s\f$, so the gradient
/// on frame i is \f$\partial U/\partial q_i = \sum_s v_s B_{is}^T \mathrm{vec}(P_s)\f$, i.e.
/// \f$(P g,\; a \times P g + w \sum_j c_j \times p_j)\f$; the internal force (eq. 17) is its negative.
///
/// The Hessian is \f$\sum_s v_s [B_{is}^T \mathbb{A}_s B_{js} + \delta_{ij} G_{is}]\f$ with
/// \f$\mathbb{A} = L(F)^T \mathbb{C} L(F) + S \otimes I\f$ (\f$L\f$ maps vec(dF) to the Voigt strain
/// variation, eq. 15; the \f$S \otimes I\f$ term is \f$S : \mathrm{sym}(\delta F^T \Delta F)\f$) and the
/// rotational part \f$G_{is} = \mathrm{sym}(T) - \mathrm{tr}(T) I\f$, \f$T = (a g^T + w C) P^T\f$, from
/// \f$\partial^2 R / \partial\theta_a \partial\theta_b = \mathrm{sym}([e_a]_\times [e_b]_\times) R\f$.
/// GeometricStiffness::Off keeps only \f$L^T \mathbb{C} L\f$ (the paper's \f$K\f$); Full adds
/// \f$-\tfrac12 [\partial U/\partial\theta_i]_\times\f$ to each frame's rotation block (the exact
/// derivative of the gradient under left increments); Symmetric is the exact Hessian.

#include <vector>

#include "fascia/assembly/potential.hpp"
#include "fascia/forces/force_scratch.hpp"
#include "fascia/forces/frame_kinematics.hpp"
#include "fascia/material/green_strain.hpp"
#include "fascia/model/model.hpp"

namespace fascia {

struct State;

/// Strain and stress at one integration point.
struct PointStress {
  Mat3 F = Mat3::Identity();
  Mat3 E = Mat3::Zero();  ///< Green-Lagrange strain
  Mat3 S = Mat3::Zero();  ///< second Piola-Kirchhoff stress
  double energy_density = 0.0;
};

/// Per-point stresses of every body (one vector per body), e.g. for output.
std::vector<std::vector<PointStress>> evaluate_point_stresses(const Model& model, const State& state,
                                                             const FrameRotations& rotations);

/// The elastic energy of the points of `body` (kAllBodies: of every frame body), with the
/// condensed Poisson modes of its strain cells, per the request; the Hessian goes through the
/// stencil tables of the body's integration points and strain cells.
void evaluate_elasticity(const Model& model, const State& state, const FrameRotations& rotations,
                         const PotentialRequest& request, int body = kAllBodies);
/// The same with the caller's work storage (forces/force_scratch.hpp): no allocation once warm.
void evaluate_elasticity(const Model& model, const State& state, const FrameRotations& rotations,
                         const PotentialRequest& request, int body, ForceScratch& scratch);

}  // namespace fascia

namespace fascia {

/// \f$y \mathrel{+}= K x\f$ without assembling K (SPEC figure 14's scheme on the CPU: per point,
/// \f$\delta F = \sum_k B_k x_k\f$, \f$\delta P = \mathbb{A}\,\delta F\f$, then \f$y_k \mathrel{+}= v B_k^T \delta P + v G_k x_k\f$).
/// Mode Full is not allowed here (matrix-free solvers are CG, which needs symmetry).
void apply_elastic_hessian(const Model& model, const State& state, const FrameRotations& rotations,
                           GeometricStiffness mode, const VecX& x, VecX& y, int body = kAllBodies);

/// The 6x6 diagonal blocks of the elastic Hessian (block-Jacobi preconditioning), added to `blocks`.
void add_elastic_hessian_diagonal(const Model& model, const State& state, const FrameRotations& rotations,
                                  GeometricStiffness mode, std::vector<Mat6>& blocks, int body = kAllBodies);

}  // namespace fascia
