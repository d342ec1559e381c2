#pragma once
/// @file
/// The affine hull of a point cloud (a point, a line, a plane or space), found by principal
/// component analysis. Radial shape functions measure distances in it, so that the gradients of
/// collinear or coplanar frame clouds lie along their line or in their plane (SPEC section 6).

#include <vector>

#include "fascia/math/types.hpp"

namespace fascia {

/// Relative tolerance on the standard deviations of a cloud along its principal directions: a
/// direction whose deviation is below this fraction of the largest one is flat. Round-off on
/// coplanar or collinear input is ~1e-16 relative; genuinely thin clouds are far above 1e-8.
inline constexpr double kAffineHullTolerance = 1e-8;

/// Affine subspace \f$\{c + B y\}\f$ spanned by a cloud, with orthonormal directions B.
struct AffineHull {
  Vec3 origin = Vec3::Zero();     ///< centroid c of the cloud
  int dimension = 0;              ///< 0 point, 1 line, 2 plane, 3 space
  Mat3 basis = Mat3::Zero();      ///< first `dimension` columns orthonormal, the others zero
  Mat3 projector = Mat3::Zero();  ///< \f$P = B B^T\f$ (exactly I in space, 0 for a point)

  /// Hull coordinates \f$y = B^T (p - c)\f$; the components past `dimension` are 0.
  Vec3 coordinates(const Vec3& p) const { return basis.transpose() * (p - origin); }
  /// World vector of a difference of hull coordinates: \f$B\,\Delta y\f$.
  Vec3 to_world(const Vec3& dy) const { return basis * dy; }
};

/// PCA of the cloud: eigen-decomposition of the covariance \f$C = \frac1n \sum (x - c)(x - c)^T\f$;
/// the kept directions are the eigenvectors whose deviation \f$\sqrt{\lambda}\f$ exceeds
/// `relative_tolerance` times the largest one, in decreasing order. Throws on an empty cloud.
AffineHull affine_hull(const std::vector<Vec3>& points, double relative_tolerance = kAffineHullTolerance);

/// Typical spacing of the cloud in its hull: \f$(\prod_k e_k / n)^{1/d}\f$ with \f$e_k\f$ the
/// extents of the hull coordinates (1 for a hull of dimension 0).
double typical_spacing(const AffineHull& hull, const std::vector<Vec3>& points);

}  // namespace fascia
