#include "fascia/forces/frame_kinematics.hpp"

#include "fascia/math/rotation.hpp"
#include "fascia/model/model.hpp"
#include "fascia/model/state.hpp"

namespace fascia {

namespace {
/// Frames from which their rotations are updated on threads.
constexpr int kThreadedFrames = 512;
}  // namespace

void FrameRotations::update(const Model& model, const State& state) {
  const int n = state.frame_count();
  const bool same_size = m_orientation.size() == static_cast<std::size_t>(n);
  rotation.resize(n);
  rest_rotation.resize(n);
  relative.resize(n);
  relative_minus_identity.resize(n);
  displacement.resize(n);
  m_orientation.resize(n);
  m_rest_orientation.resize(n);
#pragma omp parallel for schedule(static) if (n >= kThreadedFrames)
  for (int i = 0; i < n; ++i) {
    displacement[i] = state.displacement[i];
    const Quat& q_i = state.orientation[i];
    const Quat& rest_i = model.rest_orientation[i];
    if (same_size && q_i.coeffs() == m_orientation[i].coeffs() && rest_i.coeffs() == m_rest_orientation[i].coeffs())
      continue;
    m_orientation[i] = q_i;
    m_rest_orientation[i] = rest_i;
    rotation[i] = q_i.toRotationMatrix();
    rest_rotation[i] = rest_i.toRotationMatrix();
    relative[i] = rotation[i] * rest_rotation[i].transpose();
    // R(q) - I = 2 w [v]x + 2 [v]x^2 for the unit quaternion (w, v) of C_i: no cancellation.
    const Quat q = (q_i * rest_i.conjugate()).normalized();
    const Mat3 V = skew(q.vec());
    relative_minus_identity[i] = 2.0 * q.w() * V + 2.0 * V * V;
  }
}

Vec3 skinned_displacement(const SkinningTable& t, int s, const FrameRotations& r) {
  Vec3 u = Vec3::Zero();
  for (int e = t.begin(s); e < t.end(s); ++e) {
    const int i = t.frame[e];
    u += t.weight[e] * (r.displacement[i] + r.relative_minus_identity[i] * (r.rest_rotation[i] * t.local[e]));
  }
  return u;
}

Vec3 skinned_position(const SkinningTable& t, int s, const State& /*state*/, const FrameRotations& r) {
  // p = sum w (x + R l) = p_rest + sum w (u + (R - R_rest) l) for a partition of unity; the
  // general form keeps tables whose weights do not sum to one exact.
  Vec3 p = skinned_displacement(t, s, r);
  double weight_sum = 0.0;
  for (int e = t.begin(s); e < t.end(s); ++e) weight_sum += t.weight[e];
  // sum_i w_i (x_rest_i + R_rest_i l_i) = p_rest sum_i w_i.
  return p + weight_sum * t.rest_position[s];
}

Mat3 displacement_gradient(const SkinningTable& t, int s, const FrameRotations& r) {
  Mat3 H = Mat3::Zero();
  for (int e = t.begin(s); e < t.end(s); ++e) {
    const int i = t.frame[e];
    const Vec3 rest_lever = r.rest_rotation[i] * t.local[e];
    kernel::add_entry_displacement_gradient(r.displacement[i].data(), r.relative_minus_identity[i].data(),
                                            rest_lever.data(), t.gradient[e].data(), t.weight[e], H.data());
  }
  return H;
}

Mat3 deformation_gradient(const SkinningTable& t, int s, const State& /*state*/, const FrameRotations& r) {
  return Mat3::Identity() + displacement_gradient(t, s, r);
}

Mat96 deformation_gradient_jacobian(const Vec3& a, const Vec3& g, double w, const Mat3& C) {
  Mat96 B = Mat96::Zero();
  for (int d = 0; d < 3; ++d) {
    const Vec3 ed = Vec3::Unit(d);
    const Vec3 ed_cross_a = ed.cross(a);
    for (int j = 0; j < 3; ++j) {
      B(3 * j + d, d) = g[j];  // translation: dF = e_d g^T
      B.block<3, 1>(3 * j, 3 + d) = ed_cross_a * g[j] + w * ed.cross(C.col(j));
    }
  }
  return B;
}

Vec6 deformation_gradient_jacobian_transpose(const Vec3& a, const Vec3& g, double w, const Mat3& C,
                                             const Mat3& Q) {
  Vec6 out;
  kernel::entry_force(a.data(), g.data(), w, C.data(), Q.data(), 1.0, out.data());
  return out;
}

Eigen::Matrix<double, 3, 6> point_jacobian(const Vec3& a, double w) {
  Eigen::Matrix<double, 3, 6> J;
  J.leftCols<3>() = w * Mat3::Identity();
  J.rightCols<3>() = -w * skew(a);
  return J;
}

}  // namespace fascia
