#pragma once
/// @file
/// The Green-Lagrange strain and its variation with the deformation gradient, shared by the frame
/// elasticity, the Poisson modes, the FEM StVK element and the output.

#include "fascia/math/types.hpp"

namespace fascia {

/// Green-Lagrange strain \f$E = \tfrac12 (H + H^T + H^T H)\f$ from the displacement gradient.
Mat3 green_strain(const Mat3& H);

/// L(F): vec(dF) -> Voigt strain variation (engineering shears), so that dE = sym(F^T dF).
Mat69 strain_variation_map(const Mat3& F);

}  // namespace fascia
