/// @file
/// Element kernels: the polar decomposition and its derivative, energy, gradient and Hessian of
/// the corotational and total-Lagrangian StVK tetrahedra and hexahedra against central finite
/// differences at large rotations, zero force and energy under rigid motions, the tetrahedron's
/// closed form, and the linear stiffness at rest.

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <vector>

#include "fascia/fem/corotational_element.hpp"
#include "fascia/fem/stvk_element.hpp"
#include "fascia/math/polar_decomposition.hpp"
#include "fem/fem_test_support.hpp"
#include "util/finite_difference.hpp"
#include "util/tolerance.hpp"

namespace fascia {
namespace {

using test::relative_difference;

struct Case {
  ElementKind kind;
  FemFormulation formulation;
};

std::string case_name(const testing::TestParamInfo<Case>& info) {
  return element_kind_name(info.param.kind) + "_" + formulation_name(info.param.formulation);
}

class ElementTest : public testing::TestWithParam<Case> {
 protected:
  const SaintVenantKirchhoff law{1000.0, 0.3};
  int nodes() const { return nodes_per_element(GetParam().kind); }

  ElementEvaluation evaluate(const FemElementData& d, const std::array<Vec3, kMaxElementNodes>& X, const VecX& u,
                             bool gradient, bool hessian, bool geometric = true) const {
    std::array<Vec3, kMaxElementNodes> uu{};
    for (int a = 0; a < nodes(); ++a) uu[a] = u.segment<3>(3 * a);
    ElementRequest rq;
    rq.gradient = gradient;
    rq.hessian = hessian;
    rq.geometric = geometric;
    if (GetParam().formulation == FemFormulation::Corotational) return corotational_element(d, X.data(), uu.data(), rq);
    return stvk_element(d, law, uu.data(), rq);
  }
  static VecX flat(const std::array<Vec3, kMaxElementNodes>& u, int n) {
    VecX v(3 * n);
    for (int a = 0; a < n; ++a) v.segment<3>(3 * a) = u[a];
    return v;
  }
};

TEST_P(ElementTest, GradientAndHessianMatchFiniteDifferencesAtLargeRotations) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 4; ++trial) {
    const auto X = test::distorted_element(GetParam().kind, rng);
    const FemElementData d = prepare_element(GetParam().kind, GetParam().formulation, X.data(), law);
    const VecX u = flat(test::deformed_displacements(X, nodes(), 0.7 + 0.8 * trial, 0.1, 0.05, rng), nodes());
    const auto energy = [&](const VecX& v) { return evaluate(d, X, v, false, false).energy; };
    const auto gradient = [&](const VecX& v) { return VecX(evaluate(d, X, v, true, false).gradient); };
    const ElementEvaluation ev = evaluate(d, X, u, true, true);
    const VecX fd_g = test::fd_gradient(energy, u, 1e-6);
    EXPECT_LT(relative_difference(ev.gradient, fd_g), test::kFiniteDifferenceTolerance) << "trial " << trial;
    const MatX fd_h = test::fd_jacobian(gradient, u, 1e-6);
    EXPECT_LT(relative_difference(MatX(ev.hessian), fd_h), test::kFiniteDifferenceTolerance) << "trial " << trial;
    EXPECT_LT(relative_difference(MatX(ev.hessian), MatX(ev.hessian.transpose())), 1e-12);
  }
}

TEST_P(ElementTest, RigidMotionsGiveZeroEnergyAndForce) {
  std::mt19937 rng(11);
  const auto X = test::distorted_element(GetParam().kind, rng);
  const FemElementData d = prepare_element(GetParam().kind, GetParam().formulation, X.data(), law);
  const double force_scale = law.mu() * d.volume;  // N per m of displacement gradient
  for (double angle : {0.3, 1.5, 3.0}) {
    const VecX u = flat(test::deformed_displacements(X, nodes(), angle, 0.0, 0.0, rng), nodes());
    const ElementEvaluation ev = evaluate(d, X, u, true, false);
    EXPECT_LT(std::abs(ev.energy), 1e-20 * force_scale) << angle;  // J, at unit displacement scale
    EXPECT_LT(ev.gradient.norm(), test::kRoundoffTolerance * force_scale) << angle;
  }
}

TEST_P(ElementTest, HessianAtRestIsTheLinearStiffness) {
  std::mt19937 rng(3);
  const auto X = test::distorted_element(GetParam().kind, rng);
  const FemElementData d = prepare_element(GetParam().kind, FemFormulation::Corotational, X.data(), law);
  const FemElementData e = prepare_element(GetParam().kind, GetParam().formulation, X.data(), law);
  const VecX zero = VecX::Zero(3 * nodes());
  for (bool geometric : {true, false}) {
    const ElementEvaluation ev = evaluate(e, X, zero, true, true, geometric);
    EXPECT_LT(relative_difference(MatX(ev.hessian), MatX(d.linear_stiffness)), 1e-12);
    EXPECT_EQ(ev.gradient.norm(), 0.0);
  }
}

INSTANTIATE_TEST_SUITE_P(Elements, ElementTest,
                         testing::Values(Case{ElementKind::Tet4, FemFormulation::Corotational},
                                         Case{ElementKind::Hex8, FemFormulation::Corotational},
                                         Case{ElementKind::Tet4, FemFormulation::StVK},
                                         Case{ElementKind::Hex8, FemFormulation::StVK}),
                         case_name);

TEST(CorotationalElements, MaterialOnlyHessianIsSofasRotatedStiffness) {
  const SaintVenantKirchhoff law(1000.0, 0.3);
  for (ElementKind kind : {ElementKind::Tet4, ElementKind::Hex8}) {
    std::mt19937 rng(5);
    const int n = nodes_per_element(kind);
    const auto X = test::distorted_element(kind, rng);
    const FemElementData d = prepare_element(kind, FemFormulation::Corotational, X.data(), law);
    const auto u = test::deformed_displacements(X, n, 1.2, 0.0, 0.0, rng);  // rigid
    ElementRequest rq;
    rq.hessian = true;
    rq.geometric = false;
    const ElementEvaluation off = corotational_element(d, X.data(), u.data(), rq);
    rq.geometric = true;
    const ElementEvaluation exact = corotational_element(d, X.data(), u.data(), rq);
    // Under a rigid motion f = 0 and z = 0, so the rotation terms of the exact Hessian vanish
    // and both equal R K_e R^T.
    EXPECT_LT(relative_difference(MatX(off.hessian), MatX(exact.hessian)), 1e-10) << element_kind_name(kind);
    const Mat3 R = polar_decomposition(Mat3::Identity() + [&] {
                     Mat3 H = Mat3::Zero();
                     for (int a = 0; a < n; ++a) H += u[a] * d.centre_gradient[a].transpose();
                     return H;
                   }()).R;
    MatX rotated(3 * n, 3 * n);
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b) rotated.block<3, 3>(3 * a, 3 * b) = R * d.linear_stiffness.block<3, 3>(3 * a, 3 * b) * R.transpose();
    EXPECT_LT(relative_difference(MatX(off.hessian), rotated), 1e-12) << element_kind_name(kind);
  }
}

TEST(CorotationalTet, EnergyAndGradientAreTheClosedForm) {
  std::mt19937 rng(2);
  const SaintVenantKirchhoff law(2.0e5, 0.35);
  const auto X = test::distorted_element(ElementKind::Tet4, rng);
  const FemElementData d = prepare_element(ElementKind::Tet4, FemFormulation::Corotational, X.data(), law);
  const auto u = test::deformed_displacements(X, 4, 2.2, 0.15, 0.05, rng);
  ElementRequest rq;
  rq.gradient = true;
  const ElementEvaluation ev = corotational_element(d, X.data(), u.data(), rq);
  Mat3 F = Mat3::Identity();
  for (int a = 0; a < 4; ++a) F += u[a] * d.centre_gradient[a].transpose();
  const PolarDecomposition p = polar_decomposition(F);
  const Mat3 E = p.S - Mat3::Identity();
  const double mu = law.mu(), lambda = law.lambda();
  const double psi = d.volume * (mu * E.squaredNorm() + 0.5 * lambda * E.trace() * E.trace());
  EXPECT_NEAR(ev.energy, psi, 1e-12 * psi);
  const Mat3 P = 2 * mu * (F - p.R) + lambda * E.trace() * p.R;
  for (int a = 0; a < 4; ++a)
    EXPECT_LT((ev.gradient.segment<3>(3 * a) - d.volume * P * d.centre_gradient[a]).norm(), 1e-12 * (d.volume * P).norm());
}

/// A Saint Venant-Kirchhoff law stiffened along x (C_11 raised by a tenth): not of Lamé form.
class StiffenedAlongX final : public ConstitutiveLaw {
 public:
  double energy(const Mat3& E) const override {
    return m_base.energy(E) + 0.5 * m_extra * E(0, 0) * E(0, 0);
  }
  Mat3 stress(const Mat3& E) const override {
    Mat3 S = m_base.stress(E);
    S(0, 0) += m_extra * E(0, 0);
    return S;
  }
  Mat6 tangent(const Mat3& E) const override {
    Mat6 C = m_base.tangent(E);
    C(0, 0) += m_extra;
    return C;
  }
  std::string name() const override { return "stiffened"; }

 private:
  SaintVenantKirchhoff m_base{2.0e5, 0.35};
  double m_extra = 0.1 * (m_base.lambda() + 2 * m_base.mu());
};

// The closed-form kernel of an isotropic tetrahedron (energy, gradient, both Hessians) against
// the general kernel d^T K_e d / 2 on the same element, at large rotations and stretches.
TEST(CorotationalTet, ClosedFormIsTheGeneralKernel) {
  const SaintVenantKirchhoff law(2.0e5, 0.35);
  std::mt19937 rng(4);
  for (int trial = 0; trial < 6; ++trial) {
    const auto X = test::distorted_element(ElementKind::Tet4, rng);
    const FemElementData closed = prepare_element(ElementKind::Tet4, FemFormulation::Corotational, X.data(), law);
    ASSERT_TRUE(closed.isotropic_tetrahedron);
    EXPECT_NEAR(closed.lambda_volume, law.lambda() * closed.volume, 1e-12 * law.lambda() * closed.volume);
    EXPECT_NEAR(closed.mu_volume, law.mu() * closed.volume, 1e-12 * law.mu() * closed.volume);
    FemElementData general = closed;
    general.isotropic_tetrahedron = false;
    const auto u = test::deformed_displacements(X, 4, 0.5 + 0.6 * trial, 0.2, 0.05, rng);
    ElementRequest rq;
    rq.gradient = true;
    rq.hessian = true;
    rq.geometric = false;
    const ElementEvaluation a = corotational_element(closed, X.data(), u.data(), rq);
    const ElementEvaluation b = corotational_element(general, X.data(), u.data(), rq);
    EXPECT_NEAR(a.energy, b.energy, 1e-12 * b.energy) << trial;
    EXPECT_LT(relative_difference(a.gradient, b.gradient), 1e-12) << trial;
    EXPECT_LT(relative_difference(MatX(a.hessian), MatX(b.hessian)), 1e-12) << trial;
    rq.geometric = true;  // the exact Hessian, with the derivative of R
    const ElementEvaluation c = corotational_element(closed, X.data(), u.data(), rq);
    const ElementEvaluation d = corotational_element(general, X.data(), u.data(), rq);
    EXPECT_LT(relative_difference(MatX(c.hessian), MatX(d.hessian)), 1e-12) << trial;
    EXPECT_EQ(relative_difference(MatX(c.hessian), MatX(c.hessian.transpose())), 0.0) << trial;
  }
}

TEST(CorotationalTet, OnlyLamesFormTakesTheClosedForm) {
  std::mt19937 rng(6);
  const auto X = test::distorted_element(ElementKind::Tet4, rng);
  const auto Xh = test::distorted_element(ElementKind::Hex8, rng);
  EXPECT_FALSE(prepare_element(ElementKind::Tet4, FemFormulation::Corotational, X.data(), StiffenedAlongX{})
                   .isotropic_tetrahedron);
  EXPECT_FALSE(prepare_element(ElementKind::Hex8, FemFormulation::Corotational, Xh.data(), SaintVenantKirchhoff(1e3, 0.3))
                   .isotropic_tetrahedron);
  EXPECT_FALSE(prepare_element(ElementKind::Tet4, FemFormulation::StVK, X.data(), SaintVenantKirchhoff(1e3, 0.3))
                   .isotropic_tetrahedron);
}

TEST(PolarDecomposition, FactorsAndDifferentiates) {
  std::mt19937 rng(9);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int trial = 0; trial < 5; ++trial) {
    const Mat3 Q = quat_from_rotation_vector(Vec3(normal(rng), normal(rng), normal(rng))).toRotationMatrix();
    Mat3 G;
    for (int i = 0; i < 9; ++i) G.data()[i] = 0.3 * normal(rng);
    const Mat3 F = Q * (Mat3::Identity() + G);
    const PolarDecomposition p = polar_decomposition(F);
    EXPECT_LT((p.R * p.R.transpose() - Mat3::Identity()).norm(), 1e-14);
    EXPECT_NEAR(p.R.determinant(), 1.0, 1e-14);
    EXPECT_LT((p.S - p.S.transpose()).norm(), 1e-14);
    EXPECT_LT((p.R * p.S - F).norm(), 1e-13 * F.norm());
    Mat3 dF;
    for (int i = 0; i < 9; ++i) dF.data()[i] = normal(rng);
    const double h = 1e-6;
    const Mat3 dR = (polar_decomposition(F + h * dF).R - polar_decomposition(F - h * dF).R) / (2 * h);
    const Mat3 predicted = p.R * skew(polar_rotation_rate(p, dF));
    EXPECT_LT((dR - predicted).norm(), 1e-7 * dR.norm()) << trial;
  }
}

/// R orthogonal with det +1 and \f$R^T F\f$ symmetric positive definite: for det F > 0 these
/// define the polar factor uniquely.
void expect_polar_factor(const Mat3& F, const PolarDecomposition& p, const char* what) {
  EXPECT_LT((p.R.transpose() * p.R - Mat3::Identity()).norm(), 1e-14) << what;
  EXPECT_NEAR(p.R.determinant(), 1.0, 1e-14) << what;
  const Mat3 S = p.R.transpose() * F;
  EXPECT_LT((S - S.transpose()).norm(), 1e-14 * F.norm()) << what;
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Mat3>(p.S).eigenvalues().minCoeff(), 0.0) << what;
  EXPECT_LT((p.R * p.S - F).norm(), 1e-14 * F.norm()) << what;
}

TEST(PolarDecomposition, IsThePolarFactorFromNearRotationsToIllConditionedStretches) {
  std::mt19937 rng(4);
  std::normal_distribution<double> normal(0.0, 1.0);
  auto rotation = [&] {
    return Mat3(quat_from_rotation_vector(3.0 * Vec3(normal(rng), normal(rng), normal(rng))).toRotationMatrix());
  };
  const std::vector<Vec3> stretches = {{1, 1, 1},        {1 + 1e-12, 1, 1 - 1e-12}, {1.01, 0.99, 1.0},
                                       {2.0, 1.0, 0.5},  {30.0, 1.0, 0.02},         {100.0, 1.0, 0.01},
                                       {1.0, 1.0, 1e-8}, {1e6, 1e-6, 1.0},          {3.0, 3.0, 3.0}};
  for (const Vec3& sigma : stretches) {
    for (int trial = 0; trial < 4; ++trial) {
      const Mat3 F = rotation() * sigma.asDiagonal() * rotation();
      const PolarDecomposition p = polar_decomposition(F);
      expect_polar_factor(F, p, "stretch");
      // The factor is the one of the SVD: with F = U diag(sigma) V^T, R = U V^T.
      const Eigen::JacobiSVD<Mat3> svd(F, Eigen::ComputeFullU | Eigen::ComputeFullV);
      const Mat3 R_svd = svd.matrixU() * svd.matrixV().transpose();
      EXPECT_LT((p.R - R_svd).norm(), 1e-14) << sigma.transpose();
    }
  }
}

TEST(PolarDecomposition, InvertedElementKeepsAProperRotation) {
  const Mat3 F = Vec3(1.0, 0.8, -0.3).asDiagonal();
  const PolarDecomposition p = polar_decomposition(F);
  EXPECT_NEAR(p.R.determinant(), 1.0, 1e-14);
  EXPECT_LT((p.R * p.S - F).norm(), 1e-14);
}

}  // namespace
}  // namespace fascia
