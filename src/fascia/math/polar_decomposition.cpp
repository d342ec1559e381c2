#include "fascia/math/polar_decomposition.hpp"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace fascia {

Vec3 vee(const Mat3& W) {
  return 0.5 * Vec3(W(2, 1) - W(1, 2), W(0, 2) - W(2, 0), W(1, 0) - W(0, 1));
}

namespace {

/// \f$\det(X)\, X^{-T}\f$: the cofactor matrix of X.
Mat3 cofactor(const Mat3& X) {
  Mat3 C;
  C.col(0) = X.col(1).cross(X.col(2));
  C.col(1) = X.col(2).cross(X.col(0));
  C.col(2) = X.col(0).cross(X.col(1));
  return C;
}

/// The rotation factor by Higham's scaled Newton iteration \f$X \leftarrow (\gamma X + X^{-T}/\gamma)/2\f$
/// (Higham, "Computing the polar decomposition, with applications", 1986), which converges
/// quadratically to the orthogonal factor of F from any nonsingular F; Frobenius-norm scaling
/// \f$\gamma = (\|X^{-1}\| / \|X\|)^{1/2}\f$ until the update is below 1e-2. False (and R
/// untouched) when \f$\det F \le 0\f$ (the orthogonal factor is then a reflection), when F's
/// condition number exceeds kNewtonConditionLimit (the first inverse loses digits: at 1e12 the
/// factor was off by 1e-11, against 1e-16 for the SVD), or when the iteration does not settle at
/// round-off in 30 steps.
constexpr double kNewtonConditionLimit = 1e4;

bool rotation_by_newton(const Mat3& F, Mat3& R) {
  constexpr double kConditionLimitSquared = kNewtonConditionLimit * kNewtonConditionLimit;
  Mat3 X = F;
  bool scaled = true;
  for (int k = 0; k < 30; ++k) {
    const Mat3 C = cofactor(X);
    const double det = X.col(0).dot(C.col(0));
    if (!(det > 0.0) || !std::isfinite(det)) return false;
    const Mat3 inverse_transpose = C / det;
    double gamma = 1.0;
    if (scaled) {  // norms squared, compared squared: two square roots an iteration fewer
      const double inverse_norm2 = inverse_transpose.squaredNorm(), norm2 = X.squaredNorm();
      if (k == 0 && !(inverse_norm2 * norm2 <= kConditionLimitSquared)) return false;
      gamma = std::sqrt(std::sqrt(inverse_norm2 / norm2));
    }
    const Mat3 next = 0.5 * (gamma * X + inverse_transpose / gamma);
    const double change2 = (next - X).squaredNorm();
    X = next;
    if (change2 < 1e-4) scaled = false;  // change below 1e-2
    // The change is the error of the last iterate; the new one's error is about its square.
    if (change2 < 1e-18) {  // change below 1e-9
      R = X;
      return true;
    }
  }
  return false;
}

/// The rotation factor by SVD, \f$R = U V^T\f$, with the sign of the smallest singular direction
/// flipped when \f$\det F < 0\f$ (R stays a proper rotation).
Mat3 rotation_by_svd(const Mat3& F) {
  const Eigen::JacobiSVD<Mat3> svd(F, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Mat3 U = svd.matrixU();
  const Mat3 V = svd.matrixV();
  if ((U * V.transpose()).determinant() < 0.0) U.col(2) = -U.col(2);  // smallest singular value
  return U * V.transpose();
}

}  // namespace

PolarDecomposition polar_decomposition(const Mat3& F) {
  PolarDecomposition p;
  if (!rotation_by_newton(F, p.R)) p.R = rotation_by_svd(F);
  const Mat3 S = p.R.transpose() * F;
  p.S = 0.5 * (S + S.transpose());
  const Mat3 M = p.S.trace() * Mat3::Identity() - p.S;
  const double scale = std::max(p.S.norm(), std::numeric_limits<double>::min());
  if (!(std::abs(M.determinant()) > 1e-12 * scale * scale * scale))
    throw std::domain_error("polar decomposition: element inverted to a singular rotation (tr(S) I - S singular)");
  p.spin_inverse = M.inverse();
  return p;
}

Vec3 polar_rotation_rate(const PolarDecomposition& p, const Mat3& dF) {
  const Mat3 A = p.R.transpose() * dF;
  return p.spin_inverse * (2.0 * vee(A));  // vee(A - A^T) = 2 vee(A)
}

}  // namespace fascia
