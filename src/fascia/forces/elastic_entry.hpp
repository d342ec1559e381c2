#pragma once
/// @file
/// Pieces of the frame elasticity shared by its point-by-point evaluation
/// (forces/frame_elasticity.cpp) and its cell-by-cell one (forces/cell_elasticity.cpp): the
/// geometric stiffness of one entry (a point and one of its frames) and the inputs of a strain
/// cell's mode solve.

#include <vector>

#include "fascia/forces/enhanced_strain.hpp"
#include "fascia/forces/frame_kinematics.hpp"
#include "fascia/math/rotation.hpp"
#include "fascia/model/model.hpp"

namespace fascia {

/// Rotational geometric block \f$G = \mathrm{sym}(T) - \mathrm{tr}(T) I\f$ of one entry,
/// \f$T = (a g^T + w C) P^T\f$.
inline Mat3 rotational_geometric_block(const Vec3& a, const Vec3& g, double w, const Mat3& C, const Mat3& P) {
  Mat3 G;
  kernel::entry_geometric_block(a.data(), g.data(), w, C.data(), P.data(), G.data());
  return G;
}

/// What an entry of volume v adds to its frame's rotation block in `mode` (not Off): v G, and
/// with Full also \f$-\tfrac12 v [\partial U/\partial\theta]_\times\f$.
inline Mat3 entry_geometric_block(const Vec3& a, const Vec3& g, double w, const Mat3& C, const Mat3& P, double v,
                                  GeometricStiffness mode) {
  Mat3 block = v * rotational_geometric_block(a, g, w, C, P);
  if (mode == GeometricStiffness::Full)
    block -= 0.5 * v * skew(deformation_gradient_jacobian_transpose(a, g, w, C, P).tail<3>());
  return block;
}

/// The inputs of cell c's mode solve (solve_cell_modes): each point's H, mode vector and volume.
inline void gather_cell_inputs(const Body& body, int c, const FrameRotations& r, std::vector<CellPointInput>& input) {
  const IntegrationTable& t = body.points;
  const StrainCells& cells = body.strain_cells;
  input.clear();
  for (int k = cells.offset[c]; k < cells.offset[c + 1]; ++k) {
    const int s = cells.point[k];
    input.push_back({displacement_gradient(t, s, r), cells.mode[k], t.volume[s]});
  }
}

}  // namespace fascia
