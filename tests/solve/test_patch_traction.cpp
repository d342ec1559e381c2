// Traction patch test of a frame body through the scene path: a box with free sides pulled along
// one axis, its symmetry planes and pulled face constrained on the translation along their
// normal and on the rotations (a frame's rotation would move the face's other points: the plane
// is flat only if the frames on it do not turn). The exact state is homogeneous uniaxial stress:
// for Saint Venant-Kirchhoff, with stretch l along the axis, S = E (l^2 - 1) / 2, the force on the
// pulled face l S A (A its reference area) and the elastic energy S^2 / (2 E) V.
//
// Written as a user writes it (`fix: [z]` on the base, `fix: [x]` and `fix: [y]` on the symmetry
// planes, the top translated along z alone), the translation constraints imply those rotations
// (builders/implied_rotations.hpp) and the box is exact as well. Before that rule it carried
// 7.13 N of 10.015 N (docs/validation.md): the frames on a constrained face turned and warped it.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "solve/solve_test_support.hpp"

namespace fascia {
namespace {

using test::model_from_yaml;

struct TractionCase {
  const char* name;
  const char* shape;  ///< shape_function: a linearly consistent one
  const char* grid;   ///< frames along x, y, z
  double poisson;
  double stretch;  ///< the pulled face's displacement over the height (0.5 m)
};

/// The box and the translation constraints of its faces; `rotations` is appended to each
/// face's `fix` list, and `pulled_face_rotations` (if not empty) fixes the pulled face's.
std::string box_yaml(const TractionCase& c, const std::string& rotations, const std::string& pulled_face_rotations) {
  const std::string pull = std::to_string(c.stretch * 0.5);
  std::string yaml = std::string("bodies:\n"
                                 "  - name: box\n"
                                 "    model: frames\n"
                                 "    geometry: {box: {min: [0, 0, 0], max: [1, 1, 0.5]}}\n"
                                 "    frames: {grid: ") + c.grid + "}\n"
                     "    shape_function: " + c.shape + "\n"
                     "    material: {law: stvk, young: 1.0e4, poisson: " + std::to_string(c.poisson) + "}\n"
                     "    density: 1000\n"
                     "constraints:\n"
                     "  - {body: box, region: {box: {min: [-1, -1, -0.001], max: [2, 2, 0.001]}}, fix: [z" + rotations + "]}\n"
                     "  - {body: box, region: {box: {min: [-0.001, -1, -1], max: [0.001, 2, 2]}}, fix: [x" + rotations + "]}\n"
                     "  - {body: box, region: {box: {min: [-1, -0.001, -1], max: [2, 0.001, 2]}}, fix: [y" + rotations + "]}\n"
                     "  - {body: box, region: {box: {min: [-1, -1, 0.499], max: [2, 2, 0.501]}}, translate: [0, 0, " +
                     pull + "], dofs: [z]}\n";
  if (!pulled_face_rotations.empty())
    yaml += "  - {body: box, region: {box: {min: [-1, -1, 0.499], max: [2, 2, 0.501]}}, fix: [" + pulled_face_rotations + "]}\n";
  return yaml + "solver: {kind: static}\n";
}

/// Every constrained face's rotations fixed by hand.
std::string traction_yaml(const TractionCase& c) { return box_yaml(c, ", rx, ry, rz", "rx, ry, rz"); }

/// The same box with translation constraints only, as a user writes them.
std::string plain_traction_yaml(const TractionCase& c) { return box_yaml(c, "", ""); }

class FrameTractionPatch : public ::testing::TestWithParam<TractionCase> {
 protected:
  void expect_exact(const std::string& yaml, std::size_t pulled) const {
    const TractionCase& c = GetParam();
    const RunResult r = run_simulation(model_from_yaml(yaml, "traction.yaml"));
    ASSERT_EQ(r.status, RunStatus::Converged);
    ASSERT_GT(r.reactions.size(), pulled);
    const double young = 1.0e4, area = 1.0, volume = 0.5;
    const double l = 1.0 + c.stretch;
    const double S = young * (l * l - 1.0) / 2.0;
    const double force = l * S * area;
    const double energy = S * S / (2.0 * young) * volume;
    // Relative to the exact values; Newton's residual and round-off set the floor.
    EXPECT_NEAR(r.reactions[pulled].force.z(), force, 1e-7 * force);
    EXPECT_NEAR(r.elastic_energy, energy, 1e-7 * energy);
    // The symmetry planes carry no force along their normals in a uniaxial state.
    EXPECT_LT(std::abs(r.reactions[1].force.x()), 1e-7 * force);
    EXPECT_LT(std::abs(r.reactions[2].force.y()), 1e-7 * force);
  }
};

TEST_P(FrameTractionPatch, UniaxialStressIsExactWithTranslationConstraintsAlone) {
  expect_exact(plain_traction_yaml(GetParam()), 3);
}

TEST_P(FrameTractionPatch, UniaxialStressIsExact) {
  const TractionCase& c = GetParam();
  const RunResult r = run_simulation(model_from_yaml(traction_yaml(c), "traction.yaml"));
  ASSERT_EQ(r.status, RunStatus::Converged);
  ASSERT_EQ(r.reactions.size(), 5u);
  const double young = 1.0e4, area = 1.0, volume = 0.5;
  const double l = 1.0 + c.stretch;
  const double S = young * (l * l - 1.0) / 2.0;
  const double force = l * S * area;
  const double energy = S * S / (2.0 * young) * volume;
  // Relative to the exact values; Newton's residual and round-off set the floor.
  EXPECT_NEAR(r.reactions[3].force.z(), force, 1e-7 * force);
  EXPECT_NEAR(r.elastic_energy, energy, 1e-7 * energy);
  // The symmetry planes carry no force along their normals in a uniaxial state.
  EXPECT_LT(std::abs(r.reactions[1].force.x()), 1e-7 * force);
  EXPECT_LT(std::abs(r.reactions[2].force.y()), 1e-7 * force);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, FrameTractionPatch,
    ::testing::Values(TractionCase{"trilinear_5x5x3", "trilinear", "[5, 5, 3]", 0.3, 1e-3},
                      TractionCase{"trilinear_4x3x6_nearly_incompressible", "trilinear", "[4, 3, 6]", 0.45, 1e-3},
                      TractionCase{"trilinear_large_stretch", "trilinear", "[5, 5, 3]", 0.3, 0.2},
                      TractionCase{"linear_5x5x3", "linear", "[5, 5, 3]", 0.3, 1e-3}),
    [](const ::testing::TestParamInfo<TractionCase>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace fascia
