#pragma once
/// @file
/// The gap between two bodies (a tissue's `region: {between: {bodies: [a, b], distance: d}}`):
/// the points outside both bodies (their surface included) within distance d of both surfaces,
/// \f$\{p : 0 \le \phi_a(p) \le d,\ 0 \le \phi_b(p) \le d\}\f$ with \f$\phi\f$ the signed
/// distance to a body (negative inside; for a sheet or a rod the distance to its mid-surface or
/// axis). A body is given by its primitive or by a triangle surface (a shell's mid-surface, an
/// FEM mesh's boundary): inside a closed surface is SurfaceQuery::is_inside; an open surface has
/// no inside, only the distance condition.

#include <memory>
#include <optional>

#include "fascia/geometry/sampling_domain.hpp"
#include "fascia/mesh/triangle_mesh.hpp"

namespace fascia {

/// Signed distance from p to the primitive's surface: negative inside a box or a cylinder; for a
/// sheet or a rod, the (unsigned) distance to its rectangle or segment.
double signed_distance(const Primitive& shape, const Vec3& p);

/// One side of a gap: a primitive, or a triangle surface with its query (closed: it has an
/// inside; open: distances only).
class GapBody {
 public:
  explicit GapBody(Primitive shape);
  /// A surface: oriented outward (orient_outward, on a copy) when every edge joins exactly two
  /// triangles, so that is_inside applies; otherwise kept as an open surface. Throws
  /// std::invalid_argument for an invalid mesh (validate_triangle_mesh).
  explicit GapBody(TriangleMesh surface);

  /// Whether the body has an inside (a box, a cylinder, a closed surface).
  bool has_inside() const;
  /// Signed distance to the body (negative inside; unsigned for sheets, rods, open surfaces).
  double signed_distance(const Vec3& p) const;
  /// Whether p is outside the body (or on its surface, within tol) and within d + tol of it.
  bool in_shell(const Vec3& p, double d, double tol) const;
  void bounds(Vec3& lo, Vec3& hi) const;
  /// Bounding-box diagonal (m).
  double size() const;

 private:
  std::optional<Primitive> shape_;
  std::shared_ptr<const SurfaceQuery> surface_;
};

class GapRegion final : public Region {
 public:
  GapRegion(GapBody a, GapBody b, double distance);
  GapRegion(Primitive a, Primitive b, double distance) : GapRegion(GapBody(std::move(a)), GapBody(std::move(b)), distance) {}
  bool contains(const Vec3& p) const override;

 private:
  GapBody a_, b_;
  double distance_;
  double tolerance_;  ///< round-off allowance on the surfaces (relative to the bodies' size)
};

/// The sampling domain of the gap: the intersection of the two bounding boxes grown by d, the
/// GapRegion as inside test, the lattice measure (no exact one). Throws std::invalid_argument if
/// d is not positive or the grown boxes do not meet.
SamplingDomain gap_domain(const GapBody& a, const GapBody& b, double distance);
SamplingDomain gap_domain(const Primitive& a, const Primitive& b, double distance);

}  // namespace fascia
