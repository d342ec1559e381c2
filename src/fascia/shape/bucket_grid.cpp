#include "fascia/shape/bucket_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace fascia {
namespace {

/// Factor by which the cell size grows while the grid has too many cells.
constexpr double kCellGrowth = 1.5;

}  // namespace

BucketGrid::BucketGrid(const std::vector<Vec3>& points, double cell_size)
    : points_(points), cell_size_(cell_size) {
  if (points_.empty()) throw std::invalid_argument("bucket grid: empty point cloud");
  if (!(cell_size_ > 0.0) || !std::isfinite(cell_size_)) {
    throw std::invalid_argument("bucket grid: cell size must be positive and finite");
  }
  lo_ = Vec3::Constant(std::numeric_limits<double>::max());
  Vec3 hi = -lo_;
  for (const Vec3& x : points_) {
    lo_ = lo_.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  const Vec3 extent = hi - lo_;
  const double max_cells = kMaxBucketsPerPoint * static_cast<double>(points_.size()) + 1.0;
  for (;;) {
    double total = 1.0;
    for (int a = 0; a < 3; ++a) total *= std::floor(extent[a] / cell_size_) + 1.0;
    if (total <= max_cells) break;
    cell_size_ *= kCellGrowth;
  }
  for (int a = 0; a < 3; ++a) cells_[a] = static_cast<int>(std::floor(extent[a] / cell_size_)) + 1;

  // Counting sort of the points into their cells (points keep increasing order in a cell).
  const size_t cell_count = static_cast<size_t>(cells_[0]) * cells_[1] * cells_[2];
  std::vector<int> cell_of(points_.size());
  start_.assign(cell_count + 1, 0);
  for (size_t i = 0; i < points_.size(); ++i) {
    const Vec3& x = points_[i];
    cell_of[i] = cell_index(cell_coordinate(0, x[0]), cell_coordinate(1, x[1]), cell_coordinate(2, x[2]));
    ++start_[static_cast<size_t>(cell_of[i]) + 1];
  }
  for (size_t c = 0; c < cell_count; ++c) start_[c + 1] += start_[c];
  items_.resize(points_.size());
  std::vector<int> fill(start_.begin(), start_.end() - 1);
  for (size_t i = 0; i < points_.size(); ++i) {
    items_[static_cast<size_t>(fill[static_cast<size_t>(cell_of[i])]++)] = static_cast<int>(i);
  }
}

int BucketGrid::cell_coordinate(int a, double x) const {
  // Clamp in floating point first so that far-away queries cannot overflow the int.
  const double c = std::floor((x - lo_[a]) / cell_size_);
  return static_cast<int>(std::clamp(c, 0.0, static_cast<double>(cells_[a] - 1)));
}

void BucketGrid::append_cell(int i, int j, int k, std::vector<int>& out) const {
  const int c = cell_index(i, j, k);
  for (int s = start_[static_cast<size_t>(c)]; s < start_[static_cast<size_t>(c) + 1]; ++s) {
    out.push_back(items_[static_cast<size_t>(s)]);
  }
}

void BucketGrid::nearest(const Vec3& q, int k, std::vector<int>& out) const {
  out.clear();
  k = std::min(k, size());
  if (k <= 0) return;
  std::array<int, 3> centre{};
  int max_ring = 0;
  for (int a = 0; a < 3; ++a) {
    centre[a] = cell_coordinate(a, q[a]);
    max_ring = std::max({max_ring, centre[a], cells_[a] - 1 - centre[a]});
  }
  // Rings of cells at Chebyshev distance R around the query's (clamped) cell. After ring R every
  // unvisited point is farther than R * cell_size, so the search stops once the k-th candidate
  // is strictly nearer than that.
  std::vector<std::pair<double, int>> candidates;
  std::vector<int> found;
  for (int ring = 0; ring <= max_ring; ++ring) {
    found.clear();
    std::array<int, 3> lo{}, hi{};
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::max(centre[a] - ring, 0);
      hi[a] = std::min(centre[a] + ring, cells_[a] - 1);
    }
    for (int z = lo[2]; z <= hi[2]; ++z) {
      for (int y = lo[1]; y <= hi[1]; ++y) {
        for (int x = lo[0]; x <= hi[0]; ++x) {
          const int chebyshev = std::max({std::abs(x - centre[0]), std::abs(y - centre[1]), std::abs(z - centre[2])});
          if (chebyshev == ring) append_cell(x, y, z, found);
        }
      }
    }
    for (int i : found) candidates.emplace_back((point(i) - q).squaredNorm(), i);
    if (static_cast<int>(candidates.size()) >= k) {
      std::nth_element(candidates.begin(), candidates.begin() + (k - 1), candidates.end());
      const double bound = ring * cell_size_;
      if (candidates[static_cast<size_t>(k - 1)].first < bound * bound) break;
    }
  }
  std::sort(candidates.begin(), candidates.end());
  for (int i = 0; i < k; ++i) out.push_back(candidates[static_cast<size_t>(i)].second);
}

void BucketGrid::within(const Vec3& q, double radius, std::vector<int>& out) const {
  out.clear();
  std::array<int, 3> lo{}, hi{};
  for (int a = 0; a < 3; ++a) {
    lo[a] = cell_coordinate(a, q[a] - radius);
    hi[a] = cell_coordinate(a, q[a] + radius);
  }
  const double r2 = radius * radius;
  for (int z = lo[2]; z <= hi[2]; ++z) {
    for (int y = lo[1]; y <= hi[1]; ++y) {
      for (int x = lo[0]; x <= hi[0]; ++x) {
        const int c = cell_index(x, y, z);
        for (int s = start_[static_cast<size_t>(c)]; s < start_[static_cast<size_t>(c) + 1]; ++s) {
          const int i = items_[static_cast<size_t>(s)];
          if ((point(i) - q).squaredNorm() < r2) out.push_back(i);
        }
      }
    }
  }
  std::sort(out.begin(), out.end());
}

}  // namespace fascia
