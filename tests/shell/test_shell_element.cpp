/// @file
/// The corotational shell triangle: its gradient and Hessian against central finite differences
/// of its energy and gradient at large rotations and displacements, zero energy and force under
/// rigid motions, exactly six zero modes at rest; the hand-written derivatives against nested
/// automatic differentiation of the element's local DOF.

#include <gtest/gtest.h>

#include <random>
#include <tuple>

#include <Eigen/Eigenvalues>

#include "fascia/math/rotation.hpp"
#include "fascia/shell/shell_element.hpp"
#include "fascia/shell/shell_stiffness.hpp"
#include "shell/shell_reference.hpp"
#include "util/tolerance.hpp"

namespace fascia {
namespace {

/// Central-difference step on the 18 DOF (lengths ~ 1 m, angles ~ 1 rad) and the agreement
/// required: the truncation error h^2 ~ 1e-10 of the third derivatives, round-off ~ 1e-16 / h.
constexpr double kStep = 1e-5;
constexpr double kDerivativeTolerance = 1e-6;

struct Config {
  std::array<Vec3, 3> x;
  std::array<Mat3, 3> R;
};

Mat3 rotation(const Vec3& v) { return Eigen::AngleAxisd(v.norm(), v.norm() > 0 ? v.normalized() : Vec3::UnitX()).toRotationMatrix(); }

/// x (+) dq: translations added, rotations exp([dtheta]x) R (exact exponential).
Config perturbed(const Config& c, const Eigen::Matrix<double, 18, 1>& dq) {
  Config out = c;
  for (int a = 0; a < 3; ++a) {
    out.x[a] += dq.segment<3>(6 * a);
    out.R[a] = rotation(dq.segment<3>(6 * a + 3)) * c.R[a];
  }
  return out;
}

struct ElementFixture {
  ShellElementRest rest;
  Config at_rest;
};

/// An irregular triangle (not right, not isosceles), unit-ish size, rest orientations identity.
ElementFixture irregular_triangle(ShellMembraneStrain membrane = ShellMembraneStrain::Small) {
  ElementFixture f;
  f.at_rest.x = {Vec3(0.1, -0.2, 0.05), Vec3(1.3, 0.1, -0.1), Vec3(0.4, 0.9, 0.2)};
  f.at_rest.R = {Mat3::Identity(), Mat3::Identity(), Mat3::Identity()};
  ShellMaterial m;
  m.young = 1.0;
  m.poisson = 0.3;
  m.thickness = 0.1;
  m.membrane = membrane;
  f.rest = make_shell_element({0, 1, 2}, f.at_rest.x, f.at_rest.R, m);
  return f;
}

/// A large rigid motion (turn of 2.1 rad) composed with large deformations: node displacements
/// of 10-20 % of the size and node rotations of 0.3-0.5 rad.
Config large_motion(const Config& rest, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Mat3 Q = rotation(2.1 * Vec3(u(rng), u(rng), u(rng)).normalized());
  const Vec3 t(u(rng), u(rng), u(rng));
  Config c;
  for (int a = 0; a < 3; ++a) {
    c.x[a] = Q * (rest.x[a] + 0.2 * Vec3(u(rng), u(rng), u(rng))) + t;
    c.R[a] = Q * rotation(0.5 * Vec3(u(rng), u(rng), u(rng))) * rest.R[a];
  }
  return c;
}

double energy(const ElementFixture& f, const Config& c) { return shell_element(f.rest, c.x, c.R, {}).energy; }

ShellVector18 gradient(const ElementFixture& f, const Config& c) {
  ShellElementRequest rq;
  rq.gradient = true;
  return shell_element(f.rest, c.x, c.R, rq).gradient;
}

/// Both membrane strains.
class ShellElementAtLargeMotion : public ::testing::TestWithParam<std::tuple<unsigned, ShellMembraneStrain>> {
 protected:
  ElementFixture fixture() const { return irregular_triangle(std::get<1>(GetParam())); }
  unsigned seed() const { return std::get<0>(GetParam()); }
};

TEST_P(ShellElementAtLargeMotion, GradientIsTheDerivativeOfTheEnergy) {
  const ElementFixture f = fixture();
  const Config c = large_motion(f.at_rest, seed());
  const ShellVector18 g = gradient(f, c);
  ASSERT_GT(g.squaredNorm(), 0.0);
  ShellVector18 fd;
  for (int i = 0; i < 18; ++i) {
    ShellVector18 e = ShellVector18::Zero();
    e[i] = kStep;
    fd[i] = (energy(f, perturbed(c, e)) - energy(f, perturbed(c, -e))) / (2.0 * kStep);
  }
  EXPECT_LT(test::relative_difference(g, fd), kDerivativeTolerance) << "analytic\n" << g.transpose() << "\nfd\n" << fd.transpose();
}

TEST_P(ShellElementAtLargeMotion, HessianIsTheDerivativeOfTheGradient) {
  const ElementFixture f = fixture();
  const Config c = large_motion(f.at_rest, seed());
  ShellElementRequest rq;
  rq.gradient = rq.hessian = true;
  const ShellElementEvaluation ev = shell_element(f.rest, c.x, c.R, rq);
  ASSERT_GT(ev.hessian.squaredNorm(), 0.0);
  EXPECT_LT(test::relative_difference(ev.hessian, ev.hessian.transpose()), test::kRoundoffTolerance);
  // The gradient at q (+) h e_i is in that configuration's own left increments: its derivative is
  // the symmetric Hessian minus 1/2 [dU/dtheta_a]x on each node's rotation block.
  ShellMatrix18 full = ev.hessian;
  for (int a = 0; a < 3; ++a) full.block<3, 3>(6 * a + 3, 6 * a + 3) -= 0.5 * skew(ev.gradient.segment<3>(6 * a + 3));
  ShellMatrix18 fd;
  for (int i = 0; i < 18; ++i) {
    ShellVector18 e = ShellVector18::Zero();
    e[i] = kStep;
    fd.col(i) = (gradient(f, perturbed(c, e)) - gradient(f, perturbed(c, -e))) / (2.0 * kStep);
  }
  EXPECT_LT(test::relative_difference(full, fd), kDerivativeTolerance);
  // The gradient agrees with the energy-only and gradient-only paths.
  EXPECT_LT(test::relative_difference(ev.gradient, gradient(f, c)), test::kRoundoffTolerance);
  EXPECT_NEAR(ev.energy, energy(f, c), 1e-14 * ev.energy);
}

/// The written-out derivatives equal nested automatic differentiation to round-off, at large
/// motions (local rotations up to about 1 rad: the closed form of the inverse left Jacobian) and at
/// small ones (below 0.1 rad: its series).
void expect_equal_to_automatic_differentiation(const ElementFixture& f, const Config& c) {
  ShellElementRequest rq;
  rq.gradient = rq.hessian = true;
  const ShellElementEvaluation ev = shell_element(f.rest, c.x, c.R, rq);
  const ShellElementEvaluation ad = test::shell_element_by_nested_automatic_differentiation(f.rest, c.x, c.R);
  ASSERT_GT(ad.hessian.squaredNorm(), 0.0);
  EXPECT_NEAR(ev.energy, ad.energy, 1e-13 * ad.energy);
  EXPECT_LT(test::relative_difference(ev.gradient, ad.gradient), 1e-12);
  EXPECT_LT(test::relative_difference(ev.hessian, ad.hessian), 1e-12);
}

TEST_P(ShellElementAtLargeMotion, DerivativesEqualNestedAutomaticDifferentiation) {
  // The reference differentiates the quadratic local energy: the small-strain membrane.
  if (std::get<1>(GetParam()) != ShellMembraneStrain::Small) GTEST_SKIP() << "reference is for the small-strain membrane";
  const ElementFixture f = irregular_triangle();
  expect_equal_to_automatic_differentiation(f, large_motion(f.at_rest, seed()));
}

TEST_P(ShellElementAtLargeMotion, DerivativesEqualNestedAutomaticDifferentiationNearRest) {
  if (std::get<1>(GetParam()) != ShellMembraneStrain::Small) GTEST_SKIP() << "reference is for the small-strain membrane";
  const ElementFixture f = irregular_triangle();
  std::mt19937 rng(seed());
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Config c = f.at_rest;
  const Mat3 Q = rotation(Vec3(0.4, -1.2, 0.9));
  for (int a = 0; a < 3; ++a) {
    c.x[a] = Q * (c.x[a] + 0.01 * Vec3(u(rng), u(rng), u(rng)));
    c.R[a] = Q * rotation(0.03 * Vec3(u(rng), u(rng), u(rng)));
  }
  expect_equal_to_automatic_differentiation(f, c);
}

INSTANTIATE_TEST_SUITE_P(Seeds, ShellElementAtLargeMotion,
                         ::testing::Combine(::testing::Values(1u, 2u, 3u, 4u),
                                            ::testing::Values(ShellMembraneStrain::Small, ShellMembraneStrain::Green)));

/// A homogeneous in-plane stretch F = diag(lx, ly) of a flat triangle, turned by a large rotation,
/// stores the plane-stress StVK energy t A (1/2) E.C E with E = (lx^2 - 1, ly^2 - 1, 0) / 2 exactly
/// (Green membrane), and the linear one with eps = (lx - 1, ly - 1, 0) (small strain).
TEST(ShellElement, AHomogeneousStretchStoresTheEnergyOfItsMembraneStrain) {
  for (const ShellMembraneStrain membrane : {ShellMembraneStrain::Small, ShellMembraneStrain::Green}) {
    const ElementFixture f = irregular_triangle(membrane);
    const Mat3 P = shell_element_frame(f.at_rest.x[0], f.at_rest.x[1], f.at_rest.x[2]);
    const double lx = 1.3, ly = 0.9;
    const Mat3 Q = rotation(Vec3(0.7, -1.1, 2.0));
    const Mat3 stretch = P * Vec3(lx, ly, 1.0).asDiagonal() * P.transpose();
    Config c;
    const Vec3 centre = (f.at_rest.x[0] + f.at_rest.x[1] + f.at_rest.x[2]) / 3.0;
    for (int a = 0; a < 3; ++a) {
      c.x[a] = Q * stretch * (f.at_rest.x[a] - centre);
      c.R[a] = Q;
    }
    const Eigen::Vector3d strain = membrane == ShellMembraneStrain::Green
                                       ? Eigen::Vector3d(0.5 * (lx * lx - 1.0), 0.5 * (ly * ly - 1.0), 0.0)
                                       : Eigen::Vector3d(lx - 1.0, ly - 1.0, 0.0);
    const double area = 0.5 * (f.at_rest.x[1] - f.at_rest.x[0]).cross(f.at_rest.x[2] - f.at_rest.x[0]).norm();
    const double exact = 0.1 * area * 0.5 * strain.dot(plane_stress_matrix(1.0, 0.3) * strain);
    EXPECT_NEAR(shell_element(f.rest, c.x, c.R, {}).energy, exact, 1e-12 * exact);
  }
}

TEST(ShellElement, RigidMotionsStoreNoEnergyAndGiveNoForce) {
  for (const ShellMembraneStrain membrane : {ShellMembraneStrain::Small, ShellMembraneStrain::Green}) {
    const ElementFixture f = irregular_triangle(membrane);
    ShellElementRequest rq;
    rq.gradient = true;
    // Scale of the forces: the gradient at a deformation of unit size.
    const Config deformed = large_motion(f.at_rest, 7u);
    const double scale = shell_element(f.rest, deformed.x, deformed.R, rq).gradient.norm();
    const double energy_scale = shell_element(f.rest, deformed.x, deformed.R, rq).energy;
    ASSERT_GT(scale, 0.0);
    for (const Vec3& axis : {Vec3(0.3, -1.0, 0.2), Vec3(1.0, 1.0, 1.0), Vec3(0.0, 0.0, 3.0)}) {
      const Mat3 Q = rotation(axis);
      Config c;
      for (int a = 0; a < 3; ++a) {
        c.x[a] = Q * f.at_rest.x[a] + Vec3(5.0, -2.0, 1.0);
        c.R[a] = Q;
      }
      const ShellElementEvaluation ev = shell_element(f.rest, c.x, c.R, rq);
      EXPECT_LT(ev.energy, test::kRoundoffTolerance * energy_scale) << axis.transpose();
      EXPECT_LT(ev.gradient.norm(), test::kRoundoffTolerance * scale) << axis.transpose();
    }
    // A deformed element moved rigidly keeps its energy, and its forces turn with it.
    const Mat3 Q = rotation(Vec3(0.7, 0.2, -1.4));
    Config moved = deformed;
    for (int a = 0; a < 3; ++a) {
      moved.x[a] = Q * deformed.x[a] + Vec3(1.0, 2.0, 3.0);
      moved.R[a] = Q * deformed.R[a];
    }
    const ShellElementEvaluation e0 = shell_element(f.rest, deformed.x, deformed.R, rq);
    const ShellElementEvaluation e1 = shell_element(f.rest, moved.x, moved.R, rq);
    EXPECT_NEAR(e1.energy, e0.energy, 1e-12 * e0.energy);
    for (int k = 0; k < 6; ++k)
      EXPECT_LT((e1.gradient.segment<3>(3 * k) - Q * e0.gradient.segment<3>(3 * k)).norm(), 1e-10 * scale);
  }
}

TEST(ShellElement, HasExactlySixZeroModesAtRest) {
  for (const ShellMembraneStrain membrane : {ShellMembraneStrain::Small, ShellMembraneStrain::Green}) {
    const ElementFixture f = irregular_triangle(membrane);
    ShellElementRequest rq;
    rq.hessian = true;
    const ShellElementEvaluation ev = shell_element(f.rest, f.at_rest.x, f.at_rest.R, rq);
    const Eigen::SelfAdjointEigenSolver<ShellMatrix18> eig(ev.hessian);
    const double largest = eig.eigenvalues().maxCoeff();
    ASSERT_GT(largest, 0.0);
    int zeros = 0;
    for (int i = 0; i < 18; ++i) {
      EXPECT_GT(eig.eigenvalues()[i], -1e-12 * largest);
      if (eig.eigenvalues()[i] < 1e-12 * largest) ++zeros;
    }
    EXPECT_EQ(zeros, 6) << eig.eigenvalues().transpose();
  }
}

TEST(ShellElement, CollinearNodesAreRejected) {
  ShellMaterial m;
  m.young = 1.0;
  m.poisson = 0.3;
  m.thickness = 0.1;
  const std::array<Mat3, 3> I = {Mat3::Identity(), Mat3::Identity(), Mat3::Identity()};
  EXPECT_THROW(make_shell_element({0, 1, 2}, {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0)}, I, m), std::invalid_argument);
  const ElementFixture f = irregular_triangle();
  EXPECT_THROW(shell_element(f.rest, {Vec3(0, 0, 0), Vec3(1, 1, 1), Vec3(2, 2, 2)}, I, {}), std::domain_error);
}

}  // namespace
}  // namespace fascia
