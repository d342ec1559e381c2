#pragma once
/// @file
/// Which tangent stiffness the solvers use (SPEC section 4):
/// - Off: material part only, \f$K_{mat} = \sum_s v_s M_s^T \mathbb{C} M_s\f$ (the paper);
/// - Full: the exact derivative of the forces, \f$K_{mat} + K_{geo}\f$, which is not symmetric away
///   from equilibrium in the rotation blocks (\f$-\tfrac12 [\partial U/\partial\theta_i]_\times\f$);
/// - Symmetric (default): the exact Hessian of the energy in the exponential-map coordinates
///   at the current configuration, i.e. the symmetric part of Full. It equals Full at
///   equilibrium, so Newton keeps its quadratic convergence, and it suits LDLT and CG.

namespace fascia {

enum class GeometricStiffness { Off, Full, Symmetric };

}  // namespace fascia
