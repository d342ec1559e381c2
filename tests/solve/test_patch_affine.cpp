// Affine patch tests solved to equilibrium (SPEC sections 2 and 6b): the boundary frames are
// moved by x -> A x + b with their rotations prescribed, the interior frames are free. With
// rigid frames that all share one rotation Q, every skinned point moves affinely and F = A at
// every integration point (any Q: the terms of eq. 8 cancel for a linearly consistent partition
// of unity), and a uniform stress exerts no force and no torque on an interior frame, so the
// static solve must reproduce the affine field exactly. The gauge stabilisation vanishes only
// when Q is the polar rotation of A (Q = I for a symmetric A).
#include <gtest/gtest.h>

#include <functional>
#include <iostream>

#include "fascia/forces/frame_kinematics.hpp"
#include "fascia/forces/gauge_stabilization.hpp"
#include "fascia/math/rotation.hpp"
#include "solve/solve_test_support.hpp"

namespace fascia {
namespace {

using test::model_from_yaml;
using test::polar_rotation;

/// Relative reproduction of the affine field (frame displacements, F): Newton is run to a
/// relative residual of 1e-13 and the systems are well conditioned, so the error is round-off
/// amplified by the condition number.
constexpr double kPatchTolerance = 1e-8;

/// Symmetric stretch with small shears (the exact case with frames at rest, Q = I).
Mat3 symmetric_stretch() {
  Mat3 A;
  A << 1.01, 0.003, 0.001,
       0.003, 0.995, 0.002,
       0.001, 0.002, 1.004;
  return A;
}

/// The non-symmetric stretch and shear of the brief.
Mat3 sheared_stretch() {
  Mat3 A;
  A << 1.01, 0.003, 0.0,
       0.0, 0.995, 0.002,
       0.001, 0.0, 1.004;
  return A;
}

struct PatchResult {
  double frame_error = 0.0;     ///< max |u_i - (A x_i + b - x_i)| / max |A x + b - x| over interior frames
  double rotation_error = 0.0;  ///< max |R_i - Q| over interior frames
  double f_error = 0.0;         ///< max |F_s - A| / |A| over the integration points
  double point_error = 0.0;     ///< max skinned-point error / max expected displacement
  int interior = 0;
  bool converged = false;
  int iterations = 0;
};

/// Prescribes the affine map on the frames where `boundary` holds (positions A x + b, rotation
/// Q), solves, and measures the reproduction.
PatchResult run_patch(Model model, const Mat3& A, const Vec3& b, const Mat3& Q,
                      const std::function<bool(const Vec3&)>& boundary, double stabilization) {
  model.bodies[0].gauge_stabilization = stabilization;
  model.gravity = Vec3::Zero();
  model.constraints.clear();
  model.solver.tolerance = 1e-13;
  model.solver.load_steps = 1;
  const Eigen::AngleAxisd turn(Q);
  double scale = 0.0;
  PatchResult out;
  for (int i = 0; i < model.frame_count(); ++i) {
    const Vec3& x = model.rest_position[i];
    scale = std::max(scale, (A * x + b - x).norm());
    if (!boundary(x)) {
      ++out.interior;
      continue;
    }
    Constraint position;
    position.kind = ConstraintKind::Translate;
    position.frames = {i};
    position.dofs = {true, true, true, false, false, false};
    position.translation = A * x + b - x;
    model.constraints.push_back(position);
    Constraint rotation;  // orientation only: Q R_rest
    rotation.kind = ConstraintKind::Rotate;
    rotation.frames = {i};
    rotation.dofs = {false, false, false, true, true, true};
    rotation.axis = turn.axis();
    rotation.angle = turn.angle();
    rotation.center = x;
    model.constraints.push_back(rotation);
  }
  const RunResult r = run_simulation(model);
  out.converged = r.report.converged;
  out.iterations = r.report.newton_iterations;
  EXPECT_TRUE(r.report.converged) << r.report.message;
  for (int i = 0; i < model.frame_count(); ++i) {
    const Vec3& x = model.rest_position[i];
    if (boundary(x)) continue;
    out.frame_error = std::max(out.frame_error, (r.state.displacement[i] - (A * x + b - x)).norm() / scale);
    const Mat3 R = r.state.orientation[i].toRotationMatrix() * model.rest_orientation[i].toRotationMatrix().transpose();
    out.rotation_error = std::max(out.rotation_error, (R - Q).norm());
  }
  FrameRotations rot;
  rot.update(model, r.state);
  const IntegrationTable& t = model.bodies[0].points;
  for (int s = 0; s < t.size(); ++s) {
    const Mat3 F = deformation_gradient(t, s, r.state, rot);
    out.f_error = std::max(out.f_error, (F - A).norm() / A.norm());
    const Vec3 p = skinned_position(t, s, r.state, rot);
    out.point_error = std::max(out.point_error, (p - (A * t.rest_position[s] + b)).norm() / scale);
  }
  return out;
}

void print(const char* what, const PatchResult& p) {
  std::cout << "[ patch   ] " << what << ": " << p.interior << " interior frames, " << p.iterations
            << " Newton iterations, frame error " << p.frame_error << ", rotation error " << p.rotation_error
            << ", F error " << p.f_error << ", point error " << p.point_error << "\n";
}

void expect_exact(const PatchResult& p) {
  EXPECT_TRUE(p.converged);
  EXPECT_GT(p.interior, 0);
  EXPECT_LT(p.frame_error, kPatchTolerance);
  EXPECT_LT(p.rotation_error, kPatchTolerance);
  EXPECT_LT(p.f_error, kPatchTolerance);
  EXPECT_LT(p.point_error, kPatchTolerance);
}

std::string box_yaml(const std::string& shape) {
  return "bodies:\n"
         "  - name: cube\n"
         "    geometry: {box: {min: [0, 0, 0], max: [3, 3, 3]}}\n"
         "    frames: {grid: [4, 4, 4]}\n"
         "    integration: {per_cell: 2}\n"
         "    shape_function: " + shape + "\n"
         "    material: {law: stvk, young: 1.0e4, poisson: 0.3}\n"
         "    mass: 27\n";
}

bool on_box_boundary(const Vec3& x) {
  constexpr double eps = 1e-9;
  for (int a = 0; a < 3; ++a)
    if (x[a] < eps || x[a] > 3.0 - eps) return true;
  return false;
}

const Vec3 kOffset(0.02, -0.01, 0.03);

TEST(AffinePatch, BoxSymmetricStretchFramesAtRest) {
  for (const char* shape : {"trilinear", "linear"}) {
    SCOPED_TRACE(shape);
    const Model model = model_from_yaml(box_yaml(shape));
    const PatchResult p = run_patch(model, symmetric_stretch(), kOffset, Mat3::Identity(), on_box_boundary,
                                    kDefaultGaugeStabilization);
    print((std::string(shape) + " box, symmetric A, Q = I").c_str(), p);
    EXPECT_EQ(p.interior, 8);
    expect_exact(p);
  }
}

TEST(AffinePatch, BoxShearWithPolarRotation) {
  // Non-symmetric A: the frames turned by the polar rotation of A reproduce it exactly, with
  // the stabilisation on (it vanishes there).
  for (const char* shape : {"trilinear", "linear"}) {
    SCOPED_TRACE(shape);
    const Model model = model_from_yaml(box_yaml(shape));
    const Mat3 A = sheared_stretch();
    const PatchResult p = run_patch(model, A, kOffset, polar_rotation(A), on_box_boundary,
                                    kDefaultGaugeStabilization);
    print((std::string(shape) + " box, sheared A, Q = polar(A)").c_str(), p);
    expect_exact(p);
  }
}

TEST(AffinePatch, BoxShearFramesAtRestWithoutStabilization) {
  // Non-symmetric A with the frames held at rest: F = A and no torque on interior frames from
  // the elasticity, so the unstabilised model reproduces it too.
  for (const char* shape : {"trilinear", "linear"}) {
    SCOPED_TRACE(shape);
    const Model model = model_from_yaml(box_yaml(shape));
    const PatchResult p = run_patch(model, sheared_stretch(), kOffset, Mat3::Identity(), on_box_boundary, 0.0);
    print((std::string(shape) + " box, sheared A, Q = I, no stabilisation").c_str(), p);
    expect_exact(p);
  }
}

/// With the stabilisation on, frames held at rest under a non-symmetric A are not at the
/// material's rotation: the interior frames turn towards it by an amount proportional to the
/// stabilisation factor, and F departs from A by about as much (measured with the default 1e-7:
/// frame positions 3e-10 to 1.2e-9, F 3e-10 to 5e-10, rotations 8e-10 to 2e-9; ten times more
/// with 1e-6).
constexpr double kStabilizedShearTolerance = 1e-6;

TEST(AffinePatch, BoxShearFramesAtRestWithStabilization) {
  for (const char* shape : {"trilinear", "linear"}) {
    SCOPED_TRACE(shape);
    const Model model = model_from_yaml(box_yaml(shape));
    const PatchResult p = run_patch(model, sheared_stretch(), kOffset, Mat3::Identity(), on_box_boundary,
                                    kDefaultGaugeStabilization);
    print((std::string(shape) + " box, sheared A, Q = I, stabilised").c_str(), p);
    EXPECT_TRUE(p.converged);
    EXPECT_LT(p.frame_error, kStabilizedShearTolerance);
    EXPECT_LT(p.f_error, kStabilizedShearTolerance);
  }
}

TEST(AffinePatch, SheetInPlaneStretch) {
  for (const char* shape : {"trilinear", "linear"}) {
    SCOPED_TRACE(shape);
    const Model model = model_from_yaml(
        "bodies:\n"
        "  - name: sheet\n"
        "    geometry: {sheet: {min: [0, 0, 0], max: [3, 3, 0], thickness: 0.1}}\n"
        "    frames: {grid: [4, 4]}\n"
        "    integration: {per_cell: 2}\n"
        "    shape_function: " + std::string(shape) + "\n"
        "    material: {law: stvk, young: 1.0e4, poisson: 0.3}\n"
        "    mass: 1\n");
    Mat3 A = Mat3::Identity();  // in-plane stretch and shear; the normal direction is untouched
    A(0, 0) = 1.01;
    A(1, 1) = 1.005;
    A(0, 1) = A(1, 0) = 0.002;
    const auto boundary = [](const Vec3& x) {
      constexpr double eps = 1e-9;
      return x.x() < eps || x.x() > 3.0 - eps || x.y() < eps || x.y() > 3.0 - eps;
    };
    const PatchResult p = run_patch(model, A, Vec3(0.01, 0.02, 0.0), Mat3::Identity(), boundary,
                                    kDefaultGaugeStabilization);
    print((std::string(shape) + " sheet, in-plane stretch").c_str(), p);
    EXPECT_EQ(p.interior, 4);
    expect_exact(p);
  }
}

TEST(AffinePatch, RodAxialStretch) {
  for (const char* shape : {"trilinear", "linear"}) {
    SCOPED_TRACE(shape);
    const Model model = model_from_yaml(
        "bodies:\n"
        "  - name: rod\n"
        "    geometry: {rod: {from: [0, 0, 0], to: [3, 0, 0], area: 0.01}}\n"
        "    frames: {grid: [6]}\n"
        "    integration: {per_cell: 2}\n"
        "    shape_function: " + std::string(shape) + "\n"
        "    material: {law: stvk, young: 1.0e4, poisson: 0.3}\n"
        "    mass: 1\n");
    Mat3 A = Mat3::Identity();
    A(0, 0) = 1.01;
    const auto boundary = [](const Vec3& x) { return x.x() < 1e-9 || x.x() > 3.0 - 1e-9; };
    const PatchResult p = run_patch(model, A, Vec3(0.01, 0.0, 0.0), Mat3::Identity(), boundary,
                                    kDefaultGaugeStabilization);
    print((std::string(shape) + " rod, axial stretch").c_str(), p);
    EXPECT_EQ(p.interior, 4);
    expect_exact(p);
  }
}

}  // namespace
}  // namespace fascia
