// The one per-point kernel (forces/point_kernel.hpp) that the reference, threaded and CUDA
// evaluators share, checked against definitions it does not use: the deformation gradient of
// eq. 8 from absolute positions, the Jacobian B as central differences of that gradient in the
// frame's translation and world rotation, the StVK stress and tangent as central differences of
// the energy density and of the stress, and the rotational geometric block as the central
// difference of the entry force in the frame's rotation at a fixed stress.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "fascia/forces/point_kernel.hpp"
#include "fascia/math/rotation.hpp"
#include "util/tolerance.hpp"

namespace fascia {
namespace {

using test::kFiniteDifferenceTolerance;
using test::relative_difference;

constexpr double kStep = 1e-6;
constexpr double kRoundoff = 1e-12;

/// One integration point with n frames: rest and current frame positions and orientations, the
/// point's rest position, and weights and gradients forming a partition of unity
/// (sum w = 1, sum g = 0), with the tables the kernel reads.
struct PointCase {
  int n = 0;
  std::vector<Vec3> rest_x, u, lbar;
  std::vector<Quat> rest_q, q;
  Vec3 rest_point;
  std::vector<double> weight;
  std::vector<Vec3> gradient;
  // kernel tables
  std::vector<int> offset, frame;
  std::vector<double> flat_weight, flat_gradient, flat_lever, volume;
  std::vector<Mat3> C, D;
  std::vector<Vec3> displacement;

  kernel::PointTables tables() const {
    return {offset.data(), frame.data(), flat_weight.data(), flat_gradient.data(), flat_lever.data(), volume.data()};
  }
  kernel::FrameStates frames() const { return {displacement.data()->data(), C.data()->data(), D.data()->data()}; }

  Mat3 R(int i) const { return q[i].toRotationMatrix(); }
  Mat3 rest_R(int i) const { return rest_q[i].toRotationMatrix(); }

  /// Eq. 8 from absolute positions: F = sum_i (x_i + R_i lbar_i) g_i^T + w_i R_i Rbar_i^T.
  Mat3 direct_F() const {
    Mat3 F = Mat3::Zero();
    for (int i = 0; i < n; ++i)
      F += (rest_x[i] + u[i] + R(i) * lbar[i]) * gradient[i].transpose() + weight[i] * R(i) * rest_R(i).transpose();
    return F;
  }

  /// Refreshes the kernel's frame states from u and q.
  void update() {
    C.resize(n);
    D.resize(n);
    displacement = u;
    for (int i = 0; i < n; ++i) {
      C[i] = R(i) * rest_R(i).transpose();
      D[i] = C[i] - Mat3::Identity();
    }
  }

  Vec3 lever(int i) const { return R(i) * lbar[i]; }
};

PointCase random_point(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  auto vec = [&] { return Vec3(uni(rng), uni(rng), uni(rng)); };
  auto rotation = [&](double size) { return quat_from_rotation_vector(size * vec()); };
  PointCase p;
  p.n = n;
  p.rest_point = vec();
  double weight_sum = 0.0;
  Vec3 gradient_sum = Vec3::Zero();
  for (int i = 0; i < n; ++i) {
    p.rest_x.push_back(p.rest_point + 0.5 * vec());
    p.rest_q.push_back(rotation(1.0));
    p.q.push_back(rotation(0.4) * p.rest_q[i]);
    p.u.push_back(0.2 * vec());
    p.weight.push_back(0.2 + std::abs(uni(rng)));
    p.gradient.push_back(vec());
    weight_sum += p.weight[i];
    gradient_sum += p.gradient[i];
  }
  for (int i = 0; i < n; ++i) {
    p.weight[i] /= weight_sum;
    p.gradient[i] -= gradient_sum / n;
    // The lever reaches the point's rest position: x_i + Rbar_i lbar_i = p.
    p.lbar.push_back(p.rest_R(i).transpose() * (p.rest_point - p.rest_x[i]));
  }
  p.offset = {0, n};
  for (int i = 0; i < n; ++i) {
    p.frame.push_back(i);
    p.flat_weight.push_back(p.weight[i]);
    const Vec3 rest_lever = p.rest_R(i) * p.lbar[i];
    for (int k = 0; k < 3; ++k) {
      p.flat_gradient.push_back(p.gradient[i][k]);
      p.flat_lever.push_back(rest_lever[k]);
    }
  }
  p.volume = {0.7};
  p.update();
  return p;
}

Mat3 kernel_H(const PointCase& p) {
  Mat3 H;
  kernel::point_displacement_gradient(p.tables(), p.frames(), 0, H.data());
  return H;
}

/// Column c of B_i (c < 3: translation, c >= 3: world rotation increment) as central
/// differences of the direct deformation gradient.
Vec9 jacobian_column_by_differences(PointCase p, int i, int c) {
  auto F_at = [&](double h) {
    PointCase moved = p;
    Vec3 d = Vec3::Zero();
    d[c % 3] = h;
    if (c < 3) moved.u[i] += d;
    else moved.q[i] = apply_rotation_increment(p.q[i], d);
    const Mat3 F = moved.direct_F();
    return Vec9(Eigen::Map<const Vec9>(F.data()));
  };
  return (F_at(kStep) - F_at(-kStep)) / (2.0 * kStep);
}

class PointKernel : public ::testing::TestWithParam<int> {};

TEST_P(PointKernel, DisplacementGradientIsEquationEightMinusIdentity) {
  std::mt19937 rng(GetParam());
  for (const int n : {1, 4, 8}) {
    const PointCase p = random_point(rng, n);
    const Mat3 F = p.direct_F();
    EXPECT_LT(relative_difference(Mat3(kernel_H(p) + Mat3::Identity()), F), kRoundoff) << n << " frames";
  }
}

TEST_P(PointKernel, RigidMotionGivesZeroStrainStressAndForce) {
  std::mt19937 rng(GetParam());
  PointCase p = random_point(rng, 5);
  // Move every frame by one rigid motion: x -> Q x + t, q -> Q q.
  const Quat Q = quat_from_rotation_vector(Vec3(0.3, -0.8, 0.5));
  const Vec3 t(0.4, 0.1, -0.2);
  for (int i = 0; i < p.n; ++i) {
    p.u[i] = Q * p.rest_x[i] + t - p.rest_x[i];
    p.q[i] = Q * p.rest_q[i];
  }
  p.update();
  const Mat3 H = kernel_H(p);
  double F[9], E[9], S[9], P[9], W;
  kernel::stvk_point(H.data(), 2.0e4, 1.0e4, F, E, S, P, &W);
  EXPECT_LT(Eigen::Map<const Mat3>(E).norm(), kRoundoff);
  EXPECT_LT(relative_difference(Eigen::Map<const Mat3>(F), Q.toRotationMatrix()), kRoundoff);
  EXPECT_LT(std::abs(W), 1e4 * kRoundoff * kRoundoff);
  for (int i = 0; i < p.n; ++i) {
    const Vec3 a = p.lever(i);
    double f[6];
    kernel::entry_force(a.data(), p.gradient[i].data(), p.weight[i], p.C[i].data(), P, 1.0, f);
    EXPECT_LT(Eigen::Map<const Vec6>(f).norm(), 1e4 * kRoundoff);
  }
}

TEST_P(PointKernel, VariationAndForceAreTheJacobianAndItsTranspose) {
  std::mt19937 rng(GetParam());
  const PointCase p = random_point(rng, 4);
  for (int i = 0; i < p.n; ++i) {
    const Vec3 a = p.lever(i);
    Mat96 B;
    for (int c = 0; c < 6; ++c) B.col(c) = jacobian_column_by_differences(p, i, c);
    // The variation of one entry is B dq ...
    const Vec6 dq = Vec6::Random();
    Vec9 dF = Vec9::Zero();
    kernel::add_entry_variation(a.data(), p.gradient[i].data(), p.weight[i], p.C[i].data(), dq.data(), dF.data());
    EXPECT_LT(relative_difference(dF, B * dq), kFiniteDifferenceTolerance) << "frame " << i;
    // ... and its force B^T vec(Q), scaled.
    const Mat3 Qm = Mat3::Random();
    Vec6 f;
    kernel::entry_force(a.data(), p.gradient[i].data(), p.weight[i], p.C[i].data(), Qm.data(), 0.3, f.data());
    EXPECT_LT(relative_difference(f, 0.3 * B.transpose() * Eigen::Map<const Vec9>(Qm.data())),
              kFiniteDifferenceTolerance) << "frame " << i;
  }
  // point_variation sums the entries' B x.
  VecX x = VecX::Random(6 * p.n);
  std::vector<Vec3> levers;
  for (int i = 0; i < p.n; ++i) levers.push_back(p.lever(i));
  Vec9 dF;
  kernel::point_variation(p.tables(), p.frames(), 0, levers.data()->data(), x.data(), dF.data());
  Vec9 expected = Vec9::Zero();
  for (int i = 0; i < p.n; ++i) {
    Mat96 B;
    for (int c = 0; c < 6; ++c) B.col(c) = jacobian_column_by_differences(p, i, c);
    expected += B * x.segment<6>(6 * i);
  }
  EXPECT_LT(relative_difference(dF, expected), kFiniteDifferenceTolerance);
}

/// A deformation gradient well away from the identity, and the StVK state there.
struct StvkState {
  double lambda = 3.0, mu = 1.3;
  Mat3 F, E, S, P;
  double W = 0.0;
  explicit StvkState(const Mat3& F_in) {
    const Mat3 H = F_in - Mat3::Identity();
    kernel::stvk_point(H.data(), lambda, mu, F.data(), E.data(), S.data(), P.data(), &W);
  }
};

Mat3 random_F(std::mt19937& rng) {
  std::uniform_real_distribution<double> uni(-0.3, 0.3);
  Mat3 F = Mat3::Identity();
  for (int k = 0; k < 9; ++k) F.data()[k] += uni(rng);
  return F;
}

/// Central difference of `value` (an StVK state's scalar or matrix) in vec(F), one column a component.
template <class Value>
Eigen::MatrixXd difference_in_F(const Mat3& F, Value&& value) {
  Eigen::MatrixXd columns;
  for (int k = 0; k < 9; ++k) {
    Mat3 Fp = F, Fm = F;
    Fp.data()[k] += kStep;
    Fm.data()[k] -= kStep;
    const Eigen::MatrixXd d = (value(StvkState(Fp)) - value(StvkState(Fm))) / (2.0 * kStep);
    if (k == 0) columns.resize(d.size(), 9);
    columns.col(k) = d.reshaped();
  }
  return columns;
}

TEST_P(PointKernel, StvkStressIsTheDerivativeOfTheEnergyDensity) {
  std::mt19937 rng(GetParam());
  const StvkState at(random_F(rng));
  const Mat3 P_fd = difference_in_F(at.F, [](const StvkState& s) { return Eigen::MatrixXd::Constant(1, 1, s.W); })
                        .reshaped(3, 3);
  EXPECT_LT(relative_difference(at.P, P_fd), kFiniteDifferenceTolerance);
  // S = lambda tr(E) I + 2 mu E with E = (F^T F - I) / 2.
  const Mat3 E = 0.5 * (at.F.transpose() * at.F - Mat3::Identity());
  EXPECT_LT(relative_difference(at.E, E), kRoundoff);
  EXPECT_LT(relative_difference(at.S, Mat3(at.lambda * E.trace() * Mat3::Identity() + 2.0 * at.mu * E)), kRoundoff);
}

TEST_P(PointKernel, StvkTangentIsTheDerivativeOfTheStress) {
  std::mt19937 rng(GetParam());
  const StvkState at(random_F(rng));
  const Mat9 A_fd = difference_in_F(at.F, [](const StvkState& s) { return Eigen::MatrixXd(s.P); });
  Mat9 A, A_material;
  kernel::stvk_tangent(at.lambda, at.mu, at.F.data(), at.S.data(), false, A.data());
  kernel::stvk_tangent(at.lambda, at.mu, at.F.data(), at.S.data(), true, A_material.data());
  EXPECT_LT(relative_difference(A, A_fd), kFiniteDifferenceTolerance);
  const Mat3 dF = Mat3::Random();
  const Vec9 dF_vec = Eigen::Map<const Vec9>(dF.data());
  // The geometric term is dF S.
  const Mat3 geometric = dF * at.S;
  EXPECT_LT(relative_difference((A - A_material) * dF_vec, Eigen::Map<const Vec9>(geometric.data())), kRoundoff);
  // Applied without forming A, with and without the geometric term.
  for (const bool with_geometric : {true, false}) {
    Vec9 dP;
    kernel::stvk_tangent_apply(at.F.data(), at.S.data(), at.lambda, at.mu, with_geometric, dF.data(), dP.data());
    EXPECT_LT(relative_difference(dP, (with_geometric ? A : A_material) * dF_vec), kRoundoff);
  }
}

TEST_P(PointKernel, GeometricBlockIsTheRotationDerivativeOfTheForceAtFixedStress) {
  std::mt19937 rng(GetParam());
  const PointCase p = random_point(rng, 3);
  const Mat3 P = Mat3::Random();
  for (int i = 0; i < p.n; ++i) {
    auto torque = [&](const Vec3& dtheta) {
      const Mat3 R = apply_rotation_increment(p.q[i], dtheta).toRotationMatrix();
      const Vec3 a = R * p.lbar[i];
      const Mat3 C = R * p.rest_R(i).transpose();
      Vec6 f;
      kernel::entry_force(a.data(), p.gradient[i].data(), p.weight[i], C.data(), P.data(), 1.0, f.data());
      return Vec3(f.tail<3>());
    };
    Mat3 M;  // d torque / d theta
    for (int d = 0; d < 3; ++d) {
      const Vec3 h = kStep * Vec3::Unit(d);
      M.col(d) = (torque(h) - torque(-h)) / (2.0 * kStep);
    }
    Mat3 G;
    const Vec3 a = p.lever(i);
    kernel::entry_geometric_block(a.data(), p.gradient[i].data(), p.weight[i], p.C[i].data(), P.data(), G.data());
    EXPECT_LT(relative_difference(G, Mat3(0.5 * (M + M.transpose()))), kFiniteDifferenceTolerance) << "frame " << i;
    // Its skew part is -1/2 [torque]x (geometric_stiffness: full).
    EXPECT_LT(relative_difference(Mat3(M - G), Mat3(-0.5 * skew(torque(Vec3::Zero())))), kFiniteDifferenceTolerance)
        << "frame " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(Seeds, PointKernel, ::testing::Values(1, 2, 3));

}  // namespace
}  // namespace fascia
