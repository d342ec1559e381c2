#pragma once
/// @file
/// A uniform bucket grid for neighbour queries in a point cloud: k nearest points and points
/// within a radius. Cells are cubes; an axis along which the cloud is flat has one cell, so
/// clouds given in the coordinates of their affine hull (zeros past its dimension) are handled
/// as lines, planes or volumes.

#include <array>
#include <vector>

#include "fascia/math/types.hpp"

namespace fascia {

/// Upper bound on the number of cells per point: the cell size is enlarged until it holds, so
/// memory stays linear in the cloud size for any requested cell size.
inline constexpr double kMaxBucketsPerPoint = 8.0;

class BucketGrid {
 public:
  /// Buckets a copy of `points` in cubic cells of side `cell_size` (> 0).
  BucketGrid(const std::vector<Vec3>& points, double cell_size);

  /// The indices of the min(k, n) points nearest to q, sorted by distance then index.
  void nearest(const Vec3& q, int k, std::vector<int>& out) const;

  /// The indices of the points x with \f$|x - q| < r\f$, in increasing order.
  void within(const Vec3& q, double radius, std::vector<int>& out) const;

  int size() const { return static_cast<int>(points_.size()); }
  const Vec3& point(int i) const { return points_[static_cast<size_t>(i)]; }

 private:
  /// Cell index of coordinate x along axis a, clamped to the grid.
  int cell_coordinate(int a, double x) const;
  int cell_index(int i, int j, int k) const { return i + cells_[0] * (j + cells_[1] * k); }
  /// Appends the points of cell (i, j, k) to `out`.
  void append_cell(int i, int j, int k, std::vector<int>& out) const;

  std::vector<Vec3> points_;
  Vec3 lo_ = Vec3::Zero();
  double cell_size_ = 1.0;
  std::array<int, 3> cells_{1, 1, 1};
  std::vector<int> start_;  ///< CSR: the points of cell c are items_[start_[c] .. start_[c+1])
  std::vector<int> items_;
};

}  // namespace fascia
