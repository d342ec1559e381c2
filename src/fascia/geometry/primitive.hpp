#pragma once
/// @file
/// The body shapes a scene can describe: box, cylinder, sheet (a thin plate given by its
/// mid-surface rectangle and a thickness) and rod (a segment with a cross-section area).

#include <string>
#include <variant>

#include "fascia/math/types.hpp"

namespace fascia {

struct BoxShape {
  Vec3 min = Vec3::Zero();
  Vec3 max = Vec3::Ones();
};

/// Cylinder along +axis from the centre `origin` of its first end face.
struct CylinderShape {
  int axis = 0;  ///< 0 = x, 1 = y, 2 = z
  double radius = 1.0;
  double length = 1.0;
  Vec3 origin = Vec3::Zero();
};

/// Axis-aligned rectangle with exactly one zero extent (its normal), and a thickness.
struct SheetShape {
  Vec3 min = Vec3::Zero();
  Vec3 max = Vec3(1, 1, 0);
  double thickness = 0.01;
};

/// Straight rod from `from` to `to` with a cross-section area.
struct RodShape {
  Vec3 from = Vec3::Zero();
  Vec3 to = Vec3::UnitX();
  double area = 1e-4;
};

using Primitive = std::variant<BoxShape, CylinderShape, SheetShape, RodShape>;

/// Axis-aligned bounding box of the primitive's mid-geometry (for a sheet, the rectangle; for a
/// rod, the segment): the span of the frame grid.
void bounding_box(const Primitive& shape, Vec3& lo, Vec3& hi);

/// True if p is inside the body (for a sheet or rod: on its mid-surface or axis, within a
/// relative tolerance).
bool contains(const Primitive& shape, const Vec3& p);

/// 3 for box and cylinder, 2 for a sheet, 1 for a rod.
int dimension(const Primitive& shape);

/// Volume of the body (sheet: area x thickness; rod: length x area).
double volume(const Primitive& shape);

/// Volume carried per unit of mid-geometry measure: 1 for volumes, the thickness for a sheet,
/// the area for a rod.
double measure_factor(const Primitive& shape);

/// "box", "cylinder", "sheet" or "rod".
std::string primitive_name(const Primitive& shape);

/// Relative tolerance, as a fraction of the bounding-box diagonal, of `contains` (points on the
/// boundary count as inside despite round-off) and of the zero extent of a sheet.
inline constexpr double kGeometryRelativeTolerance = 1e-9;

/// Throws std::invalid_argument unless the shape is well formed: box max > min, cylinder radius,
/// length > 0 and axis in 0..2, sheet with exactly one zero extent and thickness > 0, rod with
/// distinct ends and area > 0.
void validate_primitive(const Primitive& shape);

/// The world axis (0, 1 or 2) along which the sheet's rectangle has zero extent.
int sheet_normal_axis(const SheetShape& sheet);

/// Right-handed orthonormal basis of a cylinder: its axis e and two radial directions u, v with
/// \f$u \times v = e\f$.
void cylinder_basis(const CylinderShape& cylinder, Vec3& e, Vec3& u, Vec3& v);

/// Right-handed orthonormal basis of a rod: e = (to - from) / |to - from| and two directions u, v
/// across it with \f$u \times v = e\f$.
void rod_basis(const RodShape& rod, Vec3& e, Vec3& u, Vec3& v);

}  // namespace fascia
