#include "fascia/geometry/gap_region.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fascia {

namespace {

template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

/// Signed distance to an axis-aligned box of centre c and half extents e.
double box_distance(const Vec3& c, const Vec3& e, const Vec3& p) {
  const Vec3 q = (p - c).cwiseAbs() - e;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

double size_of(const Primitive& shape) {
  Vec3 lo, hi;
  bounding_box(shape, lo, hi);
  return (hi - lo).norm();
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

GapRegion::GapRegion(Primitive a, Primitive b, double distance)
    : a_(std::move(a)), b_(std::move(b)), distance_(distance),
      tolerance_(kGeometryRelativeTolerance * std::max(size_of(a_), size_of(b_))) {}

bool GapRegion::contains(const Vec3& p) const {
  const double da = signed_distance(a_, p), db = signed_distance(b_, p);
  return da >= -tolerance_ && db >= -tolerance_ && da <= distance_ + tolerance_ && db <= distance_ + tolerance_;
}

SamplingDomain gap_domain(const Primitive& a, const Primitive& b, double distance) {
  if (!(distance > 0.0) || !std::isfinite(distance)) throw std::invalid_argument("between: the distance must be positive");
  validate_primitive(a);
  validate_primitive(b);
  Vec3 lo_a, hi_a, lo_b, hi_b;
  bounding_box(a, lo_a, hi_a);
  bounding_box(b, lo_b, hi_b);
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

}  // namespace fascia
