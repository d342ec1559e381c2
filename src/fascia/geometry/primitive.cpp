#include "fascia/geometry/primitive.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "fascia/math/overloaded.hpp"

namespace fascia {
namespace {

/// Size of the shape for relative tolerances: the diagonal of its bounding box.
double size_of(const Primitive& shape) {
  Vec3 lo, hi;
  bounding_box(shape, lo, hi);
  return (hi - lo).norm();
}

/// Absolute tolerance of `contains`.
double tolerance_of(const Primitive& shape) { return kGeometryRelativeTolerance * size_of(shape); }

bool positive(double x) { return std::isfinite(x) && x > 0.0; }

bool box_contains(const Vec3& lo, const Vec3& hi, const Vec3& p, double tol) {
  return (p.array() >= lo.array() - tol).all() && (p.array() <= hi.array() + tol).all();
}

bool cylinder_contains(const CylinderShape& c, const Vec3& p, double tol) {
  Vec3 e, u, v;
  cylinder_basis(c, e, u, v);
  const Vec3 d = p - c.origin;
  const double t = d.dot(e);
  const double radial = (d - t * e).norm();
  return t >= -tol && t <= c.length + tol && radial <= c.radius + tol;
}

bool sheet_contains(const SheetShape& s, const Vec3& p, double tol) {
  const Vec3 lo = s.min.cwiseMin(s.max), hi = s.min.cwiseMax(s.max);
  return box_contains(lo, hi, p, tol);
}

bool rod_contains(const RodShape& r, const Vec3& p, double tol) {
  const Vec3 axis = r.to - r.from;
  const double length = axis.norm();
  const double t = (p - r.from).dot(axis) / length;  // arc length along the rod
  const double distance = (p - r.from - (t / length) * axis).norm();
  return t >= -tol && t <= length + tol && distance <= tol;
}

}  // namespace

void bounding_box(const Primitive& shape, Vec3& lo, Vec3& hi) {
  std::visit(Overloaded{
                 [&](const BoxShape& b) { lo = b.min; hi = b.max; },
                 [&](const CylinderShape& c) {
                   Vec3 e, u, v;
                   cylinder_basis(c, e, u, v);
                   const Vec3 end = c.origin + c.length * e;
                   lo = c.origin.cwiseMin(end) - c.radius * (Vec3::Ones() - e.cwiseAbs());
                   hi = c.origin.cwiseMax(end) + c.radius * (Vec3::Ones() - e.cwiseAbs());
                 },
                 [&](const SheetShape& s) { lo = s.min.cwiseMin(s.max); hi = s.min.cwiseMax(s.max); },
                 [&](const RodShape& r) { lo = r.from.cwiseMin(r.to); hi = r.from.cwiseMax(r.to); },
             },
             shape);
}

bool contains(const Primitive& shape, const Vec3& p) {
  const double tol = tolerance_of(shape);
  return std::visit(Overloaded{
                        [&](const BoxShape& b) { return box_contains(b.min, b.max, p, tol); },
                        [&](const CylinderShape& c) { return cylinder_contains(c, p, tol); },
                        [&](const SheetShape& s) { return sheet_contains(s, p, tol); },
                        [&](const RodShape& r) { return rod_contains(r, p, tol); },
                    },
                    shape);
}

int dimension(const Primitive& shape) {
  return std::visit(Overloaded{
                        [](const BoxShape&) { return 3; },
                        [](const CylinderShape&) { return 3; },
                        [](const SheetShape&) { return 2; },
                        [](const RodShape&) { return 1; },
                    },
                    shape);
}

double volume(const Primitive& shape) {
  return std::visit(Overloaded{
                        [](const BoxShape& b) { return (b.max - b.min).prod(); },
                        [](const CylinderShape& c) { return std::numbers::pi * c.radius * c.radius * c.length; },
                        [](const SheetShape& s) {
                          const int n = sheet_normal_axis(s);
                          Vec3 extent = (s.max - s.min).cwiseAbs();
                          extent[n] = 1.0;
                          return extent.prod() * s.thickness;
                        },
                        [](const RodShape& r) { return (r.to - r.from).norm() * r.area; },
                    },
                    shape);
}

double measure_factor(const Primitive& shape) {
  return std::visit(Overloaded{
                        [](const BoxShape&) { return 1.0; },
                        [](const CylinderShape&) { return 1.0; },
                        [](const SheetShape& s) { return s.thickness; },
                        [](const RodShape& r) { return r.area; },
                    },
                    shape);
}

std::string primitive_name(const Primitive& shape) {
  return std::visit(Overloaded{
                        [](const BoxShape&) { return std::string("box"); },
                        [](const CylinderShape&) { return std::string("cylinder"); },
                        [](const SheetShape&) { return std::string("sheet"); },
                        [](const RodShape&) { return std::string("rod"); },
                    },
                    shape);
}

int sheet_normal_axis(const SheetShape& sheet) {
  const Vec3 extent = (sheet.max - sheet.min).cwiseAbs();
  const double flat = kGeometryRelativeTolerance * extent.norm();
  int normal = -1, zeros = 0;
  for (int a = 0; a < 3; ++a) {
    if (extent[a] <= flat) {
      normal = a;
      ++zeros;
    }
  }
  if (zeros != 1 || !extent.allFinite()) {
    throw std::invalid_argument("sheet: the rectangle must have exactly one zero extent (its normal)");
  }
  return normal;
}

void cylinder_basis(const CylinderShape& cylinder, Vec3& e, Vec3& u, Vec3& v) {
  if (cylinder.axis < 0 || cylinder.axis > 2) throw std::invalid_argument("cylinder: axis must be 0, 1 or 2");
  e = Vec3::Unit(cylinder.axis);
  u = Vec3::Unit((cylinder.axis + 1) % 3);  // cyclic order: u x v = e
  v = Vec3::Unit((cylinder.axis + 2) % 3);
}

void rod_basis(const RodShape& rod, Vec3& e, Vec3& u, Vec3& v) {
  const Vec3 d = rod.to - rod.from;
  if (!(d.norm() > 0.0)) throw std::invalid_argument("rod: its ends must be distinct");
  e = d.normalized();
  // Complete with the world axis least aligned with e, orthogonalised.
  Eigen::Index least = 0;
  e.cwiseAbs().minCoeff(&least);
  u = (Vec3::Unit(least) - e[least] * e).normalized();
  v = e.cross(u);
}

void validate_primitive(const Primitive& shape) {
  std::visit(Overloaded{
                 [](const BoxShape& b) {
                   if (!(b.max - b.min).allFinite() || !((b.max - b.min).array() > 0.0).all()) {
                     throw std::invalid_argument("box: max must exceed min along every axis");
                   }
                 },
                 [](const CylinderShape& c) {
                   Vec3 e, u, v;
                   cylinder_basis(c, e, u, v);
                   if (!positive(c.radius) || !positive(c.length) || !c.origin.allFinite()) {
                     throw std::invalid_argument("cylinder: radius and length must be positive");
                   }
                 },
                 [](const SheetShape& s) {
                   sheet_normal_axis(s);
                   if (!positive(s.thickness)) throw std::invalid_argument("sheet: thickness must be positive");
                 },
                 [](const RodShape& r) {
                   Vec3 e, u, v;
                   rod_basis(r, e, u, v);
                   if (!positive(r.area)) throw std::invalid_argument("rod: cross-section area must be positive");
                 },
             },
             shape);
}

}  // namespace fascia
