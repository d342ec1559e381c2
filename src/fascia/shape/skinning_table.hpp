#pragma once
/// @file
/// Material points mapped through the shape functions: for each point its rest position and,
/// in a CSR table, its neighbour frames with weight \f$w_{is}\f$, rest gradient \f$g_{is}\f$ and
/// local coordinates \f$\bar l_{is} = \bar R_i^T (\bar p_s - \bar x_i)\f$ (SPEC eq. 2). Integration
/// points add a volume. The same table moves surface vertices, probes and point loads (SPEC eq. 3).

#include <vector>

#include "fascia/math/types.hpp"

namespace fascia {

struct SkinningTable {
  std::vector<Vec3> rest_position;  ///< \f$\bar p_s\f$, one per point
  std::vector<int> offset = {0};    ///< neighbours of point s are entries [offset[s], offset[s+1])
  std::vector<int> frame;           ///< global frame index of each entry
  std::vector<double> weight;       ///< \f$w_{is}\f$
  std::vector<Vec3> gradient;       ///< \f$g_{is} = \nabla w_i(\bar p_s)\f$
  std::vector<Vec3> local;          ///< \f$\bar l_{is}\f$

  int size() const { return static_cast<int>(rest_position.size()); }
  int begin(int s) const { return offset[s]; }
  int end(int s) const { return offset[s + 1]; }
  int entry_count() const { return static_cast<int>(frame.size()); }
};

/// Appends point s of `from` (its rest position and neighbour entries) to `to`.
inline void append_point(const SkinningTable& from, int s, SkinningTable& to) {
  to.rest_position.push_back(from.rest_position[static_cast<std::size_t>(s)]);
  for (int e = from.begin(s); e < from.end(s); ++e) {
    const std::size_t k = static_cast<std::size_t>(e);
    to.frame.push_back(from.frame[k]);
    to.weight.push_back(from.weight[k]);
    to.gradient.push_back(from.gradient[k]);
    to.local.push_back(from.local[k]);
  }
  to.offset.push_back(static_cast<int>(to.frame.size()));
}

/// Integration (Gauss) points: a skinning table with a volume per point.
struct IntegrationTable : SkinningTable {
  std::vector<double> volume;  ///< \f$v_s\f$ (m^3), partitioning the body's volume
};

}  // namespace fascia
