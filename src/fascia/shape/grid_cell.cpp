#include "fascia/shape/grid_cell.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace fascia {

void validate_grid(const FrameGrid& grid) {
  for (int a = 0; a < 3; ++a) {
    if (grid.count[a] < 1) {
      throw std::invalid_argument("frame grid: count along axis " + std::to_string(a) + " must be >= 1");
    }
    if (grid.count[a] > 1 && !(std::isfinite(grid.length[a]) && grid.length[a] > 0.0)) {
      throw std::invalid_argument("frame grid: length along axis " + std::to_string(a) +
                                  " must be positive when it carries more than one frame");
    }
    for (int b = 0; b < 3; ++b) {
      const double expected = a == b ? 1.0 : 0.0;
      if (std::abs(grid.axis[a].dot(grid.axis[b]) - expected) > kGridOrthonormalTolerance) {
        throw std::invalid_argument("frame grid: axes must be orthonormal");
      }
    }
  }
}

int non_degenerate_axes(const FrameGrid& grid, std::array<int, 3>& axes) {
  int d = 0;
  for (int a = 0; a < 3; ++a) {
    if (grid.count[a] > 1) axes[d++] = a;
  }
  return d;
}

GridCell locate_cell(const FrameGrid& grid, const Vec3& p) {
  GridCell cell;
  cell.dimension = non_degenerate_axes(grid, cell.axes);
  const Vec3 offset = p - grid.origin;
  for (int k = 0; k < cell.dimension; ++k) {
    const int a = cell.axes[k];
    const double t = offset.dot(grid.axis[a]) / grid.spacing(a);
    // Clamp in floating point first so that far-away points cannot overflow the int.
    const double last_cell = grid.count[a] - 2;
    const double c = std::clamp(std::floor(t), 0.0, last_cell);
    cell.corner[a] = static_cast<int>(c);
    cell.u[k] = t - c;
  }
  return cell;
}

int corner_frame(const FrameGrid& grid, const GridCell& cell, const std::array<int, 3>& offset) {
  std::array<int, 3> ijk = cell.corner;
  for (int k = 0; k < cell.dimension; ++k) ijk[cell.axes[k]] += offset[k];
  return grid.index(ijk[0], ijk[1], ijk[2]);
}

Vec3 local_to_world_gradient(const FrameGrid& grid, const GridCell& cell,
                             const std::array<double, 3>& local_gradient) {
  Vec3 g = Vec3::Zero();
  for (int k = 0; k < cell.dimension; ++k) {
    const int a = cell.axes[k];
    g += (local_gradient[k] / grid.spacing(a)) * grid.axis[a];
  }
  return g;
}

Vec3 cell_point(const FrameGrid& grid, const GridCell& cell, const std::array<double, 3>& u) {
  Vec3 p = grid.origin;
  for (int k = 0; k < cell.dimension; ++k) {
    const int a = cell.axes[k];
    p += ((cell.corner[a] + u[k]) * grid.spacing(a)) * grid.axis[a];
  }
  return p;
}

double cell_measure(const FrameGrid& grid) {
  double m = 1.0;
  for (int a = 0; a < 3; ++a) {
    if (grid.count[a] > 1) m *= grid.spacing(a);
  }
  return m;
}

}  // namespace fascia
