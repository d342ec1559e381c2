#pragma once
/// @file
/// A region of rest space to sample (connective tissue, SPEC section 5.3): an abstract inside
/// test over a d-dimensional parameter box \f$x(u) = o + \sum_{k<d} u_k a_k\f$,
/// \f$u_k \in [0, L_k]\f$ with orthonormal axes \f$a_k\f$ (d = 3 a volume, 2 a sheet's
/// mid-surface, 1 a rod's axis). Any closed surface with an inside test (a primitive, a
/// triangle mesh, the space between two organs) plugs in through `Region`.

#include <array>
#include <memory>
#include <optional>

#include "fascia/geometry/primitive.hpp"
#include "fascia/math/types.hpp"

namespace fascia {

/// Abstract inside test of a region of rest space.
class Region {
 public:
  virtual ~Region() = default;
  /// True if p lies in the region (boundary included).
  virtual bool contains(const Vec3& p) const = 0;
};

/// What a sampler needs: the parameter box, the inside test and the measures.
struct SamplingDomain {
  int dimension = 3;                    ///< 1, 2 or 3
  Vec3 origin = Vec3::Zero();           ///< o
  std::array<Vec3, 3> axis = {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};  ///< a_k, orthonormal
  std::array<double, 3> extent = {1.0, 1.0, 1.0};  ///< L_k (the first `dimension` used)
  std::shared_ptr<const Region> region;  ///< inside test; null: the whole parameter box
  /// Exact d-dimensional measure of the region (volume, area, length) when known (primitives);
  /// otherwise the volume estimator uses the lattice's own measure.
  std::optional<double> measure;
  /// Volume per unit of d-dimensional measure: 1 (volume), thickness (sheet), area (rod).
  double measure_factor = 1.0;

  /// World position of parameter u.
  Vec3 point(const Vec3& u) const {
    Vec3 x = origin;
    for (int k = 0; k < dimension; ++k) x += u[k] * axis[static_cast<size_t>(k)];
    return x;
  }
  bool contains(const Vec3& p) const { return !region || region->contains(p); }
};

/// True if p lies in the domain or within about tol of it: in its parameter box inflated by tol
/// (for sheets and rods, off-plane or off-axis by less than tol) and inside the region, or inside
/// it once moved by tol along one of the domain's axes (a cheap dilation of the inside test).
bool near_domain(const SamplingDomain& domain, const Vec3& p, double tol);

/// The domain of a primitive: a box or cylinder (d = 3, cylinder through its inside test), a
/// sheet's mid-surface rectangle (d = 2, factor = thickness), a rod's axis (d = 1, factor =
/// area); measure exact. Throws std::invalid_argument on a malformed primitive.
SamplingDomain primitive_domain(const Primitive& shape);

/// The primitive's inside test (fascia::contains) as a Region.
std::shared_ptr<const Region> primitive_region(const Primitive& shape);

}  // namespace fascia
