#include "fascia/fem/element_data.hpp"

#include <optional>

namespace fascia {

std::string formulation_name(FemFormulation f) { return f == FemFormulation::Corotational ? "corotational" : "stvk"; }

Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 3 * kMaxElementNodes> strain_displacement(
    const std::array<Vec3, kMaxElementNodes>& g, int nodes) {
  Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 3 * kMaxElementNodes> B =
      Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 3 * kMaxElementNodes>::Zero(6, 3 * nodes);
  for (int a = 0; a < nodes; ++a) {
    const int c = 3 * a;
    B(0, c) = g[a].x();
    B(1, c + 1) = g[a].y();
    B(2, c + 2) = g[a].z();
    B(3, c) = g[a].y();  // 2 E12
    B(3, c + 1) = g[a].x();
    B(4, c + 1) = g[a].z();  // 2 E23
    B(4, c + 2) = g[a].y();
    B(5, c) = g[a].z();  // 2 E13
    B(5, c + 2) = g[a].x();
  }
  return B;
}

namespace {

/// The Lamé parameters of C (Voigt, engineering shears) if C is
/// \f$\lambda\,1 1^T + \mathrm{diag}(2\mu, 2\mu, 2\mu, \mu, \mu, \mu)\f$ to round-off; none otherwise.
std::optional<LameParameters> lame_form(const Mat6& C) {
  const double lambda = C(0, 1), mu = C(3, 3);
  Mat6 L = Mat6::Zero();
  L.topLeftCorner<3, 3>().setConstant(lambda);
  L.diagonal() << lambda + 2 * mu, lambda + 2 * mu, lambda + 2 * mu, mu, mu, mu;
  if (!((C - L).cwiseAbs().maxCoeff() <= 1e-14 * C.cwiseAbs().maxCoeff())) return std::nullopt;
  return LameParameters{lambda, mu};
}

}  // namespace

FemElementData prepare_element(ElementKind kind, FemFormulation formulation, const Vec3* nodes,
                               const ConstitutiveLaw& law) {
  FemElementData d;
  d.nodes = nodes_per_element(kind);
  for (const NaturalPoint& q : element_quadrature(kind)) {
    const ElementPointGeometry g = element_point_geometry(kind, nodes, q.xi);
    ElementQuadraturePoint p;
    p.weight = q.weight * g.det_j;
    p.gradient = g.gradient;
    d.volume += p.weight;
    const std::array<double, kMaxElementNodes> N = shape_values(kind, q.xi);
    for (int a = 0; a < d.nodes; ++a) d.lumped_volume[a] += p.weight * N[a];
    d.points.push_back(p);
  }
  d.centre_gradient = element_point_geometry(kind, nodes, element_centre(kind)).gradient;
  if (formulation == FemFormulation::Corotational) {
    const Mat6 C = law.tangent(Mat3::Zero());
    d.linear_stiffness = MatX::Zero(3 * d.nodes, 3 * d.nodes);
    for (const ElementQuadraturePoint& p : d.points) {
      const auto B = strain_displacement(p.gradient, d.nodes);
      d.linear_stiffness.noalias() += p.weight * B.transpose() * C * B;
    }
    d.linear_stiffness = 0.5 * (d.linear_stiffness + d.linear_stiffness.transpose()).eval();
    const std::optional<LameParameters> lame = lame_form(C);
    d.isotropic_tetrahedron = kind == ElementKind::Tet4 && lame;
    if (d.isotropic_tetrahedron) {
      d.lambda_volume = lame->lambda * d.volume;
      d.mu_volume = lame->mu * d.volume;
    }
  }
  return d;
}

}  // namespace fascia
