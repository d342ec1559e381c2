#include "fascia/fem/stvk_element.hpp"

#include "fascia/material/green_strain.hpp"

namespace fascia {

Mat3 element_displacement_gradient(const ElementQuadraturePoint& q, const Vec3* u, int nodes) {
  Mat3 H = Mat3::Zero();
  for (int a = 0; a < nodes; ++a) H.noalias() += u[a] * q.gradient[a].transpose();
  return H;
}

ElementEvaluation stvk_element(const FemElementData& data, const ConstitutiveLaw& law, const Vec3* u,
                               const ElementRequest& request) {
  const int n = data.nodes;
  ElementEvaluation out;
  if (request.gradient) out.gradient = ElementVector::Zero(3 * n);
  if (request.hessian) out.hessian = ElementMatrix::Zero(3 * n, 3 * n);
  for (const ElementQuadraturePoint& q : data.points) {
    const Mat3 H = element_displacement_gradient(q, u, n);
    const Mat3 F = Mat3::Identity() + H;
    const Mat3 E = green_strain(H);
    out.energy += q.weight * law.energy(E);
    if (!request.gradient && !request.hessian) continue;
    const Mat3 S = law.stress(E);
    if (request.gradient) {
      const Mat3 P = F * S;
      for (int a = 0; a < n; ++a) out.gradient.segment<3>(3 * a).noalias() += q.weight * P * q.gradient[a];
    }
    if (!request.hessian) continue;
    // L G_b: the Voigt strain variation of dx_b (6 x 3); vec index of dF(k, j) is 3 j + k.
    const Mat69 L = strain_variation_map(F);
    Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 3 * kMaxElementNodes> LG(6, 3 * n);
    for (int b = 0; b < n; ++b) {
      Eigen::Matrix<double, 9, 3> G = Eigen::Matrix<double, 9, 3>::Zero();
      for (int j = 0; j < 3; ++j) G.block<3, 3>(3 * j, 0) = q.gradient[b][j] * Mat3::Identity();
      LG.middleCols<3>(3 * b) = L * G;
    }
    out.hessian.noalias() += q.weight * LG.transpose() * law.tangent(E) * LG;
    if (request.geometric)
      for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b)
          out.hessian.block<3, 3>(3 * a, 3 * b).diagonal().array() +=
              q.weight * q.gradient[a].dot(S * q.gradient[b]);
  }
  return out;
}

}  // namespace fascia
