#pragma once
/// @file
/// The gap between two bodies (a tissue's `region: {between: {bodies: [a, b], distance: d}}`):
/// the points outside both bodies (their surface included) within distance d of both surfaces,
/// \f$\{p : 0 \le \phi_a(p) \le d,\ 0 \le \phi_b(p) \le d\}\f$ with \f$\phi\f$ the signed
/// distance to a body (negative inside; for a sheet or a rod the distance to its mid-surface or
/// axis). Bodies are given by their primitives.

#include "fascia/geometry/sampling_domain.hpp"

namespace fascia {

/// Signed distance from p to the primitive's surface: negative inside a box or a cylinder; for a
/// sheet or a rod, the (unsigned) distance to its rectangle or segment.
double signed_distance(const Primitive& shape, const Vec3& p);

class GapRegion final : public Region {
 public:
  GapRegion(Primitive a, Primitive b, double distance);
  bool contains(const Vec3& p) const override;

 private:
  Primitive a_, b_;
  double distance_;
  double tolerance_;  ///< round-off allowance on the surfaces (relative to the bodies' size)
};

/// The sampling domain of the gap: the intersection of the two bounding boxes grown by d, the
/// GapRegion as inside test, the lattice measure (no exact one). Throws std::invalid_argument if
/// d is not positive or the grown boxes do not meet.
SamplingDomain gap_domain(const Primitive& a, const Primitive& b, double distance);

}  // namespace fascia
