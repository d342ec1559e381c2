#pragma once
/// @file
/// The axis-aligned box around a set of points (the geometry of a body meshed from a file).

#include <vector>

#include "fascia/geometry/primitive.hpp"

namespace fascia {

/// Smallest axis-aligned box holding every point; `points` must not be empty.
inline BoxShape bounding_box_of(const std::vector<Vec3>& points) {
  BoxShape box;
  box.min = box.max = points.front();
  for (const Vec3& x : points) {
    box.min = box.min.cwiseMin(x);
    box.max = box.max.cwiseMax(x);
  }
  return box;
}

}  // namespace fascia
