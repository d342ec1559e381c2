// Derivatives of the frame-based mechanics against central finite differences (SPEC section 4),
// rotations included, at random non-trivial configurations; invariance under rigid motions.
#include <gtest/gtest.h>

#include "fascia/potentials/potential_list.hpp"
#include "fascia/forces/external_loads.hpp"
#include "fascia/forces/frame_elasticity.hpp"
#include "fascia/forces/frame_kinematics.hpp"
#include "fascia/forces/gauge_stabilization.hpp"
#include "util/matrix_free_check.hpp"
#include "util/random_model.hpp"
#include "util/tolerance.hpp"

namespace fascia {
namespace {

using test::kFiniteDifferenceTolerance;
using test::perturbed;
using test::relative_difference;

constexpr double kStep = 1e-6;  // central-difference step on DOF of size ~1 (m, rad)

struct Evaluation {
  double energy = 0.0;
  VecX gradient;
  MatX hessian;
};

Evaluation evaluate(const Model& model, const State& state, GeometricStiffness mode,
                    bool with_loads, bool with_hessian = true, bool with_stabilization = false) {
  FrameRotations r;
  r.update(model, state);
  Evaluation ev;
  ev.gradient = VecX::Zero(model.dof_count());
  AssemblyPattern pattern = build_assembly_pattern(model);
  pattern.matrix.set_zero();
  PotentialRequest rq;
  rq.energy = &ev.energy;
  rq.gradient = &ev.gradient;
  rq.geometric = mode;
  if (with_hessian) {
    rq.hessian = &pattern.matrix;
    rq.pattern = &pattern;
  }
  evaluate_elasticity(model, state, r, rq);
  if (with_stabilization) evaluate_gauge_stabilization(model, state, r, rq);
  if (with_loads) {
    ExternalRequest ex;
    ex.energy = &ev.energy;
    ex.gradient = &ev.gradient;
    ex.hessian = with_hessian ? &pattern.matrix : nullptr;
    ex.geometric = mode;
    evaluate_external_loads(model, state, r, ex);
  }
  if (with_hessian) {
    SparseMatrix K;
    pattern.matrix.to_sparse(K);
    ev.hessian = MatX(K);
  }
  return ev;
}

Model loaded_random_model(std::mt19937& rng) {
  Model model = test::random_model(rng, 4, 3, false);
  model.gravity = Vec3(0.3, -1.0, -9.81);
  PointForce pf;
  pf.force = Vec3(2.0, -1.0, 0.5);
  pf.point.rest_position.push_back(Vec3(0.1, 0.2, -0.1));
  for (int i = 0; i < 4; ++i) {
    pf.point.frame.push_back(i);
    pf.point.weight.push_back(0.25);
    pf.point.gradient.push_back(Vec3::Zero());
    pf.point.local.push_back(model.rest_orientation[i].conjugate() *
                             (pf.point.rest_position[0] - model.rest_position[i]));
  }
  pf.point.offset.push_back(4);
  model.point_forces.push_back(pf);
  model.frame_forces.push_back({1, Vec3(0.0, 3.0, -1.0)});
  return model;
}

TEST(FrameKinematics, DeformationGradientJacobianMatchesFiniteDifferences) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937 rng(seed);
    const Model model = test::random_model(rng, 4, 2, false);
    const State state = test::random_state(model, rng, 0.3, 3.0);
    FrameRotations r;
    r.update(model, state);
    const SkinningTable& t = model.bodies[0].points;
    for (int s = 0; s < t.size(); ++s) {
      MatX analytic = MatX::Zero(9, model.dof_count());
      for (int e = t.begin(s); e < t.end(s); ++e)
        analytic.middleCols<6>(6 * t.frame[e]) = deformation_gradient_jacobian(
            lever_arm(t, e, r), t.gradient[e], t.weight[e], r.relative[t.frame[e]]);
      MatX numeric(9, model.dof_count());
      for (int j = 0; j < model.dof_count(); ++j) {
        FrameRotations rp, rm;
        const State sp = perturbed(state, j, kStep), sm = perturbed(state, j, -kStep);
        rp.update(model, sp);
        rm.update(model, sm);
        const Mat3 dF = (deformation_gradient(t, s, sp, rp) - deformation_gradient(t, s, sm, rm)) / (2 * kStep);
        numeric.col(j) = Eigen::Map<const Vec9>(dF.data());
      }
      ASSERT_GT(analytic.norm(), 0.0);
      EXPECT_LT(relative_difference(analytic, numeric), kFiniteDifferenceTolerance);
    }
  }
}

TEST(FrameKinematics, SkinnedPositionJacobianIsPointJacobian) {
  std::mt19937 rng(7);
  const Model model = test::random_model(rng, 3, 1, true);
  const State state = test::random_state(model, rng, 0.3, 3.0);
  FrameRotations r;
  r.update(model, state);
  const SkinningTable& t = model.bodies[0].points;
  MatX analytic = MatX::Zero(3, model.dof_count());
  for (int e = t.begin(0); e < t.end(0); ++e)
    analytic.middleCols<6>(6 * t.frame[e]) = point_jacobian(lever_arm(t, e, r), t.weight[e]);
  MatX numeric(3, model.dof_count());
  for (int j = 0; j < model.dof_count(); ++j) {
    FrameRotations rp, rm;
    const State sp = perturbed(state, j, kStep), sm = perturbed(state, j, -kStep);
    rp.update(model, sp);
    rm.update(model, sm);
    numeric.col(j) = (skinned_position(t, 0, sp, rp) - skinned_position(t, 0, sm, rm)) / (2 * kStep);
  }
  EXPECT_LT(relative_difference(analytic, numeric), kFiniteDifferenceTolerance);
}

TEST(FrameElasticity, StrainVariationMapMatchesGreenStrain) {
  std::mt19937 rng(3);
  const Mat3 F = Mat3::Identity() + 0.4 * Mat3::Random();
  const Mat69 L = strain_variation_map(F);
  for (int k = 0; k < 9; ++k) {
    Mat3 dF = Mat3::Zero();
    dF.data()[k] = 1.0;
    const Mat3 Fp = F + kStep * dF, Fm = F - kStep * dF;
    const Mat3 Ep = 0.5 * (Fp.transpose() * Fp - Mat3::Identity());
    const Mat3 Em = 0.5 * (Fm.transpose() * Fm - Mat3::Identity());
    const Vec6 numeric = (strain_to_voigt(Ep) - strain_to_voigt(Em)) / (2 * kStep);
    EXPECT_LT((numeric - L.col(k)).norm(), 1e-8 * std::max(1.0, numeric.norm())) << "column " << k;
  }
}

TEST(FrameElasticity, GradientIsEnergyDerivative) {
  for (bool loads : {false, true}) {
    for (unsigned seed = 1; seed <= 4; ++seed) {
      SCOPED_TRACE("seed " + std::to_string(seed) + (loads ? " with loads" : ""));
      std::mt19937 rng(seed);
      const Model model = loads ? loaded_random_model(rng) : test::random_model(rng, 4, 3, false);
      const State state = test::random_state(model, rng, 0.2, 3.0);
      const Evaluation ev = evaluate(model, state, GeometricStiffness::Full, loads, false);
      VecX numeric(model.dof_count());
      for (int j = 0; j < model.dof_count(); ++j)
        numeric[j] = (evaluate(model, perturbed(state, j, kStep), GeometricStiffness::Full, loads, false).energy -
                      evaluate(model, perturbed(state, j, -kStep), GeometricStiffness::Full, loads, false).energy) /
                     (2 * kStep);
      ASSERT_GT(ev.gradient.squaredNorm(), 0.0);
      EXPECT_LT(relative_difference(ev.gradient, numeric), kFiniteDifferenceTolerance);
    }
  }
}

TEST(FrameElasticity, FullStiffnessIsGradientDerivative) {
  for (bool loads : {false, true}) {
    for (unsigned seed = 1; seed <= 4; ++seed) {
      SCOPED_TRACE("seed " + std::to_string(seed) + (loads ? " with loads" : ""));
      std::mt19937 rng(seed);
      const Model model = loads ? loaded_random_model(rng) : test::random_model(rng, 4, 3, false);
      const State state = test::random_state(model, rng, 0.2, 3.0);
      const Evaluation ev = evaluate(model, state, GeometricStiffness::Full, loads);
      MatX numeric(model.dof_count(), model.dof_count());
      for (int j = 0; j < model.dof_count(); ++j)
        numeric.col(j) = (evaluate(model, perturbed(state, j, kStep), GeometricStiffness::Full, loads, false).gradient -
                          evaluate(model, perturbed(state, j, -kStep), GeometricStiffness::Full, loads, false).gradient) /
                         (2 * kStep);
      ASSERT_GT(ev.hessian.squaredNorm(), 0.0);
      EXPECT_LT(relative_difference(ev.hessian, numeric), kFiniteDifferenceTolerance);
      // Symmetric mode is exactly the symmetric part of the full derivative.
      const MatX sym = evaluate(model, state, GeometricStiffness::Symmetric, loads).hessian;
      EXPECT_LT(relative_difference(sym, 0.5 * (ev.hessian + ev.hessian.transpose())), 1e-12);
      EXPECT_LT(relative_difference(sym, sym.transpose()), 1e-14);
    }
  }
}

TEST(FrameElasticity, RestStateIsStrainFreeAndStiffnessSymmetric) {
  std::mt19937 rng(11);
  const Model model = test::random_model(rng, 5, 4, true);
  const State rest = make_rest_state(model);
  FrameRotations r;
  r.update(model, rest);
  for (int s = 0; s < model.bodies[0].points.size(); ++s)
    EXPECT_LT((deformation_gradient(model.bodies[0].points, s, rest, r) - Mat3::Identity()).norm(), 1e-12);
  const Evaluation ev = evaluate(model, rest, GeometricStiffness::Full, false);
  EXPECT_LT(std::abs(ev.energy), 1e-20);
  EXPECT_LT(ev.gradient.norm(), 1e-10);
  ASSERT_GT(ev.hessian.norm(), 0.0);
  EXPECT_LT(relative_difference(ev.hessian, ev.hessian.transpose()), 1e-13);
  // At rest the stress vanishes, so the geometric part does too.
  EXPECT_LT(relative_difference(ev.hessian, evaluate(model, rest, GeometricStiffness::Off, false).hessian), 1e-13);
}

TEST(FrameElasticity, RigidMotionsGiveZeroStrainEnergyAndForce) {
  std::mt19937 rng(5);
  const Model model = test::random_model(rng, 5, 4, true);
  for (double angle : {0.3, 1.5, 3.0, M_PI}) {
    SCOPED_TRACE("angle " + std::to_string(angle));
    const Quat Q = quat_from_rotation_vector(angle * Vec3(1, 2, -1).normalized());
    const Vec3 shift(0.4, -2.0, 1.3);
    State s = make_rest_state(model);
    for (int i = 0; i < s.frame_count(); ++i) {
      s.displacement[i] = Q * model.rest_position[i] + shift - model.rest_position[i];
      s.orientation[i] = Q * model.rest_orientation[i];
    }
    FrameRotations r;
    r.update(model, s);
    for (int p = 0; p < model.bodies[0].points.size(); ++p) {
      const Mat3 F = deformation_gradient(model.bodies[0].points, p, s, r);
      EXPECT_LT((F - Q.toRotationMatrix()).norm(), 1e-12);
      EXPECT_LT((0.5 * (F.transpose() * F - Mat3::Identity())).norm(), 1e-12);
    }
    const Evaluation ev = evaluate(model, s, GeometricStiffness::Full, false, false);
    EXPECT_LT(std::abs(ev.energy), 1e-18);
    EXPECT_LT(ev.gradient.norm(), 1e-10);
  }
}

/// The stabilisation alone (no elasticity) with a large factor so that it dominates.
Evaluation evaluate_stabilization(const Model& model, const State& state, GeometricStiffness mode, bool hessian) {
  FrameRotations r;
  r.update(model, state);
  Evaluation ev;
  ev.gradient = VecX::Zero(model.dof_count());
  AssemblyPattern pattern = build_assembly_pattern(model);
  pattern.matrix.set_zero();
  PotentialRequest rq;
  rq.energy = &ev.energy;
  rq.gradient = &ev.gradient;
  rq.geometric = mode;
  if (hessian) {
    rq.hessian = &pattern.matrix;
    rq.pattern = &pattern;
  }
  evaluate_gauge_stabilization(model, state, r, rq);
  if (hessian) {
    SparseMatrix K;
    pattern.matrix.to_sparse(K);
    ev.hessian = MatX(K);
  }
  return ev;
}

TEST(GaugeStabilization, GradientAndFullHessianMatchFiniteDifferences) {
  for (unsigned seed = 1; seed <= 4; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937 rng(seed);
    Model model = test::random_model(rng, 4, 3, false);
    model.bodies[0].gauge_stabilization = 1.0;
    const State state = test::random_state(model, rng, 0.2, 3.0);
    const Evaluation ev = evaluate_stabilization(model, state, GeometricStiffness::Full, true);
    VecX num_g(model.dof_count());
    MatX num_h(model.dof_count(), model.dof_count());
    for (int j = 0; j < model.dof_count(); ++j) {
      const Evaluation p = evaluate_stabilization(model, perturbed(state, j, kStep), GeometricStiffness::Full, false);
      const Evaluation m = evaluate_stabilization(model, perturbed(state, j, -kStep), GeometricStiffness::Full, false);
      num_g[j] = (p.energy - m.energy) / (2 * kStep);
      num_h.col(j) = (p.gradient - m.gradient) / (2 * kStep);
    }
    ASSERT_GT(ev.gradient.squaredNorm(), 0.0);
    EXPECT_LT(relative_difference(ev.gradient, num_g), kFiniteDifferenceTolerance);
    // The gradient-only path (no B or J formed) gives the same gradient as the Hessian path.
    const Evaluation g_only = evaluate_stabilization(model, state, GeometricStiffness::Full, false);
    EXPECT_LT(relative_difference(g_only.gradient, ev.gradient), 1e-13);
    EXPECT_NEAR(g_only.energy, ev.energy, 1e-14 * std::abs(ev.energy));
    EXPECT_LT(relative_difference(ev.hessian, num_h), kFiniteDifferenceTolerance);
    const MatX sym = evaluate_stabilization(model, state, GeometricStiffness::Symmetric, true).hessian;
    EXPECT_LT(relative_difference(sym, 0.5 * (ev.hessian + ev.hessian.transpose())), 1e-12);
  }
}

TEST(GaugeStabilization, MatrixFreeProductEqualsAssembledHessian) {
  std::mt19937 rng(21);
  Model model = test::random_model(rng, 4, 3, false);
  model.bodies[0].gauge_stabilization = 1.0;
  const State state = test::random_state(model, rng, 0.2, 2.0);
  FrameRotations r;
  r.update(model, state);
  for (GeometricStiffness mode : {GeometricStiffness::Off, GeometricStiffness::Symmetric}) {
    const MatX H = evaluate_stabilization(model, state, mode, true).hessian;
    const VecX x = VecX::Random(model.dof_count());
    VecX y = VecX::Zero(model.dof_count());
    apply_gauge_stabilization_hessian(model, state, r, mode, x, y);
    ASSERT_GT(y.norm(), 0.0);
    EXPECT_LT(relative_difference(y, H * x), 1e-13);
  }
}

TEST(FrameElasticity, MatrixFreeProductEqualsAssembledHessian) {
  std::mt19937 rng(22);
  const Model model = test::random_model(rng, 4, 3, false);
  test::expect_matrix_free_matches_assembled(model, test::random_state(model, rng, 0.2, 2.0));
}

TEST(GaugeStabilization, VanishesForRigidMotionsAndSeesFrameTwist) {
  std::mt19937 rng(9);
  Model model = test::random_model(rng, 5, 4, true);
  model.bodies[0].gauge_stabilization = 1.0;
  const Quat Q = quat_from_rotation_vector(Vec3(0.3, -2.0, 1.0));
  State s = make_rest_state(model);
  for (int i = 0; i < s.frame_count(); ++i) {
    s.displacement[i] = Q * model.rest_position[i] + Vec3(1, 2, 3) - model.rest_position[i];
    s.orientation[i] = Q * model.rest_orientation[i];
  }
  EXPECT_LT(evaluate_stabilization(model, s, GeometricStiffness::Symmetric, false).energy, 1e-20);
  // Frames turned away from the material rotation are seen.
  Mat3 A;
  A << 1.2, 0.1, 0.0, 0.1, 0.9, 0.05, 0.0, 0.05, 1.1;
  State st = make_rest_state(model);
  for (int i = 0; i < st.frame_count(); ++i) st.displacement[i] = A * model.rest_position[i] - model.rest_position[i];
  // With frames that do not follow, the term is non-zero (it sees the rotation mismatch).
  State twisted = st;
  twisted.orientation[0] = (quat_from_rotation_vector(Vec3(0, 0, 0.5)) * twisted.orientation[0]).normalized();
  EXPECT_GT(evaluate_stabilization(model, twisted, GeometricStiffness::Symmetric, false).energy, 1e-6);
}

}  // namespace
}  // namespace fascia
