#include "fascia/forces/frame_kinematics.hpp"

#include "fascia/math/rotation.hpp"
#include "fascia/model/model.hpp"
#include "fascia/model/state.hpp"

namespace fascia {

void FrameRotations::update(const Model& model, const State& state) {
  const int n = state.frame_count();
  rotation.resize(n);
  relative.resize(n);
  for (int i = 0; i < n; ++i) {
    rotation[i] = state.orientation[i].toRotationMatrix();
    relative[i] = rotation[i] * model.rest_orientation[i].toRotationMatrix().transpose();
  }
}

Vec3 skinned_position(const SkinningTable& t, int s, const State& state, const FrameRotations& r) {
  Vec3 p = Vec3::Zero();
  for (int e = t.begin(s); e < t.end(s); ++e)
    p += t.weight[e] * (state.position[t.frame[e]] + lever_arm(t, e, r));
  return p;
}

Mat3 deformation_gradient(const SkinningTable& t, int s, const State& state, const FrameRotations& r) {
  Mat3 F = Mat3::Zero();
  for (int e = t.begin(s); e < t.end(s); ++e) {
    const int i = t.frame[e];
    F.noalias() += (state.position[i] + lever_arm(t, e, r)) * t.gradient[e].transpose();
    F.noalias() += t.weight[e] * r.relative[i];
  }
  return F;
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
  const Vec3 Qg = Q * g;
  Vec3 spin = Vec3::Zero();
  for (int j = 0; j < 3; ++j) spin += C.col(j).cross(Q.col(j));
  Vec6 out;
  out.head<3>() = Qg;
  out.tail<3>() = a.cross(Qg) + w * spin;
  return out;
}

Eigen::Matrix<double, 3, 6> point_jacobian(const Vec3& a, double w) {
  Eigen::Matrix<double, 3, 6> J;
  J.leftCols<3>() = w * Mat3::Identity();
  J.rightCols<3>() = -w * skew(a);
  return J;
}

}  // namespace fascia
