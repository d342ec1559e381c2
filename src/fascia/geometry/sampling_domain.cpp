#include "fascia/geometry/sampling_domain.hpp"

#include <stdexcept>

namespace fascia {

namespace {

/// True if p is in the region or one of the 2d points p +- tol a_k is (a cheap dilation of the
/// inside test by tol along the region's axes).
bool near_region(const SamplingDomain& domain, const Vec3& p, double tol) {
  if (domain.contains(p)) return true;
  for (int k = 0; k < 3; ++k)
    for (double sign : {-1.0, 1.0})
      if (domain.contains(p + sign * tol * domain.axis[static_cast<size_t>(k)])) return true;
  return false;
}

/// True if p lies in the parameter box of the domain (inflated by tol); for sheets and rods
/// the off-plane or off-axis distance must be below tol too.
bool in_parameter_box(const SamplingDomain& domain, const Vec3& p, double tol) {
  const Vec3 d = p - domain.origin;
  for (int k = 0; k < 3; ++k) {
    const double u = d.dot(domain.axis[static_cast<size_t>(k)]);
    const double hi = k < domain.dimension ? domain.extent[static_cast<size_t>(k)] : 0.0;
    if (u < -tol || u > hi + tol) return false;
  }
  return true;
}

}  // namespace

bool near_domain(const SamplingDomain& domain, const Vec3& p, double tol) {
  return in_parameter_box(domain, p, tol) && near_region(domain, p, tol);
}

namespace {

class PrimitiveRegion final : public Region {
 public:
  explicit PrimitiveRegion(Primitive shape) : shape_(std::move(shape)) {}
  bool contains(const Vec3& p) const override { return fascia::contains(shape_, p); }

 private:
  Primitive shape_;
};

}  // namespace

std::shared_ptr<const Region> primitive_region(const Primitive& shape) {
  return std::make_shared<PrimitiveRegion>(shape);
}

SamplingDomain primitive_domain(const Primitive& shape) {
  validate_primitive(shape);
  SamplingDomain d;
  d.dimension = dimension(shape);
  d.measure = volume(shape) / measure_factor(shape);
  d.measure_factor = measure_factor(shape);
  if (const auto* rod = std::get_if<RodShape>(&shape)) {
    Vec3 e, u, v;
    rod_basis(*rod, e, u, v);
    d.origin = rod->from;
    d.axis = {e, u, v};
    d.extent = {(rod->to - rod->from).norm(), 0.0, 0.0};
    return d;  // every parameter of the segment is inside: no test needed
  }
  Vec3 lo, hi;
  bounding_box(shape, lo, hi);
  if (std::holds_alternative<CylinderShape>(shape)) d.region = primitive_region(shape);
  d.origin = lo;
  if (const auto* sheet = std::get_if<SheetShape>(&shape)) {
    const int n = sheet_normal_axis(*sheet);
    int k = 0;
    for (int a = 0; a < 3; ++a)
      if (a != n) {
        d.axis[static_cast<size_t>(k)] = Vec3::Unit(a);
        d.extent[static_cast<size_t>(k++)] = hi[a] - lo[a];
      }
    d.axis[2] = Vec3::Unit(n);
    d.extent[2] = 0.0;
    return d;
  }
  for (int a = 0; a < 3; ++a) d.extent[static_cast<size_t>(a)] = hi[a] - lo[a];
  return d;
}

}  // namespace fascia
