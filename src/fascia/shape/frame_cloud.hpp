#pragma once
/// @file
/// The frames of a radial shape function in the coordinates of their affine hull, bucketed for
/// neighbour queries (shared by Shepard and Wendland).

#include <vector>

#include "fascia/math/types.hpp"
#include "fascia/shape/affine_hull.hpp"
#include "fascia/shape/bucket_grid.hpp"

namespace fascia {

class FrameCloud {
 public:
  /// Builds the hull and a bucket grid of cell size `bucket_size` (the typical spacing if <= 0).
  /// Throws std::invalid_argument on an empty cloud or a non-finite position.
  FrameCloud(const std::vector<Vec3>& frames, double bucket_size);

  const AffineHull& hull() const { return hull_; }
  /// Typical frame spacing in the hull (see typical_spacing).
  double spacing() const { return spacing_; }
  int size() const { return buckets_.size(); }
  /// Hull coordinates of a rest point.
  Vec3 coordinates(const Vec3& p) const { return hull_.coordinates(p); }
  /// Hull coordinates of frame i.
  const Vec3& frame_coordinates(int i) const { return buckets_.point(i); }
  const BucketGrid& buckets() const { return buckets_; }

 private:
  static std::vector<Vec3> hull_coordinates(const AffineHull& hull, const std::vector<Vec3>& frames);

  AffineHull hull_;
  double spacing_;
  BucketGrid buckets_;
};

}  // namespace fascia
