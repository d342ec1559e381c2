#pragma once
/// @file
/// A regular grid of frames: `count[a]` frames along each of three orthonormal axes, spanning
/// `length[a]` from `origin`. An axis with one frame is degenerate (length 0): a sheet has one
/// degenerate axis (its normal), a rod two. Frame (i, j, k) has index i + n0 (j + n1 k).

#include <array>

#include "fascia/math/types.hpp"

namespace fascia {

struct FrameGrid {
  Vec3 origin = Vec3::Zero();
  std::array<Vec3, 3> axis = {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};  ///< orthonormal
  std::array<double, 3> length = {1.0, 1.0, 1.0};  ///< extent along each axis (0 if count is 1)
  std::array<int, 3> count = {2, 2, 2};            ///< frames along each axis, >= 1

  int frame_count() const { return count[0] * count[1] * count[2]; }
  int index(int i, int j, int k) const { return i + count[0] * (j + count[1] * k); }
  /// Spacing along axis a (0 for a degenerate axis).
  double spacing(int a) const { return count[a] > 1 ? length[a] / (count[a] - 1) : 0.0; }
  /// Rest position of frame (i, j, k).
  Vec3 position(int i, int j, int k) const {
    return origin + i * spacing(0) * axis[0] + j * spacing(1) * axis[1] + k * spacing(2) * axis[2];
  }
  /// Number of non-degenerate axes: 3 volume, 2 sheet, 1 rod.
  int dimension() const { return (count[0] > 1) + (count[1] > 1) + (count[2] > 1); }
};

}  // namespace fascia
