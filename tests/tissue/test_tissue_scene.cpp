// Scene keys of connective tissue (docs/scene-format.md, "Connective tissue"): the body builds
// from YAML, defaults apply, and bad input names file:line: key.
#include <gtest/gtest.h>

#include <numeric>
#include <string>

#include "fascia/geometry/gap_region.hpp"
#include "fascia/scene/scene_loader.hpp"
#include "fascia/builders/build_model.hpp"

namespace fascia::test {
namespace {

std::string tissue_yaml(const std::string& extra, const std::string& region = "{box: {min: [0, 0, 0], max: [1, 0.5, 0.4]}}") {
  return "bodies:\n"
         "  - name: t\n"
         "    model: tissue\n"
         "    region: " + region + "\n"
         "    frames: {poisson_radius: 0.15, seed: 3}\n"
         "    material: {young: 6000, poisson: 0.3}\n"
         "    mass: 2\n" + extra;
}

/// The message of the SceneError thrown while loading and building the scene.
std::string error_of(const std::string& yaml, const std::string& file = "tissue.yaml") {
  try {
    build_model(load_scene_from_string(yaml, file));
  } catch (const SceneError& e) {
    return e.what();
  }
  return "no error";
}

TEST(TissueScene, BuildsWithDefaults) {
  const Model model = build_model(load_scene_from_string(tissue_yaml(""), "tissue.yaml"));
  ASSERT_EQ(model.bodies.size(), 1u);
  const Body& body = model.bodies[0];
  EXPECT_EQ(body.shape_function, "mls");
  EXPECT_GT(body.frame_count, 10);
  EXPECT_GT(body.points.size(), 4 * body.frame_count);  // r / 2.5: about 15 points per frame
  const double v = std::accumulate(body.points.volume.begin(), body.points.volume.end(), 0.0);
  EXPECT_NEAR(v, 0.2, 1e-12);
  EXPECT_NEAR(body.density * v, 2.0, 1e-12);
  // Same seeds, same body; another seed, other frames.
  const Model again = build_model(load_scene_from_string(tissue_yaml(""), "tissue.yaml"));
  EXPECT_EQ(again.rest_position, model.rest_position);
  std::string other = tissue_yaml("");
  other.replace(other.find("seed: 3"), 7, "seed: 4");
  EXPECT_NE(build_model(load_scene_from_string(other, "tissue.yaml")).rest_position, model.rest_position);
}

TEST(TissueScene, SheetRodCylinderAndOtherShapeFunctions) {
  for (const char* region : {"{sheet: {min: [0, 0, 0], max: [1, 0.6, 0], thickness: 0.01}}",
                             "{rod: {from: [0, 0, 0], to: [1, 1, 0], area: 1.0e-4}}",
                             "{cylinder: {axis: z, radius: 0.3, length: 0.6}}"}) {
    SCOPED_TRACE(region);
    const Model model = build_model(load_scene_from_string(tissue_yaml("", region), "tissue.yaml"));
    EXPECT_GT(model.bodies[0].points.size(), 10);
  }
  const Model shepard = build_model(load_scene_from_string(tissue_yaml("    shape_function: shepard\n    neighbours: 6\n"), "t.yaml"));
  EXPECT_EQ(shepard.bodies[0].shape_function, "shepard");
  const Model wendland = build_model(load_scene_from_string(tissue_yaml("    shape_function: wendland\n    support_radius: 0.4\n"), "t.yaml"));
  EXPECT_EQ(wendland.bodies[0].shape_function, "wendland");
}

std::string error_of_gap(const std::string& yaml) { return error_of(yaml, "gap.yaml"); }

/// Two boxes 0.5 apart and a tissue `between` them.
std::string between_yaml(const std::string& between) {
  return "bodies:\n"
         "  - {name: upper, model: fem_hex, geometry: {box: {min: [0, 0, 1.0], max: [1, 1, 1.5]}}, mesh: {grid: [4, 4, 2]},\n"
         "     material: {young: 1.0e7, poisson: 0.3}, density: 1000}\n"
         "  - {name: lower, geometry: {box: {min: [0, 0, 0], max: [1, 1, 0.5]}}, frames: {grid: [3, 3, 2]},\n"
         "     material: {young: 1.0e7, poisson: 0.3}, density: 1000}\n"
         "  - name: tissue\n"
         "    model: tissue\n"
         "    region: {between: " + between + "}\n"
         "    frames: {poisson_radius: 0.2}\n"
         "    integration: {poisson_radius: 0.1}\n"
         "    material: {young: 1.0e6, poisson: 0.3}\n"
         "    density: 100\n";
}

TEST(TissueScene, BetweenTwoBodiesIsTiedToBothFaces) {
  // coupling: penalty (the default): the interface is the FEM block's face at z = 1 and the frame
  // body's at z = 0.5, 1 m^2 each; the sides of the blocks do not lie in the gap.
  const Model model = build_model(load_scene_from_string(between_yaml("{bodies: [lower, upper], distance: 0.5}"), "gap.yaml"));
  ASSERT_EQ(model.interfaces.size(), 1u);
  const TissueInterface& in = model.interfaces[0];
  double area[2] = {0.0, 0.0};
  for (int q = 0; q < in.size(); ++q) area[in.organ[static_cast<size_t>(q)]] += in.area[static_cast<size_t>(q)];
  EXPECT_NEAR(area[0], 1.0, 1e-9);
  EXPECT_NEAR(area[1], 1.0, 1e-9);
  // No frame of another body is the tissue's.
  for (int f : model.bodies[2].points.frame) EXPECT_EQ(model.frame_body[static_cast<size_t>(f)], 2);
}

TEST(TissueScene, BetweenTwoBodiesFillsTheGapAndSharesBothFaces) {
  // The gap: outside both blocks, within 0.5 of both: the slab 0.5 <= z <= 1 and the rims
  // beside it. Shared: the FEM block's 25 face nodes at z = 1 and the frame body's 9 at z = 0.5.
  const Model model = build_model(load_scene_from_string(
      between_yaml("{bodies: [lower, upper], distance: 0.5}") + "    coupling: shared_frames\n", "gap.yaml"));
  const Body& tissue = model.bodies[2];
  const BoxShape lower{Vec3(0, 0, 0), Vec3(1, 1, 0.5)}, upper{Vec3(0, 0, 1), Vec3(1, 1, 1.5)};
  double volume = 0.0;
  for (int s = 0; s < tissue.points.size(); ++s) {
    const Vec3& p = tissue.points.rest_position[static_cast<size_t>(s)];
    EXPECT_GE(signed_distance(lower, p), -1e-9);
    EXPECT_GE(signed_distance(upper, p), -1e-9);
    EXPECT_LE(signed_distance(lower, p), 0.5 + 1e-9);
    volume += tissue.points.volume[static_cast<size_t>(s)];
  }
  EXPECT_GT(volume, 0.5);  // the slab (0.5 m^3) and its rims
  EXPECT_LT(volume, 2.0 * 2.0 * 0.5);
  std::vector<char> used(model.frame_count(), 0);
  for (int f : tissue.points.frame) used[static_cast<size_t>(f)] = 1;
  int shared_fem = 0, shared_frames = 0;
  for (int f = 0; f < tissue.first_frame; ++f)
    if (used[static_cast<size_t>(f)]) (model.frame_body[static_cast<size_t>(f)] == 0 ? shared_fem : shared_frames) += 1;
  EXPECT_EQ(shared_fem, 25);
  EXPECT_EQ(shared_frames, 9);
  EXPECT_TRUE(tissue.surface.points.empty());
}

TEST(TissueScene, BetweenErrors) {
  EXPECT_NE(error_of_gap(between_yaml("{bodies: [lower, lower], distance: 0.5}")).find("gap.yaml:8: bodies[2].region.between.bodies[1]: the two bodies must differ"), std::string::npos)
      << error_of_gap(between_yaml("{bodies: [lower, lower], distance: 0.5}"));
  EXPECT_NE(error_of_gap(between_yaml("{bodies: [lower], distance: 0.5}")).find("expected two body names"), std::string::npos);
  EXPECT_NE(error_of_gap(between_yaml("{bodies: [lower, upper], distance: 0.2}")).find("the gap is empty"), std::string::npos)
      << error_of_gap(between_yaml("{bodies: [lower, upper], distance: 0.2}"));
  EXPECT_NE(error_of_gap(between_yaml("{bodies: [lower, upper], distance: -1}")).find("bodies[2].region.between.distance"), std::string::npos);
}

TEST(TissueScene, BadInputNamesFileLineAndKey) {
  struct Case {
    std::string yaml, expected;
  };
  const std::vector<Case> cases = {
      {tissue_yaml("    integration: {poisson_radius: 0.2}\n"), "tissue.yaml:8: bodies[0].integration.poisson_radius: must be smaller"},
      {tissue_yaml("", "{between: {bodies: [a, b], distance: 0.1}}"), "bodies[0].region.between.bodies[0]: no body named 'a' before this tissue"},
      {tissue_yaml("    geometry: {box: {min: [0, 0, 0], max: [1, 1, 1]}}\n"), "bodies[0].geometry"},
      {tissue_yaml("    enhanced_strain: true\n"), "bodies[0].enhanced_strain"},
      {tissue_yaml("    neighbours: 4\n"), "bodies[0].neighbours: only used with shape_function: shepard"},
      {tissue_yaml("    coupling: shared_frames\n    share: false\n    share_tolerance: 0.01\n"), "bodies[0].share_tolerance: only used with share: true"},
      {tissue_yaml("    share: false\n"), "bodies[0].share: only used with coupling: shared_frames"},
      {tissue_yaml("    coupling: shared_frames\n    penalty_factor: 10\n"), "bodies[0].penalty_factor: only used with coupling: penalty"},
      {tissue_yaml("    penalty_factor: 0\n"), "bodies[0].penalty_factor"},
      {tissue_yaml("    coupling: glue\n"), "bodies[0].coupling: unknown value 'glue'"},
      {tissue_yaml("    shape_function: trilinear\n"), "bodies[0].shape_function"},
      {tissue_yaml("", "{box: {min: [0, 0, 0], max: [1, 0.5, 0.4]}}").replace(
           tissue_yaml("").find("poisson_radius: 0.15"), 20, "poisson_radius: -1.0"),
       "bodies[0].frames.poisson_radius"},
      {tissue_yaml("", "{box: {min: [0, 0, 0], max: [1, 0.5, 0.4]}}").replace(
           tissue_yaml("").find("poisson_radius: 0.15"), 20, "poisson_radius: 1.0e-5"),
       "tissue.yaml:2: bodies[0]: tissue 't': poisson disk: radius"},
      {"bodies:\n  - name: f\n    geometry: {box: {min: [0, 0, 0], max: [1, 1, 1]}}\n    frames: {grid: [2, 2, 2]}\n"
       "    region: {box: {min: [0, 0, 0], max: [1, 1, 1]}}\n    material: {young: 1, poisson: 0.3}\n    mass: 1\n",
       "bodies[0].region: only used by model: tissue"},
  };
  for (const Case& c : cases) {
    const std::string what = error_of(c.yaml);
    EXPECT_NE(what.find(c.expected), std::string::npos) << "expected '" << c.expected << "' in: " << what;
  }
}

}  // namespace
}  // namespace fascia::test
