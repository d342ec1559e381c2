#pragma once
/// @file
/// Quadrature of the grid cells that a cylinder's curved surface cuts (SPEC 6b item 5).
///
/// A frame grid over a cylinder's bounding box has cells that the surface cuts. Dropping the
/// cell's Gauss points that fall outside integrates neither the cut volume nor the boundary,
/// and a uniform stress is then out of equilibrium near the surface. A cut cell here gets a
/// rule that integrates exactly (to round-off) every polynomial of a given degree in each
/// section coordinate over the part of the cell inside the body, and the surface gets a rule on
/// the true circle and disks. With both, the discrete divergence identity
/// \f$\sum_s v_s \nabla\phi(x_s) = \oint \phi\, n\, dA\f$ holds for the frames' trilinear fields,
/// and a hydrostatic or uniaxial state is reproduced exactly.
///
/// Section coordinates (a, b) are along u and v of cylinder_basis, measured from the axis.
/// The rules are built in three steps: the region is split into pieces along b where its left
/// and right bounds change branch (a rectangle edge or the circle); each piece is integrated by
/// Gauss points along a (exact for polynomials) and along the angle \f$b = r \sin\theta\f$ where a
/// bound is the circle (smooth, so short sub-arcs of 8 points reach round-off); that dense
/// positive rule is then compressed to at most (degree + 1)^2 points (caratheodory.hpp).

#include <array>
#include <vector>

#include "fascia/geometry/primitive.hpp"
#include "fascia/geometry/quadrature.hpp"
#include "fascia/shape/frame_grid.hpp"

namespace fascia {

/// A rectangle [a0, a1] x [b0, b1] of a cylinder's section.
struct SectionRectangle {
  double a0 = 0.0, a1 = 0.0, b0 = 0.0, b1 = 0.0;
};

/// A point of a planar rule in section coordinates and its weight (an area, or an arc length).
struct SectionPoint {
  double a = 0.0, b = 0.0, weight = 0.0;
};

/// How the disk of radius r about the origin meets a rectangle.
enum class SectionCut { Outside, Inside, Cut };

/// Inside: every corner is in the closed disk; Outside: the overlap has no area (the rectangle
/// at most touches the circle); else Cut.
SectionCut classify_section(const SectionRectangle& rectangle, double radius);

/// A rule with non-negative weights and points in the rectangle and the disk, exact over their
/// intersection for every \f$a^i b^j\f$ with i, j <= degree; at most (degree + 1)^2 points.
/// Empty when the intersection has no area.
std::vector<SectionPoint> disk_rectangle_rule(const SectionRectangle& rectangle, double radius, int degree);

/// Points on the circle of radius r inside the rectangle, weights the arc length: exact to
/// round-off for the products of low-degree polynomials in a and b met here (sub-arcs of at
/// most pi / 16, 8 Gauss points each).
std::vector<SectionPoint> arc_rule(const SectionRectangle& rectangle, double radius);

/// A point of a cell rule in the cell's local coordinates (one per grid axis, in [0, 1]) and its
/// fraction of the cell's measure.
struct LocalPoint {
  std::array<double, 3> u{};
  double fraction = 0.0;
};

/// True when the grid's axes are the world axes (the cut-cell rules assume it).
bool grid_is_axis_aligned(const FrameGrid& grid);

/// The cells of an axis-aligned 3D grid over a cylinder, classified by their section (inside
/// the body, outside, or cut by its surface), with the cut cells' rules in local coordinates:
/// the same for every cell of a column along the axis, so each is built once.
/// - Gauss-Legendre cells (trilinear frames): per_cell Gauss points along the axis times a
///   section rule exact for degree min(max(2, per_cell), 4) in each coordinate (for degree 2
///   less a^2 b^2, which no field's gradient holds: at most 8 points): exact for the frames'
///   fields.
/// - Kuhn cells (linear frames, whose fields are linear on each of the cell's six tetrahedra
///   t_p0 >= t_p1 >= t_p2): a rule per cut tetrahedron, exact for polynomials of total degree
///   min(max(per_cell, 1), 3), at most 4, 10 or 20 points. Across, the tetrahedron's section is
///   the half of the rectangle on one side of its diagonal; along the axis it spans an interval
///   whose ends are 0, 1, t_u or t_v.
class CylinderCells {
 public:
  CylinderCells(const CylinderShape& cylinder, const FrameGrid& grid, int per_cell, CellRule rule);
  /// Status of the cell with these indices along the grid axes.
  SectionCut status(const std::array<int, 3>& cell) const;
  /// The rule of a cut cell (empty for the others).
  const std::vector<LocalPoint>& cut_rule(const std::array<int, 3>& cell) const;

 private:
  int section_index(const std::array<int, 3>& cell) const;
  int m_iu = 1, m_iv = 2, m_nu = 1;
  std::vector<SectionCut> m_status;
  std::vector<std::vector<LocalPoint>> m_rules;
};

/// The most integration points that one cut cell of CylinderCells holds with this rule and
/// per_cell (a whole cell holds per_cell^3, or 6 max(per_cell^3, 4) with the Kuhn rule): for a
/// size estimate before anything is built.
int max_cut_cell_points(int per_cell, CellRule rule);

/// A point of a surface rule: rest position and vector area (outward normal times area).
struct SurfacePoint {
  Vec3 position = Vec3::Zero();
  Vec3 area = Vec3::Zero();
};

/// The closed surface of a cylinder over an axis-aligned grid, cell by cell: the lateral
/// surface (the arcs of each cell's section times Gauss points along the axis) and the two end
/// disks. With the Kuhn rule the pieces are also split where the tetrahedra meet (the section's
/// diagonal, and t_a = t_u, t_a = t_v along the axis). Exact on each piece for the frames'
/// fields; the vector areas sum to zero and their norms to the area.
std::vector<SurfacePoint> cylinder_surface_points(const CylinderShape& cylinder, const FrameGrid& grid, CellRule rule);

}  // namespace fascia
