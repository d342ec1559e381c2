#pragma once
/// @file
/// The penalty tie of a tissue to the organs it touches (TissueCoupling::Penalty).
///
/// The interface is where an organ's surface meets the tissue's region: every surface cell of an
/// earlier body whose vertices all lie in the region (within a tolerance). Each cell is split
/// into triangles and each triangle gets a collapsed Gauss rule; each quadrature point q is
/// skinned twice, by the tissue (\f$p_t(q)\f$) and by the organ (\f$p_o(q)\f$). The potential
/// (potentials/interface_penalty_potential.cpp) is
/// \f$\Pi = \tfrac12 \sum_q \beta_q A_q |p_t(q) - p_o(q)|^2\f$ with
/// \f$\beta = \kappa M / r\f$: M the smaller P-wave modulus \f$\lambda + 2\mu\f$ of the two
/// materials at rest and r the tissue's frame radius.
///
/// Unlike shared frames, the tissue then follows the organ's own surface field (its element
/// shape functions, its frames' skinning) wherever the two meet, up to a gap of order
/// traction / beta: the tie adds a compliance r / (kappa M) per unit area, which vanishes as the
/// tissue is refined (r -> 0) at a fixed kappa. A penalty is not exact on a patch test: the
/// error is that compliance (docs/validation.md, "Coupling").

#include "fascia/geometry/sampling_domain.hpp"
#include "fascia/model/model.hpp"

namespace fascia {

struct InterfaceOptions {
  double penalty_factor = 1000.0;  ///< kappa
  double length = 1.0;             ///< r (m): the tissue's frame radius
  double tolerance = 1e-6;         ///< how far off the region a surface vertex may lie (m)
  int rule = 4;                    ///< Gauss points per triangle side (rule^2 per triangle)
};

/// Appends the interface of tissue body `tissue` (filling `domain`) with every body before it to
/// model.interfaces (nothing when no organ surface meets the region).
void add_tissue_interface(Model& model, int tissue, const SamplingDomain& domain, const InterfaceOptions& options);

}  // namespace fascia
