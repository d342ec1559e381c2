// Whole-model checks of bodies with points through a sheet's thickness and over a rod's
// section, with their condensed laws: strain free at rest, zero energy and force under rigid
// motions, forces = -dU/dq and the full tangent = d(dU/dq)/dq by central finite differences at
// random large rotations (SPEC section 4).
#include <gtest/gtest.h>

#include <random>

#include "fascia/potentials/potential_list.hpp"
#include "fascia/forces/frame_elasticity.hpp"
#include "fascia/forces/frame_kinematics.hpp"
#include "fascia/math/rotation.hpp"
#include "fascia/scene/scene_loader.hpp"
#include "fascia/builders/build_model.hpp"
#include "util/random_model.hpp"
#include "util/tolerance.hpp"

namespace fascia {
namespace {

using test::kFiniteDifferenceTolerance;
using test::relative_difference;

constexpr double kStep = 1e-6;  // central-difference step on DOF of size ~1 (m, rad)

struct Evaluation {
  double energy = 0.0;
  VecX gradient;
  MatX hessian;
};

Evaluation evaluate(const Model& model, const State& state, bool with_hessian) {
  FrameRotations r;
  r.update(model, state);
  Evaluation ev;
  ev.gradient = VecX::Zero(model.dof_count());
  AssemblyPattern pattern = build_assembly_pattern(model);
  pattern.matrix.set_zero();
  PotentialRequest rq;
  rq.energy = &ev.energy;
  rq.gradient = &ev.gradient;
  rq.geometric = GeometricStiffness::Full;
  if (with_hessian) {
    rq.hessian = &pattern.matrix;
    rq.pattern = &pattern;
  }
  evaluate_elasticity(model, state, r, rq);
  if (with_hessian) {
    SparseMatrix K;
    pattern.matrix.to_sparse(K);
    ev.hessian = MatX(K);
  }
  return ev;
}

/// A 3 x 3-frame sheet normal to y with 3 points through its thickness, and a 3-frame rod along
/// a diagonal with 2 rings x 5 angles over its section (unit-size, soft: energies of order 1).
std::vector<Model> thin_models() {
  const std::string sheet = R"(bodies:
  - name: s
    geometry: {sheet: {min: [0, 0, 0], max: [1, 0, 1], thickness: 0.2}}
    frames: {grid: [3, 3]}
    integration: {per_cell: 1, through_thickness: 3}
    material: {young: 10, poisson: 0.3}
    density: 1
)";
  const std::string rod = R"(bodies:
  - name: r
    geometry: {rod: {from: [0, 0, 0], to: [1, 1, 0.5], area: 0.05}}
    frames: {grid: [3]}
    integration: {per_cell: 1, section_rings: 2, section_angles: 5}
    material: {young: 10, poisson: 0.3}
    density: 1
)";
  return {build_model(load_scene_from_string(sheet, "sheet.yaml")), build_model(load_scene_from_string(rod, "rod.yaml"))};
}

TEST(ThinDerivatives, RestIsStrainFreeAndRigidMotionsCostNothing) {
  std::mt19937 rng(3);
  for (const Model& model : thin_models()) {
    SCOPED_TRACE(model.bodies[0].law->name());
    const State rest = make_rest_state(model);
    FrameRotations r;
    r.update(model, rest);
    const IntegrationTable& t = model.bodies[0].points;
    for (int s = 0; s < t.size(); ++s)
      EXPECT_LT((deformation_gradient(t, s, rest, r) - Mat3::Identity()).norm(), test::kRoundoffTolerance);
    // A rigid motion: every frame turned by Q about a point and translated.
    State moved = rest;
    const Quat Q = test::random_rotation(rng, 2.5);
    const Vec3 c = test::random_vector(rng), d = test::random_vector(rng);
    for (int i = 0; i < model.frame_count(); ++i) {
      const Vec3 x = model.rest_position[i];
      moved.displacement[i] = c + Q * (x - c) + d - x;
      moved.orientation[i] = (Q * rest.orientation[i]).normalized();
    }
    const Evaluation ev = evaluate(model, moved, false);
    const Evaluation bent = evaluate(model, test::random_state(model, rng, 0.1, 0.5), false);
    ASSERT_GT(bent.energy, 0.0);
    EXPECT_LT(std::abs(ev.energy), test::kRoundoffTolerance * bent.energy);
    EXPECT_LT(ev.gradient.norm(), test::kRoundoffTolerance * bent.gradient.norm());
  }
}

TEST(ThinDerivatives, ForcesAndFullTangentMatchFiniteDifferences) {
  std::mt19937 rng(5);
  for (const Model& model : thin_models()) {
    SCOPED_TRACE(model.bodies[0].law->name());
    const State state = test::random_state(model, rng, 0.2, 2.0);
    const Evaluation ev = evaluate(model, state, true);
    VecX dU(model.dof_count());
    MatX dG(model.dof_count(), model.dof_count());
    for (int j = 0; j < model.dof_count(); ++j) {
      const Evaluation p = evaluate(model, test::perturbed(state, j, kStep), false);
      const Evaluation m = evaluate(model, test::perturbed(state, j, -kStep), false);
      dU[j] = (p.energy - m.energy) / (2 * kStep);
      dG.col(j) = (p.gradient - m.gradient) / (2 * kStep);
    }
    ASSERT_GT(ev.gradient.squaredNorm(), 0.0);
    EXPECT_LT(relative_difference(ev.gradient, dU), kFiniteDifferenceTolerance);
    EXPECT_LT(relative_difference(ev.hessian, dG), kFiniteDifferenceTolerance);
  }
}

}  // namespace
}  // namespace fascia
