#include "fascia/shape/affine_hull.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace fascia {

AffineHull affine_hull(const std::vector<Vec3>& points, double relative_tolerance) {
  if (points.empty()) throw std::invalid_argument("affine hull: empty point cloud");
  AffineHull hull;
  Vec3 centroid = Vec3::Zero();
  for (const Vec3& x : points) centroid += x;
  centroid /= static_cast<double>(points.size());
  hull.origin = centroid;

  Mat3 covariance = Mat3::Zero();
  for (const Vec3& x : points) covariance += (x - centroid) * (x - centroid).transpose();
  covariance /= static_cast<double>(points.size());

  const Eigen::SelfAdjointEigenSolver<Mat3> eigen(covariance);
  const Vec3 lambda = eigen.eigenvalues();  // ascending
  const double largest = std::sqrt(std::max(lambda[2], 0.0));
  if (!(largest > 0.0)) return hull;  // all points coincide: dimension 0
  for (int k = 2; k >= 0; --k) {
    if (std::sqrt(std::max(lambda[k], 0.0)) > relative_tolerance * largest) {
      hull.basis.col(hull.dimension++) = eigen.eigenvectors().col(k);
    }
  }
  if (hull.dimension == 3) {
    hull.basis = Mat3::Identity();  // full space: keep coordinates and projector exact
  }
  hull.projector = hull.basis * hull.basis.transpose();
  if (hull.dimension == 3) hull.projector = Mat3::Identity();
  return hull;
}

double typical_spacing(const AffineHull& hull, const std::vector<Vec3>& points) {
  if (hull.dimension == 0 || points.empty()) return 1.0;
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max());
  Vec3 hi = -lo;
  for (const Vec3& x : points) {
    const Vec3 y = hull.coordinates(x);
    lo = lo.cwiseMin(y);
    hi = hi.cwiseMax(y);
  }
  double measure = 1.0;
  double largest = 0.0;
  for (int k = 0; k < hull.dimension; ++k) {
    measure *= hi[k] - lo[k];
    largest = std::max(largest, hi[k] - lo[k]);
  }
  const double n = static_cast<double>(points.size());
  if (!(measure > 0.0)) return largest / n;
  return std::pow(measure / n, 1.0 / hull.dimension);
}

}  // namespace fascia
