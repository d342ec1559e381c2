#pragma once
/// @file
/// Frame mass matrices (SPEC section 5).
///
/// Lumped (default): frame i carries the share \f$w_{is} m_s\f$ of each point's mass as a rigid
/// body would, \f$M_i = \sum_s w_{is} m_s [[I, -[a]_\times], [[a]_\times, -[a]_\times^2]]\f$, which in
/// world axes is \f$[[m_i I, -[R c_i]_\times], [[R c_i]_\times, R J_i R^T]]\f$. It keeps the total mass,
/// and the translational mass equals the gravity weight, so a free body falls at exactly g.
/// Consistent: \f$M_{ij} = \sum_s m_s J_{is}^T J_{js}\f$ with \f$J_{is} = w_{is} [I, -[a_{is}]_\times]\f$.
/// Both are evaluated at the current configuration (the inertia turns with the frames).

#include <vector>

#include "fascia/assembly/assembly_pattern.hpp"
#include "fascia/forces/frame_kinematics.hpp"
#include "fascia/model/model.hpp"

namespace fascia {

/// Declares the stencils the consistent mass couples: the integration points of every body.
void declare_mass_stencils(const Model& model, PatternBuilder& pattern);

struct State;

/// The 6x6 lumped mass block of every frame.
std::vector<Mat6> lumped_mass(const Model& model, const FrameRotations& rotations);
/// The same into `out` (resized only if its size differs: no allocation in a time loop).
void lumped_mass(const Model& model, const FrameRotations& rotations, std::vector<Mat6>& out);

/// The consistent mass matrix into `mass` (zeroed first; a pattern with the stencils of declare_mass_stencils).
void consistent_mass(const Model& model, const FrameRotations& rotations,
                     const AssemblyPattern& pattern, BlockSparseMatrix& mass);

/// Kinetic energy \f$\tfrac12 v^T M v\f$ with the model's mass matrix kind.
double kinetic_energy(const Model& model, const State& state, const FrameRotations& rotations,
                      const AssemblyPattern& pattern);

}  // namespace fascia
