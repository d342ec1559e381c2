#pragma once
/// @file
/// Prescribed DOF: which generalised DOF the constraints hold, their target values at a ramp
/// factor, and the reaction forces and torques they exert.
///
/// A constraint's targets at ramp factor \f$t \in [0, 1]\f$: `fix` holds its DOF at rest (a fixed
/// rotation component keeps a zero increment); `translate` moves them to \f$\bar x + t\,d\f$;
/// `rotate` turns the frames rigidly, \f$x = c + Q(t)(\bar x - c)\f$, \f$R = Q(t) \bar R\f$ with
/// \f$Q(t) = \exp(t\,\alpha\,[n]_\times)\f$.

#include <vector>

#include "fascia/model/model.hpp"
#include "fascia/model/state.hpp"

namespace fascia {

/// 1 for each prescribed generalised DOF (size 6 N).
std::vector<char> prescribed_mask(const Model& model);

/// Sets the prescribed DOF of every constraint at its ramp factor `ramp[c]`.
void apply_prescribed(const Model& model, const std::vector<double>& ramp, State& state);

/// Ramp factors for a static load factor: every constraint at t.
std::vector<double> static_ramp(const Model& model, double t);

/// Ramp factors at a time of a dynamic run of total duration `total_time`: each constraint
/// reaches its full motion at its `duration` (or at the end of the run if it has none).
std::vector<double> dynamic_ramp(const Model& model, double time, double total_time);
/// The same into `ramp` (no allocation once it has the capacity).
void dynamic_ramp(const Model& model, double time, double total_time, std::vector<double>& ramp);

/// Zeroes the prescribed entries of v.
void zero_prescribed(const std::vector<char>& mask, VecX& v);

/// Norm of a generalised force with torques divided by a length (so that N and N m mix).
double generalized_norm(const VecX& f, double length);

/// Round-off floor of a residual summed from contributions of entry-wise magnitude `magnitude`:
/// \f$\kappa\, \epsilon_{mach} \|m\|_g\f$. A residual below it cannot be reduced further in double
/// precision (stiff slender bodies carry internal forces far larger than their loads).
double roundoff_floor(const VecX& magnitude, double length);

/// Safety factor \f$\kappa\f$ of roundoff_floor (summation of many terms, the strain's own error).
inline constexpr double kRoundoffFloorFactor = 1e4;

/// The force that an error of one unit in the last place of the positions makes: per body,
/// \f$\epsilon_{mach} M V / L\f$ (P-wave modulus, rest volume, size: the stress of a strain of
/// \f$\epsilon_{mach}\f$ on the body's cross-section), summed over the bodies. A residual below it
/// is converged whatever its relative size: a body come to rest with no load has internal forces
/// and residuals near zero, and relative tests against them never pass.
double position_roundoff_force(const Model& model);

/// Reaction of one constraint: force summed over its frames and torque about their centroid.
struct Reaction {
  int frames = 0;
  Vec3 force = Vec3::Zero();
  Vec3 torque = Vec3::Zero();
};

/// Reactions from the generalised force the supports exert on the frames (`support`, size 6 N,
/// e.g. the gradient of the potential at a static equilibrium). A DOF held by several
/// constraints (two regions that overlap, or a rotation that a translation constraint implies
/// and another constraint lists) counts once, in the last constraint that holds it: the one
/// whose value is applied.
std::vector<Reaction> constraint_reactions(const Model& model, const State& state, const VecX& support);

}  // namespace fascia
