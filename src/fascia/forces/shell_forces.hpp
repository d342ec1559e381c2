#pragma once
/// @file
/// Energy, gradient and Hessian of the model's shell bodies, summed over their triangles onto all
/// six DOF of the node frames (the internal terms of solve/mechanical_system.cpp).
///
/// GeometricStiffness::Symmetric gives the exact Hessian in exponential-map coordinates
/// (shell_element.hpp); Full adds \f$-\tfrac12 [\partial U/\partial\theta_a]_\times\f$ to each node's
/// rotation block (the derivative of the gradient under left increments, as
/// forces/frame_elasticity.hpp); Off drops the \f$\sum_k (K d)_k H_k\f$ term (\f$J^T K J\f$ only).

#include <vector>

#include "fascia/assembly/potential.hpp"
#include "fascia/forces/force_scratch.hpp"
#include "fascia/model/model.hpp"
#include "fascia/model/state.hpp"

namespace fascia {

/// Adds the shell terms to the request. A triangle collapsed to a line gives an infinite energy
/// and NaN derivatives (the solvers then back off or report the divergence).
/// `body`: a shell body's index, or kAllBodies; the Hessian goes through the body's element stencils.
void evaluate_shell_elasticity(const Model& model, const State& state, const PotentialRequest& request,
                               int body = kAllBodies);
/// The same with the caller's work storage (forces/force_scratch.hpp), as are the two below.
void evaluate_shell_elasticity(const Model& model, const State& state, const PotentialRequest& request, int body,
                               ForceScratch& scratch);

/// \f$y \mathrel{+}= K_{shell}\, x\f$ element by element.
void apply_shell_hessian(const Model& model, const State& state, GeometricStiffness mode, const VecX& x, VecX& y,
                         int body = kAllBodies);
void apply_shell_hessian(const Model& model, const State& state, GeometricStiffness mode, const VecX& x, VecX& y,
                         int body, ForceScratch& scratch);

/// Adds the shell part of the 6 x 6 diagonal blocks.
void add_shell_hessian_diagonal(const Model& model, const State& state, GeometricStiffness mode,
                                std::vector<Mat6>& blocks, int body = kAllBodies);
void add_shell_hessian_diagonal(const Model& model, const State& state, GeometricStiffness mode,
                                std::vector<Mat6>& blocks, int body, ForceScratch& scratch);

/// The stencils of a shell body: the three node frames of each triangle.
StencilTable shell_element_stencils(const ShellBody& shell);

/// Elastic energy of one shell body.
double shell_body_energy(const Model& model, int body, const State& state);

}  // namespace fascia
