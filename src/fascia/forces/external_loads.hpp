#pragma once
/// @file
/// Gravity, point forces and frame forces as potentials (SPEC section 5), scaled by a load factor.
///
/// A constant force \f$f\f$ on a skinned point has potential \f$V = -f \cdot (p - \bar p)\f$ with
/// \f$p = \sum_i w_i (x_i + R_i \bar l_i)\f$: gradient \f$(-w_i f,\; -w_i\, a_i \times f)\f$ and a
/// rotational Hessian \f$-w_i(\mathrm{sym}(a_i f^T) - (f \cdot a_i) I)\f$ (the load stiffness that
/// Newton needs under large rotations). Gravity sums this over the integration points, which
/// reduces to per-frame totals: mass \f$m_i = \sum_s m_s w_{is}\f$ and first moment
/// \f$c_i = \sum_s m_s w_{is} \bar l_{is}\f$.

#include "fascia/forces/frame_kinematics.hpp"
#include "fascia/model/model.hpp"
#include "fascia/assembly/block_sparse_matrix.hpp"

namespace fascia {

struct State;

struct ExternalRequest {
  double load_factor = 1.0;
  double* energy = nullptr;              ///< += V (zero at rest)
  VecX* gradient = nullptr;              ///< += dV/dq
  BlockSparseMatrix* hessian = nullptr;  ///< += d2V/dq2 (rotation blocks only)
  GeometricStiffness geometric = GeometricStiffness::Symmetric;
};

/// Gravity, point forces and frame forces of the model.
void evaluate_external_loads(const Model& model, const State& state, const FrameRotations& rotations,
                             const ExternalRequest& request);

/// Gravitational potential energy relative to rest, \f$-\sum_s m_s\, g \cdot (p_s - \bar p_s)\f$.
double gravity_energy(const Model& model, const State& state, const FrameRotations& rotations);

}  // namespace fascia
