// THE ACCEPTANCE TEST of the connective tissue (SPEC 6b item 2): an affine motion of all the
// frames of a Poisson-disk cloud gives the exact uniform Green strain at every integration point
// with the default (MLS) shape function; Shepard, which reproduces constants only, does not.
//
// Kinematics (SPEC eq. 8): with x_i = A xbar_i + b and frame rotations R_i = C Rbar_i (C = I, or
// C = the polar rotation of A), R_i lbar_is = C (pbar_s - xbar_i), and
//   F_s = sum_i [(A xbar_i + b + C (pbar_s - xbar_i)) g_is^T + w_is C]
//       = A M_s + b G_s^T + C (pbar_s G_s^T - M_s) + C W_s,
// with M_s = sum_i xbar_i g_is^T, G_s = sum_i g_is, W_s = sum_i w_is. A partition of unity
// gives G_s = 0 and W_s = 1; linear consistency gives M_s = P (the projector onto the cloud's
// hull: I in a volume). Then F_s = A P + C (I - P): A in a volume whatever C, and on a sheet or
// rod A in the hull with the missing directions carried by the frames' rotation C. With
// Shepard M_s != P, and F_s is wrong by (A - C)(M_s - P).
#include <gtest/gtest.h>

#include <cstdio>

#include "fascia/forces/frame_kinematics.hpp"
#include "fascia/math/polar_decomposition.hpp"
#include "fascia/model/state.hpp"
#include "tissue/tissue_test_support.hpp"

namespace fascia::test {
namespace {

/// Strain error allowed for the linearly consistent weights: round-off of O(30) neighbours.
constexpr double kPatchTolerance = 1e-8;
/// Shepard's error must exceed this (it documents the failure, SPEC 6b item 2).
constexpr double kShepardFails = 1e-3;

struct PatchCase {
  const char* name;
  Primitive shape;
  double radius;
  Mat3 projector;  ///< onto the hull of the cloud
};

std::vector<PatchCase> patch_cases() {
  const Vec3 rod_axis = Vec3(0.6, 0.8, 0.0);
  return {{"volume", BoxShape{Vec3(0, 0, 0), Vec3(1.0, 0.7, 0.5)}, 0.1, Mat3::Identity()},
          {"sheet", SheetShape{Vec3(0, 0, 0.3), Vec3(1.2, 0.9, 0.3), 0.02}, 0.1, Vec3(1, 1, 0).asDiagonal()},
          {"rod", RodShape{Vec3(0.2, 0.1, 0.0), Vec3(0.2, 0.1, 0.0) + 1.5 * rod_axis, 1e-4}, 0.06,
           rod_axis * rod_axis.transpose()}};
}

/// Uniform stretch + shear (and a turn), det > 0.
Mat3 affine_map() {
  Mat3 stretch_shear;
  stretch_shear << 1.20, 0.15, -0.05,  //
      0.10, 0.90, 0.20,                //
      -0.08, 0.05, 1.10;
  return Eigen::AngleAxisd(0.4, Vec3(1, -2, 0.5).normalized()).toRotationMatrix() * stretch_shear;
}

struct PatchResult {
  int frames = 0, points = 0;
  double worst = 0.0;  ///< max over points of max |E_s - E_exact|
};

PatchResult patch_error(const PatchCase& c, const std::string& shape_function, bool rotate_frames) {
  Model model;
  add_tissue_body(model, tissue_of(c.shape, c.radius, shape_function));
  const Mat3 A = affine_map();
  const Vec3 b(0.3, -0.7, 1.1);
  const Mat3 C = rotate_frames ? polar_decomposition(A).R : Mat3::Identity();
  State state = make_rest_state(model);
  for (int i = 0; i < model.frame_count(); ++i) {
    const Vec3& x = model.rest_position[static_cast<size_t>(i)];
    state.displacement[static_cast<size_t>(i)] = A * x + b - x;
    state.orientation[static_cast<size_t>(i)] = Quat(C) * model.rest_orientation[static_cast<size_t>(i)];
  }
  const Mat3 F_exact = A * c.projector + C * (Mat3::Identity() - c.projector);
  const Mat3 E_exact = 0.5 * (F_exact.transpose() * F_exact - Mat3::Identity());
  FrameRotations r;
  r.update(model, state);
  const IntegrationTable& t = model.bodies[0].points;
  PatchResult out;
  out.frames = model.frame_count();
  out.points = t.size();
  for (int s = 0; s < t.size(); ++s) {
    const Mat3 E = green_strain(displacement_gradient(t, s, r));
    out.worst = std::max(out.worst, (E - E_exact).cwiseAbs().maxCoeff());
  }
  return out;
}

TEST(TissuePatch, AffineMotionGivesTheExactStrainWithMls) {
  for (const PatchCase& c : patch_cases())
    for (bool rotate : {false, true}) {
      SCOPED_TRACE(std::string(c.name) + (rotate ? ", frames turned by the polar rotation" : ", frames not turned"));
      const PatchResult r = patch_error(c, "mls", rotate);
      std::printf("[ patch    ] mls %s (%s): %d frames, %d points, max |E - E_exact| = %.2e\n", c.name,
                  rotate ? "C = polar(A)" : "C = I", r.frames, r.points, r.worst);
      EXPECT_GT(r.points, 2 * r.frames);  // r / 2.5 for the points: denser than the frames
      EXPECT_LT(r.worst, kPatchTolerance);
    }
}

TEST(TissuePatch, ShepardFailsTheSamePatchTest) {
  for (const PatchCase& c : patch_cases()) {
    SCOPED_TRACE(c.name);
    const PatchResult r = patch_error(c, "shepard", false);
    std::printf("[ patch    ] shepard (k = 8) %s: %d frames, %d points, max |E - E_exact| = %.2e\n", c.name, r.frames,
                r.points, r.worst);
    EXPECT_GT(r.worst, kShepardFails);
  }
}

TEST(TissuePatch, RigidMotionGivesZeroStrain) {
  // A = a large rotation, C = A: F = A, E = 0 with any partition of unity; with MLS to round-off.
  for (const PatchCase& c : patch_cases()) {
    SCOPED_TRACE(c.name);
    Model model;
    add_tissue_body(model, tissue_of(c.shape, c.radius));
    const Mat3 Q = Eigen::AngleAxisd(2.5, Vec3(0.3, 1, -0.4).normalized()).toRotationMatrix();
    State state = make_rest_state(model);
    for (int i = 0; i < model.frame_count(); ++i) {
      const Vec3& x = model.rest_position[static_cast<size_t>(i)];
      state.displacement[static_cast<size_t>(i)] = Q * x + Vec3(5, -3, 2) - x;
      state.orientation[static_cast<size_t>(i)] = Quat(Q) * model.rest_orientation[static_cast<size_t>(i)];
    }
    FrameRotations r;
    r.update(model, state);
    const IntegrationTable& t = model.bodies[0].points;
    double worst = 0.0;
    for (int s = 0; s < t.size(); ++s) worst = std::max(worst, green_strain(displacement_gradient(t, s, r)).cwiseAbs().maxCoeff());
    EXPECT_LT(worst, 1e-12);
  }
}

}  // namespace
}  // namespace fascia::test
