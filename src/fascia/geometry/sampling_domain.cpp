#include "fascia/geometry/sampling_domain.hpp"

#include <stdexcept>

namespace fascia {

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
