// Distributed loads from scene files (`force_density` and `pressure` under `loads:`, optionally
// on a `region`), run with default settings through the library as `fascia run` does, against
// exact answers: the reactions of a held body equal the force density times the loaded volume, a
// pressure on one face of a block gives the uniaxial displacement p L / E (and nu p / E across),
// a pressure on a closed surface sums to zero, a pressure on part of a shell plate sums to p
// times the area of the triangles whose centroid is in the region.

#include <gtest/gtest.h>

#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include "fascia/math/types.hpp"
#include "fascia/scene/scene_loader.hpp"
#include "fascia/builders/build_model.hpp"
#include "fascia/sim/simulation.hpp"

namespace fascia {
namespace {

/// Dead loads are summed exactly (round-off of the per-node shares).
constexpr double kSumTolerance = 1e-12;
/// Reactions and displacements of a Newton solve to the default relative tolerance 1e-10.
constexpr double kSolveTolerance = 1e-8;

Model model_of(const std::string& yaml) { return build_model(load_scene_from_string(yaml, "scene.yaml")); }

/// Sum of the model's dead loads: frame forces and point forces (a point force's weights sum to
/// the share of the force its frames carry: one for a skinned point).
Vec3 applied_total(const Model& model) {
  Vec3 total = Vec3::Zero();
  for (const FrameForce& f : model.frame_forces) total += f.force;
  for (const PointForce& p : model.point_forces) {
    double w = 0.0;
    for (int e = p.point.begin(0); e < p.point.end(0); ++e) w += p.point.weight[e];
    total += w * p.force;
  }
  return total;
}

RunResult run(const Model& model) {
  RunResult r = run_simulation(model);
  EXPECT_TRUE(r.report.converged) << r.report.message;
  return r;
}

Vec3 reaction_total(const RunResult& r) {
  Vec3 total = Vec3::Zero();
  for (const Reaction& c : r.reactions) total += c.force;
  return total;
}

void expect_vec_near(const Vec3& got, const Vec3& want, double tol) {
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], want[k], tol) << "component " << k;
}

/// A 2 x 1 x 1 m block held at x = 0; `body` is the model and mesh keys, `load` one load entry.
std::string held_block(const std::string& body, const std::string& load) {
  return "bodies:\n"
         "  - name: block\n" + body +
         "    geometry: {box: {min: [0, 0, 0], max: [2, 1, 1]}}\n"
         "    material: {young: 1.0e6, poisson: 0.3}\n"
         "    density: 1000\n"
         "constraints:\n"
         "  - {body: block, region: {box: {min: [0, 0, 0], max: [0, 1, 1]}}, fix: all}\n"
         "loads:\n"
         "  - " + load + "\n";
}

const std::string kFrames = "    model: frames\n    frames: {grid: [5, 3, 3]}\n";
const std::string kHex = "    model: fem_hex\n    mesh: {grid: [4, 2, 2]}\n";
const std::string kTet = "    model: fem_tet\n    mesh: {grid: [4, 2, 2]}\n";

TEST(SceneLoads, BodyForceOnFrameBodyEqualsDensityTimesVolume) {
  // Whole body: V = 2 m^3, f = -1000 N/m^3 along z: the clamp carries +2000 N.
  const Model whole = model_of(held_block(kFrames, "{body: block, force_density: [0, 0, -1000]}"));
  expect_vec_near(applied_total(whole), Vec3(0, 0, -2000), kSumTolerance * 2000);
  expect_vec_near(reaction_total(run(whole)), Vec3(0, 0, 2000), kSolveTolerance * 2000);
  // The half x in [1, 2]: cells of 0.5 m, so exactly the points of 1 m^3 (Gauss points lie
  // inside cells): 1000 N.
  const Model half = model_of(held_block(
      kFrames, "{body: block, region: {box: {min: [1, 0, 0], max: [2, 1, 1]}}, force_density: [0, 0, -1000]}"));
  expect_vec_near(applied_total(half), Vec3(0, 0, -1000), kSumTolerance * 1000);
  expect_vec_near(reaction_total(run(half)), Vec3(0, 0, 1000), kSolveTolerance * 1000);
}

TEST(SceneLoads, BodyForceOnTissueEqualsDensityTimesRegionVolume) {
  // examples/tissue_hanging_block.yaml: an MLS tissue (region 1 x 1 x 0.5 m, point volumes
  // scaled to the region's exact measure) between two FEM blocks, the upper one held. A force
  // density of -2000 N/m^3 on the tissue adds 1000 N to the weight of the 1050 kg of all three.
  std::ifstream in(std::string(FASCIA_SOURCE_DIR) + "/examples/tissue_hanging_block.yaml");
  std::ostringstream text;
  text << in.rdbuf();
  const std::string scene = text.str() + "loads:\n  - {body: tissue, force_density: [0, 0, -2000]}\n";
  const Model m = build_model(load_scene_from_string(scene, std::string(FASCIA_SOURCE_DIR) + "/examples/scene.yaml"));
  expect_vec_near(applied_total(m), Vec3(0, 0, -1000), kSumTolerance * 1000);
  const double expected = 1050 * 9.81 + 1000;
  expect_vec_near(reaction_total(run(m)), Vec3(0, 0, expected), kSolveTolerance * expected);
  // A pressure on the tissue's closed box surface sums to zero.
  const Model p = build_model(load_scene_from_string(text.str() + "loads:\n  - {body: tissue, pressure: 100}\n", "scene.yaml"));
  expect_vec_near(applied_total(p), Vec3::Zero(), kSumTolerance * 100 * 4);
}

TEST(SceneLoads, BodyForceOnFemBodiesEqualsDensityTimesVolume) {
  for (const std::string& mesh : {kHex, kTet}) {
    SCOPED_TRACE(mesh);
    const Model whole = model_of(held_block(mesh, "{body: block, force_density: [0, 500, 0]}"));
    expect_vec_near(applied_total(whole), Vec3(0, 1000, 0), kSumTolerance * 1000);
    expect_vec_near(reaction_total(run(whole)), Vec3(0, -1000, 0), kSolveTolerance * 1000);
    // Elements whose centroid has x >= 1: 1 m^3.
    const Model half = model_of(held_block(
        mesh, "{body: block, region: {box: {min: [1, -1, -1], max: [3, 2, 2]}}, force_density: [0, 500, 0]}"));
    expect_vec_near(applied_total(half), Vec3(0, 500, 0), kSumTolerance * 500);
  }
}

TEST(SceneLoads, BodyForceOnShellIsDensityTimesAreaTimesThickness) {
  const Model m = model_of(
      "bodies:\n"
      "  - name: plate\n"
      "    model: shell\n"
      "    thickness: 0.01\n"
      "    geometry: {sheet: {min: [0, 0, 0], max: [1, 1, 0], thickness: 0.01}}\n"
      "    mesh: {grid: [4, 4]}\n"
      "    material: {young: 1.0e9, poisson: 0.3}\n"
      "    density: 7800\n"
      "loads:\n"
      "  - {body: plate, force_density: [0, 0, -2000]}\n");
  expect_vec_near(applied_total(m), Vec3(0, 0, -20.0), kSumTolerance * 20.0);
}

TEST(SceneLoads, PressureOnOneFaceOfFemBlockIsUniaxial) {
  // Symmetry planes x = 0, y = 0, z = 0; p = 1000 Pa on x = 2. Uniaxial stress -p: the end moves
  // by -p L / E = -2e-3 m, the sides by nu p / E = 3e-4 m (exact for trilinear hexahedra, and
  // the corotational element is linear under a stretch without rotation).
  for (const std::string& mesh : {kHex, kTet}) {
    SCOPED_TRACE(mesh);
    const Model m = model_of(
        "bodies:\n"
        "  - name: block\n" + mesh +
        "    geometry: {box: {min: [0, 0, 0], max: [2, 1, 1]}}\n"
        "    material: {young: 1.0e6, poisson: 0.3}\n"
        "    density: 1000\n"
        "constraints:\n"
        "  - {body: block, region: {box: {min: [0, 0, 0], max: [0, 1, 1]}}, fix: [x]}\n"
        "  - {body: block, region: {box: {min: [0, 0, 0], max: [2, 0, 1]}}, fix: [y]}\n"
        "  - {body: block, region: {box: {min: [0, 0, 0], max: [2, 1, 0]}}, fix: [z]}\n"
        "loads:\n"
        "  - {body: block, region: {box: {min: [2, 0, 0], max: [2, 1, 1]}}, pressure: 1000}\n"
        "probes:\n"
        "  - {name: end, body: block, point: [2, 1, 1]}\n");
    expect_vec_near(applied_total(m), Vec3(-1000, 0, 0), kSumTolerance * 1000);
    const RunResult r = run(m);
    EXPECT_NEAR(r.probes[0].displacement.x(), -2e-3, kSolveTolerance * 2e-3);
    EXPECT_NEAR(r.probes[0].displacement.y(), 3e-4, kSolveTolerance * 2e-3);
    EXPECT_NEAR(r.probes[0].displacement.z(), 3e-4, kSolveTolerance * 2e-3);
    EXPECT_NEAR(r.reactions[0].force.x(), 1000.0, kSolveTolerance * 1000);
  }
}

TEST(SceneLoads, PressureOnClosedSurfacesSumsToZero) {
  // FEM blocks and a frame block: the whole boundary (10 m^2); the x = 2 face alone carries -p x 1 m^2.
  for (const std::string& body : {kHex, kTet, kFrames}) {
    SCOPED_TRACE(body);
    const Model m = model_of(held_block(body, "{body: block, pressure: 1000}"));
    expect_vec_near(applied_total(m), Vec3::Zero(), kSumTolerance * 1000 * 10);
    const Model face = model_of(held_block(body, "{body: block, region: {box: {min: [2, 0, 0], max: [2, 1, 1]}}, pressure: 1000}"));
    expect_vec_near(applied_total(face), Vec3(-1000, 0, 0), kSumTolerance * 1000);
    expect_vec_near(reaction_total(run(face)), Vec3(1000, 0, 0), kSolveTolerance * 1000);
  }
  // A closed shell from gmsh (the figure 12 bladder, in mm).
  const Model bladder = model_of(
      "units: mm\n"
      "bodies:\n"
      "  - name: bladder\n"
      "    model: shell\n"
      "    thickness: 3\n"
      "    mesh: {file: " FASCIA_SOURCE_DIR "/examples/meshes/figure12_bladder.msh}\n"
      "    material: {young: 3.0e4, poisson: 0.45}\n"
      "    density: 1030\n"
      "loads:\n"
      "  - {body: bladder, pressure: 500}\n");
  ASSERT_FALSE(bladder.frame_forces.empty());
  double magnitude = 0.0;
  for (const FrameForce& f : bladder.frame_forces) magnitude += f.force.norm();
  EXPECT_GT(magnitude, 0.0);
  expect_vec_near(applied_total(bladder), Vec3::Zero(), kSumTolerance * magnitude);
}

TEST(SceneLoads, PressureOnCylindersPushesInward) {
  // A cylinder of radius 0.25 m and length 2 m along x: the whole surface sums to zero; the end
  // face x = 2 to -p times the area of its polygon (within 5 % of pi r^2), along -x only.
  const std::string geometry = "    geometry: {cylinder: {axis: x, radius: 0.25, length: 2, origin: [0, 0, 0]}}\n";
  for (const std::string& body : {std::string("    model: frames\n    frames: {grid: [5, 3, 3]}\n"),
                                  std::string("    model: fem_tet\n    mesh: {grid: [8, 4, 4]}\n"),
                                  std::string("    model: fem_hex\n    mesh: {grid: [8, 4, 4]}\n")}) {
    SCOPED_TRACE(body);
    const auto scene = [&](const std::string& load) {
      return "bodies:\n  - name: c\n" + body + geometry +
             "    material: {young: 1.0e6, poisson: 0.3}\n    density: 1000\nloads:\n  - " + load + "\n";
    };
    const double p = 1000, disc = p * std::numbers::pi * 0.25 * 0.25;
    expect_vec_near(applied_total(model_of(scene("{body: c, pressure: 1000}"))), Vec3::Zero(), kSumTolerance * disc * 20);
    const Vec3 end = applied_total(model_of(scene("{body: c, region: {box: {min: [2, -1, -1], max: [2, 1, 1]}}, pressure: 1000}")));
    EXPECT_NEAR(end.x(), -disc, 0.05 * disc);
    EXPECT_NEAR(end.y(), 0.0, kSumTolerance * disc);
    EXPECT_NEAR(end.z(), 0.0, kSumTolerance * disc);
  }
}

TEST(SceneLoads, PressureOnRegionOfShellPlateIsPressureTimesArea) {
  // 4 x 4 cells of 0.25 m, two triangles each; the triangles with centroid x <= 0.5 cover
  // 0.5 m^2: 1000 Pa gives 500 N along the normal +z, carried by the clamped edges.
  const Model m = model_of(
      "bodies:\n"
      "  - name: plate\n"
      "    model: shell\n"
      "    thickness: 0.01\n"
      "    geometry: {sheet: {min: [0, 0, 0], max: [1, 1, 0], thickness: 0.01}}\n"
      "    mesh: {grid: [4, 4]}\n"
      "    material: {young: 1.0e9, poisson: 0.3}\n"
      "    density: 7800\n"
      "constraints:\n"
      "  - {body: plate, region: {box: {min: [0, 0, 0], max: [0, 1, 0]}}, fix: all}\n"
      "  - {body: plate, region: {box: {min: [1, 0, 0], max: [1, 1, 0]}}, fix: all}\n"
      "loads:\n"
      "  - {body: plate, region: {box: {min: [0, 0, -1], max: [0.5, 1, 1]}}, pressure: 1000}\n");
  expect_vec_near(applied_total(m), Vec3(0, 0, 500), kSumTolerance * 500);
  expect_vec_near(reaction_total(run(m)), Vec3(0, 0, -500), kSolveTolerance * 500);
}

TEST(SceneLoads, PressureOnFrameSheetFollowsItsNormal) {
  const Model m = model_of(
      "bodies:\n"
      "  - name: sheet\n"
      "    model: frames\n"
      "    geometry: {sheet: {min: [0, 0, 0], max: [2, 1, 0], thickness: 0.01}}\n"
      "    frames: {grid: [5, 3]}\n"
      "    material: {young: 1.0e6, poisson: 0.3}\n"
      "    density: 1000\n"
      "loads:\n"
      "  - {body: sheet, pressure: 10}\n");
  expect_vec_near(applied_total(m), Vec3(0, 0, 20), kSumTolerance * 20);
}

void expect_scene_error(const std::string& yaml, const std::string& message) {
  try {
    model_of(yaml);
    ADD_FAILURE() << "no error, expected: " << message;
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
  }
}

TEST(SceneLoads, ErrorsNameFileLineAndKey) {
  const std::string rod =
      "bodies:\n"
      "  - name: rod\n"
      "    model: frames\n"
      "    geometry: {rod: {from: [0, 0, 0], to: [1, 0, 0], area: 1.0e-4}}\n"
      "    frames: {grid: [5]}\n"
      "    material: {young: 1.0e6, poisson: 0.3}\n"
      "    density: 1000\n"
      "loads:\n";
  expect_scene_error(rod + "  - {body: rod, pressure: 10}\n",
                     "scene.yaml:9: loads[0].pressure: body 'rod' (model frames): a rod has no surface to load");
  expect_scene_error(rod + "  - {body: rod, force_density: [0, 0, 1], force: [0, 0, 1]}\n",
                     "scene.yaml:9: loads[0].force: not used with force_density");
  expect_scene_error(rod + "  - {body: rod, force_density: [0, 0, 1], pressure: 3}\n",
                     "scene.yaml:9: loads[0].");
  expect_scene_error(held_block(kFrames, "{body: block, region: {box: {min: [5, 5, 5], max: [6, 6, 6]}}, force_density: [0, 0, 1]}"),
                     "scene.yaml:11: loads[0].region: region selects no integration point of body 'block'");
  expect_scene_error(held_block(kHex, "{body: block, region: {sphere: {center: [1, 0.5, 0.5], radius: 0.1}}, pressure: 1}"),
                     "scene.yaml:11: loads[0].region: region selects no boundary face (by centroid) of body 'block'");
}

}  // namespace
}  // namespace fascia
