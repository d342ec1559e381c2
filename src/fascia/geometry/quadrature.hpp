#pragma once
/// @file
/// Quadrature rules and the placement of integration points in a body covered by a frame grid.

#include <vector>

#include "fascia/geometry/primitive.hpp"
#include "fascia/shape/frame_grid.hpp"
#include "fascia/shape/shape_function.hpp"

namespace fascia {

/// Gauss-Legendre nodes and weights on [0, 1] (weights sum to 1), n in [1, 10].
void gauss_legendre_01(int n, std::vector<double>& nodes, std::vector<double>& weights);

/// A quadrature point: rest position and volume.
struct QuadraturePoint {
  Vec3 position = Vec3::Zero();
  double volume = 0.0;
  int cell = -1;  ///< index of the grid cell that holds the point (-1: none)
};

/// How points are laid in each grid cell.
enum class CellRule {
  /// `per_cell` Gauss-Legendre points along each non-degenerate axis of each cell (trilinear and
  /// radial shape functions).
  GaussLegendre,
  /// Points inside each simplex of the Kuhn split of each cell (linear shape functions), so that
  /// no point lies on a face where the gradient jumps: per_cell 1 is the centroid of each
  /// simplex, per_cell 2 a degree-2 rule (4 points per tetrahedron, 3 per triangle), per_cell
  /// >= 3 a collapsed (Duffy) Gauss rule of per_cell^d points per simplex.
  KuhnSimplex,
};

/// The rule of a frame grid's cells for a shape function: the Kuhn simplices for linear weights
/// (no point on a face where their gradient jumps), Gauss-Legendre for the others.
CellRule cell_rule_for(ShapeFunctionKind kind);

/// Integration points of a body: the rule applied to each cell of the grid; points outside the
/// body are dropped. Volumes are the rule's weight times the cell measure times the measure
/// factor (thickness, area). For the box, sheet and rod their sum is the body's volume exactly.
/// A cylinder over an axis-aligned grid takes exact rules in the cells its surface cuts
/// (cut_cells.hpp): its volumes sum to pi r^2 L.
/// Throws std::invalid_argument unless per_cell is in [1, 10] and the grid has as many
/// non-degenerate axes as the shape has dimensions (use grid_for).
std::vector<QuadraturePoint> integration_points(const Primitive& shape, const FrameGrid& grid,
                                                int per_cell, CellRule rule);

/// The frame grid spanning the bounding box of the shape, with `count` frames per non-degenerate
/// axis (a sheet gives 2 counts, a rod 1: the missing ones are set to 1). A rod's first axis runs
/// from `from` to `to`.
FrameGrid grid_for(const Primitive& shape, const std::array<int, 3>& count);

}  // namespace fascia
