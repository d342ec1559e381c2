#pragma once
/// @file
/// The rotations that a translation constraint on a frame body implies.
///
/// `fix: [z]` on a face of a frame body means that the face's points do not move along z, not
/// only its frames: a frame's rotation moves the points of its support by \f$(R - I)(x - x_i)\f$, so
/// frames on the face that turn about x or y warp the face (the traction patch test then carries
/// 71 % of the exact force and ends on a saddle: docs/validation.md). So wherever constrained
/// frames lie side by side, the rotation components that would move them along a constrained
/// axis are held as well.
///
/// The rule. The constrained frames fall into groups, connected through the integration points
/// whose stencils they share. A group's offsets from its first frame span a subspace P (a lone
/// frame: none; an edge: a line; a face: a plane; a slab: space). With D the constrained axes, a
/// rotation \f$\theta\f$ keeps every point of P still along D exactly when \f$(\theta \times p) \cdot d = 0\f$
/// for all p in P and d in D, that is \f$\theta \perp p \times d\f$: the held directions are
/// \f$\mathrm{span}\{p \times d\}\f$. A face z = 0 fixed in z holds rx and ry; a plane x = 0 fixed in x
/// holds ry and rz; an edge along x fixed in z holds ry (a hinge about the edge); a face fixed in
/// x, y and z holds all three (a clamp); a lone support holds nothing.
///
/// A constraint that lists any rotation itself (`fix: [x, ry, rz]`) is taken as written.

#include <array>
#include <vector>

#include "fascia/model/model.hpp"

namespace fascia {

/// For each frame of `frames` (of frame body `body`, neither FEM nor shell), the rotation axes
/// (rx, ry, rz) that constraining the translations `translations` (x, y, z) implies; empty when
/// no frame holds any (as Constraint::held_rotations). Throws
/// std::invalid_argument when a group's held directions are not coordinate axes (an oblique
/// face or edge): the DOF mask holds axes only, and the constraint must then list its rotations.
std::vector<std::array<bool, 3>> implied_rotation_holds(const Model& model, int body, const std::vector<int>& frames,
                                                        const std::array<bool, 3>& translations);

}  // namespace fascia
