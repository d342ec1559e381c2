#pragma once
/// @file
/// Location of a point in a FrameGrid: the cell that holds it and its local coordinates along the
/// non-degenerate axes. Shared by the trilinear and the linear (Kuhn) shape functions and by the
/// quadrature of the grid cells.

#include <array>

#include "fascia/math/types.hpp"
#include "fascia/shape/frame_grid.hpp"

namespace fascia {

/// Tolerance on \f$|a_i \cdot a_j - \delta_{ij}|\f$ for the axes of a grid to count as
/// orthonormal (normalised input is orthonormal to ~1e-16; 1e-9 only rejects wrong input).
inline constexpr double kGridOrthonormalTolerance = 1e-9;

/// A cell of a frame grid and the local coordinates of a point in it.
struct GridCell {
  int dimension = 0;                ///< number of non-degenerate axes d
  std::array<int, 3> axes{};        ///< the d non-degenerate grid axes, in increasing order
  std::array<int, 3> corner{};      ///< grid index of the cell's first corner per grid axis
  std::array<double, 3> u{};        ///< local coordinate along axes[k], in [0, 1] inside the grid
};

/// Throws std::invalid_argument unless every count is >= 1, every non-degenerate axis has a
/// positive finite length and the axes are orthonormal.
void validate_grid(const FrameGrid& grid);

/// The non-degenerate axes of the grid (count > 1), in increasing order; returns their number.
int non_degenerate_axes(const FrameGrid& grid, std::array<int, 3>& axes);

/// Cell of p: along each non-degenerate axis a, \f$t_a = (p - o) \cdot a_a / h_a\f$, the cell
/// index \f$c_a = \mathrm{clamp}(\lfloor t_a \rfloor, 0, n_a - 2)\f$ and \f$u_a = t_a - c_a\f$.
/// Points outside the grid (round-off, surface points) get the nearest cell and a local
/// coordinate outside [0, 1]: the cell's polynomial is then extrapolated.
GridCell locate_cell(const FrameGrid& grid, const Vec3& p);

/// Frame index of the cell corner at offsets (0 or 1) along the cell's local axes.
int corner_frame(const FrameGrid& grid, const GridCell& cell, const std::array<int, 3>& offset);

/// World gradient of a function of the local coordinates:
/// \f$\nabla f = \sum_k \partial f / \partial u_k \; a_{axes[k]} / h_{axes[k]}\f$.
Vec3 local_to_world_gradient(const FrameGrid& grid, const GridCell& cell,
                             const std::array<double, 3>& local_gradient);

/// World position of local coordinates u in cell (corner): \f$o + \sum_k (c_k + u_k) h_k a_k\f$.
Vec3 cell_point(const FrameGrid& grid, const GridCell& cell, const std::array<double, 3>& u);

/// Product of the spacings of the non-degenerate axes: length, area or volume of one cell.
double cell_measure(const FrameGrid& grid);

}  // namespace fascia
