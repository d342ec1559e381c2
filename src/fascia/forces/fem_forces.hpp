#pragma once
/// @file
/// Energy, gradient and Hessian of the model's FEM bodies, summed over their elements onto the
/// translation DOF of the node frames (the internal terms of solve/mechanical_system.cpp).
///
/// GeometricStiffness::Off asks for the material part only (corotational: SOFA's
/// \f$R K_e R^T\f$; StVK: no stress term); Symmetric and Full both give the exact Hessian (FEM
/// nodes have no rotation DOF, so it is symmetric).

#include <vector>

#include "fascia/assembly/potential.hpp"
#include "fascia/forces/force_scratch.hpp"
#include "fascia/model/model.hpp"
#include "fascia/model/state.hpp"

namespace fascia {

/// The stencils of an FEM body: the node frames of each element, in the element's node order.
StencilTable fem_element_stencils(const FemBody& fem);

/// Adds the FEM terms of `body` (kAllBodies: every FEM body) to the request (energy, gradient,
/// its magnitude, Hessian blocks through the body's element stencils). An element inverted so
/// far that its rotation is undefined gives an infinite energy (a line search backs off) and NaN
/// derivatives (the solvers then cut the step or report the divergence).
void evaluate_fem_elasticity(const Model& model, const State& state, const PotentialRequest& request,
                             int body = kAllBodies);
/// The same with the caller's work storage (forces/force_scratch.hpp): no allocation once warm.
void evaluate_fem_elasticity(const Model& model, const State& state, const PotentialRequest& request, int body,
                             ForceScratch& scratch);

/// \f$y \mathrel{+}= K_{FEM}\, x\f$ element by element.
void apply_fem_hessian(const Model& model, const State& state, GeometricStiffness mode, const VecX& x, VecX& y,
                       int body = kAllBodies);

/// Adds the FEM part of the 6 x 6 diagonal blocks.
void add_fem_hessian_diagonal(const Model& model, const State& state, GeometricStiffness mode,
                              std::vector<Mat6>& blocks, int body = kAllBodies);

/// Marks the three rotation DOF of every locked FEM node frame (Model::rotation_locked).
void lock_fem_rotations(const Model& model, std::vector<char>& prescribed);

/// Elastic energy of one FEM body at a state, and the element stresses for output: per element,
/// the Green strain and second Piola-Kirchhoff stress at its centre (corotational: the rotated
/// linear strain \f$S - I\f$ and \f$\mathbb{C}_0 (S - I)\f$).
struct FemElementStress {
  Vec3 centre = Vec3::Zero();  ///< deformed centre
  Mat3 F = Mat3::Identity();
  Mat3 strain = Mat3::Zero();
  Mat3 stress = Mat3::Zero();
};
std::vector<FemElementStress> fem_element_stresses(const Model& model, int body, const State& state);

}  // namespace fascia
