// Scene keys of connective tissue (docs/scene-format.md, "Connective tissue"): the body builds
// from YAML, defaults apply, and bad input names file:line: key.
#include <gtest/gtest.h>

#include <numeric>
#include <string>

#include "fascia/scene/scene_loader.hpp"
#include "fascia/sim/build_model.hpp"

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
std::string error_of(const std::string& yaml) {
  try {
    build_model(load_scene_from_string(yaml, "tissue.yaml"));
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

TEST(TissueScene, BadInputNamesFileLineAndKey) {
  struct Case {
    std::string yaml, expected;
  };
  const std::vector<Case> cases = {
      {tissue_yaml("    integration: {poisson_radius: 0.2}\n"), "tissue.yaml:8: bodies[0].integration.poisson_radius: must be smaller"},
      {tissue_yaml("", "{between: {bodies: [a, b], distance: 0.1}}"), "bodies[0].region.between: a region between bodies is not available yet"},
      {tissue_yaml("    geometry: {box: {min: [0, 0, 0], max: [1, 1, 1]}}\n"), "bodies[0].geometry"},
      {tissue_yaml("    enhanced_strain: true\n"), "bodies[0].enhanced_strain"},
      {tissue_yaml("    neighbours: 4\n"), "bodies[0].neighbours: only used with shape_function: shepard"},
      {tissue_yaml("    share: false\n    share_tolerance: 0.01\n"), "bodies[0].share_tolerance: only used with share: true"},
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
