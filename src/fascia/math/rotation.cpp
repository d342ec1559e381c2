#include "fascia/math/rotation.hpp"

#include <cmath>

namespace fascia {

Mat3 skew(const Vec3& v) {
  Mat3 m;
  m << 0.0, -v.z(), v.y(),
       v.z(), 0.0, -v.x(),
       -v.y(), v.x(), 0.0;
  return m;
}

Quat quat_from_rotation_vector(const Vec3& theta) {
  const double angle = theta.norm();
  const double half = 0.5 * angle;
  // sin(half)/angle, with its Taylor series near zero to keep full precision.
  const double s = angle < 1e-8 ? 0.5 - angle * angle / 48.0 : std::sin(half) / angle;
  return Quat(std::cos(half), s * theta.x(), s * theta.y(), s * theta.z());
}

Vec3 rotation_vector_from_quat(const Quat& q_in) {
  Quat q = q_in.normalized();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();  // shortest rotation, angle in [0, pi]
  const Vec3 v = q.vec();
  const double s = v.norm();
  if (s < 1e-12) return 2.0 * v / q.w();
  const double angle = 2.0 * std::atan2(s, q.w());
  return (angle / s) * v;
}

Quat apply_rotation_increment(const Quat& q, const Vec3& delta_theta) {
  return (quat_from_rotation_vector(delta_theta) * q).normalized();
}

Mat3 rotation_hessian_of_trace(const Mat3& T) {
  Mat3 h = 0.5 * (T + T.transpose());
  h.diagonal().array() -= T.trace();
  return h;
}

}  // namespace fascia
