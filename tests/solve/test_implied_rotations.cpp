// The rotations that translation constraints on a frame body imply (builders/implied_rotations.hpp):
// a face fixed along its normal holds the two rotations that tilt it, a face fixed along one of
// its own directions the turn within its plane, an edge the turns off its axis, a lone frame none;
// on a grid of frames through scene files, and on hand-made stencils.
#include <gtest/gtest.h>

#include <string>

#include "fascia/builders/implied_rotations.hpp"
#include "solve/solve_test_support.hpp"

namespace fascia {
namespace {

using test::model_from_yaml;

Model box_with(const std::string& constraint) {
  return model_from_yaml(
      "bodies:\n"
      "  - name: box\n"
      "    model: frames\n"
      "    geometry: {box: {min: [0, 0, 0], max: [2, 1, 1]}}\n"
      "    frames: {grid: [5, 3, 3]}\n"
      "    material: {young: 1.0e4, poisson: 0.3}\n"
      "    density: 1000\n"
      "constraints:\n"
      "  - " + constraint + "\n"
      "solver: {kind: static}\n",
      "implied.yaml");
}

/// The rotations held on every frame of the model's only constraint, as "rx ry rz" flags; fails
/// if its frames differ.
std::array<bool, 3> held(const Model& m) {
  const Constraint& c = m.constraints.at(0);
  if (c.held_rotations.empty()) return {false, false, false};
  for (const auto& h : c.held_rotations) EXPECT_EQ(h, c.held_rotations.front());
  return c.held_rotations.front();
}

using Axes = std::array<bool, 3>;

struct HoldCase {
  const char* what;
  const char* region;
  const char* constraint;  ///< the constraint's kind and DOF
  Axes held;
};

constexpr const char* kBase = "{box: {min: [-1, -1, -0.01], max: [3, 2, 0.01]}}";  // the face z = 0
constexpr const char* kEdge = "{box: {min: [-1, -0.01, -0.01], max: [3, 0.01, 0.01]}}";  // y = z = 0, along x

TEST(ImpliedRotations, FacesEdgesAndLoneFramesHoldWhatMovesThemAlongTheConstrainedAxes) {
  const HoldCase cases[] = {
      {"a face fixed along its normal: the tilts", kBase, "fix: [z]", {true, true, false}},
      {"the plane x = 0 fixed in x", "{box: {min: [-0.01, -1, -1], max: [0.01, 2, 2]}}", "fix: [x]", {false, true, true}},
      {"a face fixed along an in-plane axis: its in-plane turn", kBase, "fix: [x]", {false, false, true}},
      {"a face fixed in every direction: a clamp", kBase, "fix: [x, y, z]", {true, true, true}},
      {"a translated face: as a fixed one", "{box: {min: [-1, -1, 0.99], max: [3, 2, 1.01]}}",
       "translate: [0, 0, 0.01], dofs: [z]", {true, true, false}},
      {"an edge fixed in z: the turn about y lifts it", kEdge, "fix: [z]", {false, true, false}},
      {"an edge fixed in x, y, z: a hinge about its axis", kEdge, "fix: [x, y, z]", {false, true, true}},
      {"a lone frame: free", "{sphere: {center: [0, 0, 0], radius: 0.01}}", "fix: [x, y, z]", {false, false, false}},
  };
  for (const HoldCase& c : cases)
    EXPECT_EQ(held(box_with(std::string("{body: box, region: ") + c.region + ", " + c.constraint + "}")), c.held)
        << c.what;
}

TEST(ImpliedRotations, RotationsListedByTheUserAreTakenAsWritten) {
  const Model m = box_with("{body: box, region: {box: {min: [-1, -1, -0.01], max: [3, 2, 0.01]}}, fix: [z, rx]}");
  EXPECT_TRUE(m.constraints[0].held_rotations.empty());
  EXPECT_TRUE(m.constraints[0].holds(0, 3));
  EXPECT_FALSE(m.constraints[0].holds(0, 4));
}

/// A body of frames at `positions` whose one integration point has them all in its stencil
/// (or, with `shared` false, one point each).
Model frames_at(const std::vector<Vec3>& positions, bool shared) {
  Model m;
  m.rest_position = positions;
  m.bodies.resize(1);
  m.bodies[0].name = "b";
  SkinningTable& t = m.bodies[0].points;
  t.offset = {0};
  for (std::size_t i = 0; i < positions.size(); ++i) {
    t.frame.push_back(static_cast<int>(i));
    if (!shared || i + 1 == positions.size()) {
      t.rest_position.push_back(positions[i]);
      t.offset.push_back(static_cast<int>(t.frame.size()));
    }
  }
  return m;
}

TEST(ImpliedRotations, FramesThatShareNoPointAreLoneSupports) {
  const Model m = frames_at({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)}, false);
  EXPECT_TRUE(implied_rotation_holds(m, 0, {0, 1, 2}, {true, true, true}).empty());  // none held
  const Model shared = frames_at({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)}, true);
  for (const auto& h : implied_rotation_holds(shared, 0, {0, 1, 2}, {false, false, true})) EXPECT_EQ(h, (Axes{true, true, false}));
}

TEST(ImpliedRotations, AnObliqueEdgeIsAClearError) {
  // Two frames on a diagonal: the rotation that lifts them along z is about [1, -1, 0], which no
  // axis mask holds. Fixed in z only along a line of x: fine (a hinge about x).
  const Model m = frames_at({Vec3(0, 0, 0), Vec3(1, 1, 0)}, true);
  try {
    implied_rotation_holds(m, 0, {0, 1}, {false, false, true});
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("oblique"), std::string::npos) << e.what();
  }
  const Model line = frames_at({Vec3(0, 0, 0), Vec3(1, 0, 0)}, true);
  EXPECT_EQ(implied_rotation_holds(line, 0, {0, 1}, {false, false, true})[1], (Axes{false, true, false}));
}

TEST(ImpliedRotations, FemAndShellBodiesAreLeftAsTheyAre) {
  const Model m = model_from_yaml(
      "bodies:\n"
      "  - name: block\n"
      "    model: fem_hex\n"
      "    geometry: {box: {min: [0, 0, 0], max: [1, 1, 1]}}\n"
      "    mesh: {grid: [2, 2, 2]}\n"
      "    material: {young: 1.0e4, poisson: 0.3}\n"
      "    density: 1000\n"
      "constraints:\n"
      "  - {body: block, region: {box: {min: [-1, -1, -0.01], max: [2, 2, 0.01]}}, fix: [z]}\n"
      "solver: {kind: static}\n");
  EXPECT_TRUE(m.constraints[0].held_rotations.empty());
}

}  // namespace
}  // namespace fascia

namespace fascia {
namespace {

// A cantilever clamped twice at its root (`fix: all`, then `fix: [x, y, z]` on the same face)
// and a face translation whose implied rotations a second constraint also lists: each held DOF
// reports its support once, in the last constraint that holds it, so the reactions balance the
// load exactly (before, the doubly held DOF counted twice).
TEST(ConstraintReactions, ADofHeldTwiceIsReportedOnceByTheLastConstraint) {
  const std::string yaml =
      "bodies:\n"
      "  - name: beam\n"
      "    geometry: {box: {min: [0, -0.5, -0.5], max: [4, 0.5, 0.5]}}\n"
      "    frames: {grid: [9, 3, 3]}\n"
      "    material: {young: 1.0e5, poisson: 0.3}\n"
      "    density: 100\n"
      "constraints:\n"
      "  - {body: beam, region: {box: {min: [-0.001, -1, -1], max: [0.001, 1, 1]}}, fix: all}\n"
      "  - {body: beam, region: {box: {min: [-0.001, -1, -1], max: [0.001, 1, 1]}}, fix: [x, y, z]}\n"
      "loads:\n"
      "  - {body: beam, point: [4, 0, 0], force: [0, 0, -2]}\n"
      "solver: {kind: static}\n";
  const RunResult r = run_simulation(model_from_yaml(yaml, "twice.yaml"));
  ASSERT_EQ(r.status, RunStatus::Converged);
  ASSERT_EQ(r.reactions.size(), 2u);
  // The translations belong to the second constraint, the rotations to the first.
  EXPECT_EQ(r.reactions[0].force, Vec3::Zero());
  EXPECT_NEAR(r.reactions[1].force.z(), 2.0, 1e-8);
  const Vec3 total = r.reactions[0].force + r.reactions[1].force;
  EXPECT_LT((total - Vec3(0, 0, 2)).norm(), 1e-8);
  // Moments about the root's centre: the first constraint's torque plus the second's balance
  // the load's 4 m x 2 N = 8 N m about y (the second's torque is that of its forces about the
  // same centroid), up to the tip's shortening under its 5 mm deflection (about 1e-5 m).
  const Vec3 moment = r.reactions[0].torque + r.reactions[1].torque;
  EXPECT_NEAR(moment.y(), -8.0, 1e-3);
}

}  // namespace
}  // namespace fascia
