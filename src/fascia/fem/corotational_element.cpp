#include "fascia/fem/corotational_element.hpp"

#include "fascia/math/polar_decomposition.hpp"
#include "fascia/math/rotation.hpp"

namespace fascia {

namespace {

using Mat3N = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, 3 * kMaxElementNodes>;

/// Offsets from the centroid: rest \f$X_a - X_c\f$ and displacement \f$u_a - u_c\f$.
void centred(const Vec3* rest, const Vec3* u, int n, std::array<Vec3, kMaxElementNodes>& dX,
             std::array<Vec3, kMaxElementNodes>& du) {
  Vec3 Xc = Vec3::Zero(), uc = Vec3::Zero();
  for (int a = 0; a < n; ++a) {
    Xc += rest[a];
    uc += u[a];
  }
  Xc /= n;
  uc /= n;
  for (int a = 0; a < n; ++a) {
    dX[a] = rest[a] - Xc;
    du[a] = u[a] - uc;
  }
}

/// Exact Hessian including the derivative of R (see the header).
ElementMatrix rotation_aware_hessian(const FemElementData& data, const PolarDecomposition& p,
                                     const std::array<Vec3, kMaxElementNodes>& y, const ElementVector& f,
                                     const Vec3& z) {
  const int n = data.nodes;
  const Mat3& R = p.R;
  const Mat3 Rt = R.transpose();
  const Mat3& Minv = p.spin_inverse;
  Mat3N Omega(3, 3 * n);
  for (int b = 0; b < n; ++b) Omega.middleCols<3>(3 * b) = Minv * skew(data.centre_gradient[b]) * Rt;
  ElementMatrix D = ElementMatrix::Zero(3 * n, 3 * n);
  for (int a = 0; a < n; ++a) {
    D.block<3, 3>(3 * a, 3 * a) = Rt;
    D.middleRows<3>(3 * a).noalias() += skew(y[a]) * Omega;
  }
  const ElementMatrix KD = data.linear_stiffness * D;
  Mat3N dm = Mat3N::Zero(3, 3 * n);
  for (int a = 0; a < n; ++a) {
    dm.noalias() -= skew(y[a]) * KD.middleRows<3>(3 * a);
    dm.noalias() += skew(f.segment<3>(3 * a)) * D.middleRows<3>(3 * a);
  }
  Mat3N dMz(3, 3 * n);
  for (int b = 0; b < n; ++b) {
    const Vec3& c = data.centre_gradient[b];
    dMz.middleCols<3>(3 * b) = z * (R * c).transpose() - c.dot(z) * Rt;
  }
  dMz.noalias() -= skew(p.S * z) * Omega;
  const Mat3N Z = Minv * (dm - dMz);
  ElementMatrix Hs(3 * n, 3 * n);
  for (int b = 0; b < n; ++b) {
    const Vec3& c = data.centre_gradient[b];
    const Vec3 h = f.segment<3>(3 * b) + z.cross(c);
    Hs.middleRows<3>(3 * b) = R * (KD.middleRows<3>(3 * b) - skew(h) * Omega - skew(c) * Z);
  }
  return 0.5 * (Hs + Hs.transpose());
}

/// The closed form of a linear tetrahedron of an isotropic law (see the header). With
/// \f$E = S - I\f$ and \f$\sigma V = \lambda V\, \mathrm{tr}(E)\, I + 2 \mu V E\f$: energy
/// \f$\sigma V : E / 2\f$; gradient \f$R\, \sigma V c_b\f$ (here \f$f_b = \sigma V c_b\f$ and
/// \f$m = \sum_a f_a \times y_a\f$ is the axial vector of \f$\sigma V S\f$, symmetric since
/// \f$\sigma\f$ is a polynomial in S, so z = 0). Material Hessian
/// \f$R K_{ab} R^T = \lambda V\, r_a r_b^T + \mu V\, (r_b r_a^T + (c_a \cdot c_b) I)\f$,
/// \f$r_a = R c_a\f$. Exact Hessian, from \f$P = 2\mu (F - R) + \lambda\,\mathrm{tr}(E) R\f$,
/// \f$dR = R [\omega]_\times\f$, \f$\omega = M^{-1} (c_b \times R^T e_j)\f$ for \f$dF = e_j c_b^T\f$
/// and \f$\mathrm{tr}(dS) = \mathrm{tr}(R^T dF)\f$:
/// \f$H_{ab} = 2\mu V (c_a \cdot c_b) I + \lambda V r_a r_b^T - (2\mu V - \lambda V \mathrm{tr} E)\, Q_a M^{-1} Q_b^T\f$,
/// \f$Q_a = R [c_a]_\times\f$ (at rest \f$M^{-1} = I/2\f$ and it is \f$K_{ab}\f$). The general kernel
/// gives the same to round-off (tests), at several times the cost.
ElementEvaluation isotropic_tetrahedron(const FemElementData& data, const PolarDecomposition& p,
                                        const ElementRequest& request) {
  const Mat3 E = p.S - Mat3::Identity();
  const Mat3 sigma_volume = data.lambda_volume * E.trace() * Mat3::Identity() + 2.0 * data.mu_volume * E;
  ElementEvaluation out;
  out.energy = 0.5 * sigma_volume.cwiseProduct(E).sum();
  if (request.gradient) {
    const Mat3 R_sigma = p.R * sigma_volume;
    out.gradient.resize(12);
    for (int b = 0; b < 4; ++b) out.gradient.segment<3>(3 * b) = R_sigma * data.centre_gradient[b];
  }
  if (!request.hessian) return out;
  std::array<Vec3, 4> r;
  for (int a = 0; a < 4; ++a) r[a] = p.R * data.centre_gradient[a];
  std::array<Mat3, 4> Q, QM;
  const double rotation_scale = 2.0 * data.mu_volume - data.lambda_volume * E.trace();
  if (request.geometric)
    for (int a = 0; a < 4; ++a) {
      Q[a] = p.R * skew(data.centre_gradient[a]);
      QM[a] = rotation_scale * Q[a] * p.spin_inverse;
    }
  out.hessian.resize(12, 12);
  for (int a = 0; a < 4; ++a)
    for (int b = a; b < 4; ++b) {
      const double cc = data.centre_gradient[a].dot(data.centre_gradient[b]);
      Mat3 block;
      if (request.geometric) {
        block.noalias() = data.lambda_volume * r[a] * r[b].transpose();
        block.noalias() -= QM[a] * Q[b].transpose();
        block.diagonal().array() += 2.0 * data.mu_volume * cc;
      } else {
        block.noalias() = data.lambda_volume * r[a] * r[b].transpose() + data.mu_volume * r[b] * r[a].transpose();
        block.diagonal().array() += data.mu_volume * cc;
      }
      out.hessian.block<3, 3>(3 * a, 3 * b) = block;
      if (b != a) out.hessian.block<3, 3>(3 * b, 3 * a) = block.transpose();
    }
  // The diagonal blocks of the exact Hessian are symmetric only to round-off; made exactly so.
  if (request.geometric)
    for (int a = 0; a < 4; ++a) {
      const Mat3 block = out.hessian.block<3, 3>(3 * a, 3 * a);
      out.hessian.block<3, 3>(3 * a, 3 * a) = 0.5 * (block + block.transpose());
    }
  return out;
}

}  // namespace

ElementEvaluation corotational_element(const FemElementData& data, const Vec3* rest, const Vec3* u,
                                       const ElementRequest& request) {
  const int n = data.nodes;
  Mat3 H = Mat3::Zero();
  for (int a = 0; a < n; ++a) H.noalias() += u[a] * data.centre_gradient[a].transpose();
  const PolarDecomposition p = polar_decomposition(Mat3::Identity() + H);
  if (data.isotropic_tetrahedron) return isotropic_tetrahedron(data, p, request);
  const Mat3 Rt = p.R.transpose();
  const Mat3 Rt_minus_I = Rt - Mat3::Identity();
  std::array<Vec3, kMaxElementNodes> dX{}, du{}, y{};
  centred(rest, u, n, dX, du);
  ElementVector d(3 * n);
  for (int a = 0; a < n; ++a) {
    d.segment<3>(3 * a) = Rt_minus_I * dX[a] + Rt * du[a];
    y[a] = dX[a] + d.segment<3>(3 * a);
  }
  const ElementVector f = data.linear_stiffness * d;
  ElementEvaluation out;
  out.energy = 0.5 * d.dot(f);
  if (!request.gradient && !request.hessian) return out;
  Vec3 m = Vec3::Zero();
  for (int a = 0; a < n; ++a) m += f.segment<3>(3 * a).cross(y[a]);
  const Vec3 z = p.spin_inverse * m;
  if (request.gradient) {
    out.gradient.resize(3 * n);
    for (int b = 0; b < n; ++b) out.gradient.segment<3>(3 * b) = p.R * (f.segment<3>(3 * b) + z.cross(data.centre_gradient[b]));
  }
  if (request.hessian) {
    if (request.geometric) {
      out.hessian = rotation_aware_hessian(data, p, y, f, z);
    } else {
      out.hessian.resize(3 * n, 3 * n);
      for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b)
          out.hessian.block<3, 3>(3 * a, 3 * b) = p.R * data.linear_stiffness.block<3, 3>(3 * a, 3 * b) * Rt;
    }
  }
  return out;
}

}  // namespace fascia
