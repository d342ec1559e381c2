#pragma once
/// @file
/// Volumes of scattered integration points that partition their region: each point's volume is
/// the measure of its Voronoi cell inside the region, estimated on a background lattice,
/// \f[ v_s = \frac{M}{N}\, n_s\, c , \qquad n_s = \#\{\text{inside lattice samples nearest to } s\}, \f]
/// with N the number of inside lattice samples, c the measure factor (1, thickness or area)
/// and M the region's exact measure when known (primitives), else the lattice measure
/// \f$N h^d\f$ (h the lattice spacing). So \f$\sum_s v_s = M c\f$ exactly, every cell of the
/// region belongs to exactly one point, and \f$v_s \to |V_s \cap \Omega|\, c\f$ as h -> 0.

#include <vector>

#include "fascia/geometry/sampling_domain.hpp"

namespace fascia {

struct CellVolumeOptions {
  /// Lattice samples per point spacing along each axis (h = spacing / this), >= 1.
  int samples_per_spacing = 4;
  /// Times the lattice is halved when some point owns no sample (a point squeezed against the
  /// boundary); after them the estimate throws.
  int refinements = 3;
};

/// The volumes of `points` (world positions in the domain); `spacing` is their typical spacing
/// (the Poisson radius). Throws std::invalid_argument if the lattice would be too large, the
/// region holds no lattice sample, or a point still owns no sample after the refinements.
std::vector<double> voronoi_cell_volumes(const SamplingDomain& domain, const std::vector<Vec3>& points, double spacing,
                                         const CellVolumeOptions& options = {});

}  // namespace fascia
