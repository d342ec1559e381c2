#pragma once
/// @file
/// Corotational linear elements (tetrahedra and hexahedra), as SOFA's TetrahedronFEMForceField
/// and HexahedronFEMForceField, written as an energy so that forces are its exact gradient.
///
/// With R the rotation of the polar decomposition \f$F_c = R S\f$ of the deformation gradient at the
/// element centre (\f$F_c = I + \sum_a u_a c_a^T\f$, \f$c_a = \nabla N_a\f$ there) and node offsets
/// from the element's centroid, \f$d_a = R^T (x_a - x_c) - (X_a - X_c)\f$:
/// \f[ \Psi = \tfrac12\, d^T K_e\, d, \f]
/// \f$K_e\f$ the element's linear stiffness. For a tetrahedron F is constant, \f$R^T F = S\f$ and
/// \f$\Psi = V [\mu |S - I|^2 + \tfrac\lambda2 \mathrm{tr}(S - I)^2]\f$ with gradient \f$V P c_a\f$,
/// \f$P = 2\mu (F - R) + \lambda\,\mathrm{tr}(S - I) R\f$ (the dR term vanishes for the polar R).
///
/// Gradient. With \f$f = K_e d\f$, \f$y_a = R^T (x_a - x_c)\f$, \f$dR = R [\omega]_\times\f$ and
/// \f$\omega = M^{-1} \sum_b [c_b]_\times R^T dx_b\f$, \f$M = \mathrm{tr}(S) I - S\f$
/// (math/polar_decomposition.hpp): \f$d(d_a) = R^T dx_a + [y_a]_\times \omega\f$, so
/// \f$d\Psi = \sum_a f_a \cdot R^T dx_a + \omega \cdot m\f$, \f$m = \sum_a f_a \times y_a\f$, and
/// \f[ \partial\Psi/\partial x_b = R\,(f_b + z \times c_b), \qquad z = M^{-1} m. \f]
/// SOFA applies \f$R f_b\f$ alone: the \f$z \times c_b\f$ term (zero at rest, small for small strain)
/// is what makes the force the gradient of an energy, which the line search on the energy needs.
///
/// Hessian (exact): with \f$\Omega = \partial\omega/\partial x\f$, \f$D = \partial d/\partial x =
/// \mathrm{diag}(R^T) + Y \Omega\f$ (\f$Y\f$ stacks \f$[y_a]_\times\f$),
/// \f$dm = -\sum_a [y_a]_\times K_e D\,dx + \sum_a [f_a]_\times D_a dx\f$,
/// \f$dM z = \sum_b (z (R c_b)^T - (c_b \cdot z) R^T) dx_b - [S z]_\times \Omega dx\f$ and
/// \f$dz = M^{-1}(dm - dM z) = Z dx\f$:
/// \f[ \partial^2\Psi/\partial x_b \partial x = R\,\big((K_e D)_b - [h_b]_\times \Omega - [c_b]_\times Z\big),
///     \quad h_b = f_b + z \times c_b. \f]
/// Without `geometric` the Hessian is SOFA's \f$\mathrm{diag}(R) K_e \mathrm{diag}(R^T)\f$.
///
/// A linear tetrahedron of an isotropic law (FemElementData::isotropic_tetrahedron) takes a closed
/// form of energy, gradient and both Hessians in \f$\sigma\f$, R and M (corotational_element.cpp),
/// equal to the above to round-off (tests) and several times cheaper.

#include "fascia/fem/element_evaluation.hpp"

namespace fascia {

/// `rest` and `u`: the element's node rest positions and displacements.
ElementEvaluation corotational_element(const FemElementData& data, const Vec3* rest, const Vec3* u,
                                       const ElementRequest& request);

}  // namespace fascia
