#include "fascia/geometry/gap_region.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "fascia/math/overloaded.hpp"

namespace fascia {

namespace {

/// Signed distance to an axis-aligned box of centre c and half extents e.
double box_distance(const Vec3& c, const Vec3& e, const Vec3& p) {
  const Vec3 q = (p - c).cwiseAbs() - e;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

}  // namespace

double signed_distance(const Primitive& shape, const Vec3& p) {
  return std::visit(
      Overloaded{
          [&](const BoxShape& b) { return box_distance(0.5 * (b.min + b.max), 0.5 * (b.max - b.min), p); },
          [&](const CylinderShape& c) {
            Vec3 e, u, v;
            cylinder_basis(c, e, u, v);
            const Vec3 d = p - c.origin;
            const double t = d.dot(e);
            // 2-D box in (radial, axial) with half extents (R, L/2) centred at (0, L/2).
            const double qr = (d - t * e).norm() - c.radius, qa = std::abs(t - 0.5 * c.length) - 0.5 * c.length;
            return std::hypot(std::max(qr, 0.0), std::max(qa, 0.0)) + std::min(std::max(qr, qa), 0.0);
          },
          [&](const SheetShape& s) {
            const Vec3 lo = s.min.cwiseMin(s.max), hi = s.min.cwiseMax(s.max);
            return (p - p.cwiseMax(lo).cwiseMin(hi)).norm();
          },
          [&](const RodShape& r) {
            const Vec3 a = r.to - r.from;
            const double t = std::clamp((p - r.from).dot(a) / a.squaredNorm(), 0.0, 1.0);
            return (p - (r.from + t * a)).norm();
          },
      },
      shape);
}

GapBody::GapBody(Primitive shape) : shape_(std::move(shape)) { validate_primitive(*shape_); }

GapBody::GapBody(TriangleMesh surface) {
  validate_triangle_mesh(surface);
  try {
    TriangleMesh oriented = surface;
    orient_outward(oriented);
    surface = std::move(oriented);
  } catch (const std::invalid_argument&) {
    // An open (or non-manifold) surface: no inside, distances only.
  }
  surface_ = std::make_shared<const SurfaceQuery>(std::move(surface));
}

bool GapBody::has_inside() const {
  if (shape_) return std::holds_alternative<BoxShape>(*shape_) || std::holds_alternative<CylinderShape>(*shape_);
  return surface_->closed();
}

double GapBody::signed_distance(const Vec3& p) const {
  if (shape_) return fascia::signed_distance(*shape_, p);
  const double d = surface_->distance(p);
  return surface_->closed() && surface_->is_inside(p) ? -d : d;
}

bool GapBody::in_shell(const Vec3& p, double d, double tol) const {
  if (shape_) {
    const double s = fascia::signed_distance(*shape_, p);
    return s >= -tol && s <= d + tol;
  }
  // The bounded distance first: most lattice points are far from one of the two surfaces.
  const double s = surface_->distance_within(p, d + tol);
  if (s > d + tol) return false;
  if (s <= tol || !surface_->closed()) return true;
  return !surface_->is_inside(p);
}

void GapBody::bounds(Vec3& lo, Vec3& hi) const {
  if (shape_) {
    bounding_box(*shape_, lo, hi);
    return;
  }
  lo = surface_->box().min;
  hi = surface_->box().max;
}

double GapBody::size() const {
  Vec3 lo, hi;
  bounds(lo, hi);
  return (hi - lo).norm();
}

GapRegion::GapRegion(GapBody a, GapBody b, double distance)
    : a_(std::move(a)), b_(std::move(b)), distance_(distance),
      tolerance_(kGeometryRelativeTolerance * std::max(a_.size(), b_.size())) {}

bool GapRegion::contains(const Vec3& p) const {
  return a_.in_shell(p, distance_, tolerance_) && b_.in_shell(p, distance_, tolerance_);
}

SamplingDomain gap_domain(const GapBody& a, const GapBody& b, double distance) {
  if (!(distance > 0.0) || !std::isfinite(distance)) throw std::invalid_argument("between: the distance must be positive");
  Vec3 lo_a, hi_a, lo_b, hi_b;
  a.bounds(lo_a, hi_a);
  b.bounds(lo_b, hi_b);
  const Vec3 lo = (lo_a.array() - distance).max(lo_b.array() - distance).matrix();
  const Vec3 hi = (hi_a.array() + distance).min(hi_b.array() + distance).matrix();
  if (!((hi - lo).minCoeff() > 0.0))
    throw std::invalid_argument("between: the two bodies are farther apart than twice the distance: the gap is empty");
  SamplingDomain d;
  d.dimension = 3;
  d.origin = lo;
  d.extent = {hi.x() - lo.x(), hi.y() - lo.y(), hi.z() - lo.z()};
  d.region = std::make_shared<GapRegion>(a, b, distance);
  return d;
}

SamplingDomain gap_domain(const Primitive& a, const Primitive& b, double distance) {
  if (!(distance > 0.0) || !std::isfinite(distance)) throw std::invalid_argument("between: the distance must be positive");
  return gap_domain(GapBody(a), GapBody(b), distance);
}

}  // namespace fascia
