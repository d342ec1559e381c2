#pragma once
/// @file
/// Integration cells of a frame body: the integration points that one cell of the point grid
/// holds, with the incompatible "Poisson modes" of forces/enhanced_strain.hpp defined on them.
///
/// In a cell with volume-weighted centroid \f$\bar c\f$ and second moments
/// \f$m_j = \sum_s v_s (\bar p_{s,j} - \bar c_j)^2 / \sum_s v_s\f$, point s gets the mode vector
/// \f$d_{s,j} = (\bar p_{s,j} - \bar c_j) / m_j\f$ (1/m; 0 along an axis on which the cell's points do not
/// spread). By construction \f$\sum_s v_s d_s = 0\f$, which is what keeps the affine patch test exact.

#include <vector>

#include "fascia/math/types.hpp"
#include "fascia/shape/skinning_table.hpp"

namespace fascia {

struct StrainCells {
  std::vector<int> offset = {0};  ///< cell c holds entries [offset[c], offset[c+1]) of `point`
  std::vector<int> point;         ///< integration point indices, grouped by cell
  std::vector<Vec3> mode;         ///< \f$d_s\f$ of each entry of `point`
  std::vector<int> frame_offset = {0};  ///< cell c's frames: entries [frame_offset[c], frame_offset[c+1])
  std::vector<int> frame;               ///< global frame indices (union over the cell's points)
  /// Per entry of the body's IntegrationTable: position of its frame in its cell's frame list
  /// (-1 for points in no cell).
  std::vector<int> slot;
  std::vector<int> point_cell;    ///< per integration point: its cell, or -1

  int size() const { return static_cast<int>(offset.size()) - 1; }
  bool empty() const { return size() == 0; }
  int frames_of(int c) const { return frame_offset[c + 1] - frame_offset[c]; }
};

/// Groups the points of `table` by their cell index (`cell[s]`, -1 = none) into StrainCells.
/// Cells whose points do not spread along any axis (a single point) get no cell.
StrainCells build_strain_cells(const IntegrationTable& table, const std::vector<int>& cell);

}  // namespace fascia
