/// @file
/// Scene loader: the reference scene loads with the right values (SI units, locations), and each
/// class of error is reported as "FILE:LINE: KEY.PATH: what".

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "fascia/scene/scene_loader.hpp"
#include "scene/scene_test_support.hpp"

namespace fascia {
namespace {

constexpr const char* kFile = "test.yaml";

/// The reference scene of docs/scene-format.md, as written there.
const std::string kBeamScene = R"(gravity: [0, 0, -9.81]
bodies:
  - name: beam
    model: frames                  # the paper's frame-based meshless model
    geometry: {box: {min: [0, -0.25, -0.25], max: [16, 0.25, 0.25]}}
    frames: {grid: [25, 5, 5]}     # frames per axis, spanning the geometry's bounding box
    integration: {per_cell: 2}     # Gauss points per axis in each grid cell
    shape_function: trilinear      # trilinear | linear | shepard | wendland
    material: {law: stvk, young: 200.0e9, poisson: 0.3}
    mass: 31200                    # total mass in kg; or density: in kg/m^3
constraints:
  - {body: beam, region: {box: {min: [-0.001, -1, -1], max: [0.001, 1, 1]}}, fix: all}
loads: []
solver: {kind: static, load_steps: 1, tolerance: 1.0e-10}
probes:
  - {name: tip, body: beam, point: [16, 0, 0]}
)";

using test::kSmallScene;
using test::replaced;


/// The message of the SceneError thrown by loading `text`, or "" if none was thrown.
std::string error_of(const std::string& text) {
  try {
    load_scene_from_string(text, kFile);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

/// Loading `text` fails with a message starting "test.yaml:LINE: KEY: " and containing `what`.
void expect_error(const std::string& text, int line, const std::string& key,
                  const std::string& what = "") {
  const std::string message = error_of(text);
  ASSERT_FALSE(message.empty()) << "no error for:\n" << text;
  const std::string prefix = std::string(kFile) + ":" + std::to_string(line) + ": " +
                             (key.empty() ? "" : key + ": ");
  EXPECT_EQ(message.rfind(prefix, 0), 0u) << "message: " << message << "\nexpected: " << prefix;
  EXPECT_NE(message.find(what), std::string::npos) << "message: " << message;
}

// --- valid scenes -----------------------------------------------------------------------------

TEST(SceneLoader, ReferenceSceneLoadsAsWritten) {
  const SceneSpec scene = load_scene_from_string(kBeamScene, kFile);
  EXPECT_EQ(scene.gravity, Vec3(0, 0, -9.81));
  EXPECT_EQ(scene.length_unit, 1.0);
  EXPECT_TRUE(std::filesystem::path(scene.file).is_absolute());
  ASSERT_EQ(scene.bodies.size(), 1u);
  const BodySpec& beam = scene.bodies[0];
  EXPECT_EQ(beam.name, "beam");
  EXPECT_EQ(beam.model, BodyModel::Frames);
  ASSERT_TRUE(std::holds_alternative<BoxShape>(beam.geometry));
  EXPECT_EQ(std::get<BoxShape>(beam.geometry).min, Vec3(0, -0.25, -0.25));
  EXPECT_EQ(std::get<BoxShape>(beam.geometry).max, Vec3(16, 0.25, 0.25));
  EXPECT_EQ(beam.frames.grid, (std::array<int, 3>{25, 5, 5}));
  EXPECT_FALSE(beam.frames.explicit_list);
  EXPECT_EQ(beam.integration.per_cell, 2);
  EXPECT_EQ(beam.shape_function, ShapeFunctionKind::Trilinear);
  EXPECT_EQ(beam.material.law, "stvk");
  EXPECT_EQ(beam.material.young, 200.0e9);
  EXPECT_EQ(beam.material.poisson, 0.3);
  ASSERT_TRUE(beam.mass.has_value());
  EXPECT_EQ(*beam.mass, 31200.0);
  EXPECT_FALSE(beam.density.has_value());
  EXPECT_EQ(beam.where.file, kFile);
  EXPECT_EQ(beam.where.line, 3);
  EXPECT_EQ(beam.where.key, "bodies[0]");

  ASSERT_EQ(scene.constraints.size(), 1u);
  const ConstraintSpec& clamp = scene.constraints[0];
  EXPECT_EQ(clamp.kind, ConstraintKind::Fix);
  EXPECT_EQ(clamp.body, "beam");
  EXPECT_EQ(clamp.region.kind, RegionSpec::Kind::Box);
  EXPECT_EQ(clamp.region.min, Vec3(-0.001, -1, -1));
  EXPECT_EQ(clamp.region.max, Vec3(0.001, 1, 1));
  EXPECT_EQ(clamp.dofs, (std::array<bool, 6>{true, true, true, true, true, true}));
  EXPECT_EQ(clamp.where.line, 12);
  EXPECT_EQ(clamp.where.key, "constraints[0]");
  EXPECT_EQ(clamp.region.where.key, "constraints[0].region");
  EXPECT_TRUE(scene.loads.empty());

  EXPECT_EQ(scene.solver.kind, SolverKind::Static);
  EXPECT_EQ(scene.solver.load_steps, 1);
  EXPECT_EQ(scene.solver.tolerance, 1.0e-10);
  EXPECT_EQ(scene.solver.where.line, 14);

  ASSERT_EQ(scene.probes.size(), 1u);
  EXPECT_EQ(scene.probes[0].name, "tip");
  EXPECT_EQ(scene.probes[0].kind, ProbeKind::Point);
  EXPECT_EQ(scene.probes[0].position, Vec3(16, 0, 0));
  EXPECT_EQ(scene.probes[0].where.line, 16);
  EXPECT_EQ(scene.probes[0].where.str(), "test.yaml:16: probes[0]");
}

TEST(SceneLoader, MillimetresScaleLengthsOnly) {
  const SceneSpec scene = load_scene_from_string("units: mm\n" + kBeamScene, kFile);
  EXPECT_EQ(scene.length_unit, 0.001);
  const BodySpec& beam = scene.bodies[0];
  const BoxShape& box = std::get<BoxShape>(beam.geometry);
  EXPECT_NEAR(box.max.x(), 0.016, 1e-15);
  EXPECT_NEAR(box.min.y(), -0.00025, 1e-15);
  EXPECT_NEAR(scene.constraints[0].region.min.x(), -1e-6, 1e-18);
  EXPECT_NEAR(scene.probes[0].position.x(), 0.016, 1e-15);
  // Not lengths: unchanged.
  EXPECT_EQ(scene.gravity, Vec3(0, 0, -9.81));
  EXPECT_EQ(beam.material.young, 200.0e9);
  EXPECT_EQ(*beam.mass, 31200.0);
  EXPECT_EQ(beam.frames.grid, (std::array<int, 3>{25, 5, 5}));
  // Lines move down by one.
  EXPECT_EQ(beam.where.line, 4);
}

TEST(SceneLoader, CentimetresScaleAreaAndThickness) {
  const SceneSpec scene = load_scene_from_string(R"(units: cm
bodies:
  - name: tendon
    geometry: {rod: {from: [0, 0, 0], to: [10, 0, 0], area: 2}}
    frames: {grid: [4]}
    material: {young: 1.0e9, poisson: 0.4}
    density: 1100
  - name: skin
    geometry: {sheet: {min: [0, 0, 0], max: [5, 0, 2], thickness: 0.2}}
    frames: {grid: [3, 2]}
    shape_function: wendland
    support_radius: 3
    material: {young: 1.0e5, poisson: 0.45}
    density: 1000
)", kFile);
  const RodShape& rod = std::get<RodShape>(scene.bodies[0].geometry);
  EXPECT_NEAR(rod.to.x(), 0.1, 1e-15);
  EXPECT_NEAR(rod.area, 2e-4, 1e-18);
  EXPECT_EQ(scene.bodies[0].frames.grid, (std::array<int, 3>{4, 1, 1}));
  EXPECT_EQ(*scene.bodies[0].density, 1100.0);
  const SheetShape& sheet = std::get<SheetShape>(scene.bodies[1].geometry);
  EXPECT_NEAR(sheet.thickness, 0.002, 1e-16);
  EXPECT_NEAR(sheet.max.z(), 0.02, 1e-16);
  EXPECT_EQ(scene.bodies[1].frames.grid, (std::array<int, 3>{3, 2, 1}));
  EXPECT_NEAR(scene.bodies[1].support_radius, 0.03, 1e-16);
  EXPECT_EQ(scene.solver.kind, SolverKind::Static);  // defaults when absent
  EXPECT_EQ(scene.solver.linear_solver, LinearSolverKind::Cholmod);
}

TEST(SceneLoader, DynamicSceneWithAllItemKinds) {
  const SceneSpec scene = load_scene_from_string(R"(gravity: [0, 0, -9.81]
bodies:
  - name: arm
    geometry: {cylinder: {axis: y, radius: 0.5, length: 6, origin: [1, 0, 0]}}
    frames: {grid: [3, 7, 3]}
    integration: {per_cell: 3}
    shape_function: shepard
    neighbours: 6
    material: {law: stvk, young: 1.0e6, poisson: 0.45}
    density: 1000
  - name: blob
    geometry: {box: {min: [0, 0, 0], max: [1, 1, 1]}}
    frames:
      list:
        - {position: [0, 0, 0]}
        - {position: [1, 0, 0], orientation: [2, 0, 0, 0]}
        - {position: [0, 1, 1], orientation: [0, 0, 0, 3]}
    shape_function: shepard
    neighbours: 3
    material: {young: 1.0e4, poisson: 0}
    mass: 2
constraints:
  - {body: arm, region: all, fix: [x, z, rz]}
  - {body: arm, region: {sphere: {center: [1, 6, 0], radius: 0.6}}, translate: [0.5, 0, 0],
     dofs: [x], duration: 0.5}
  - body: blob
    region: {box: {min: [0, 0, 0], max: [0, 1, 1]}}
    rotate: {axis: [0, 0, 2], angle_deg: 180, center: [0, 0.5, 0.5]}
loads:
  - {body: arm, region: {box: {min: [0, 5.9, -1], max: [2, 6, 1]}}, force: [0, 0, -300]}
  - {body: blob, point: [1, 1, 1], force: [0, 0, -10]}
solver:
  kind: implicit_euler
  dt: 0.005
  steps: 200
  max_iterations: 5
  tolerance: 1.0e-8
  rayleigh_mass: 0.1
  rayleigh_stiffness: 0.001
  linear_solver: cg
  preconditioner: jacobi
  linear_tolerance: 1.0e-10
  linear_max_iterations: 500
  geometric_stiffness: off
  mass_matrix: consistent
  output_every: 10
probes:
  - {name: end, body: arm, frame_near: [1, 6, 0]}
  - {name: corner, body: blob, point: [1, 1, 1]}
)", kFile);
  ASSERT_EQ(scene.bodies.size(), 2u);
  const BodySpec& arm = scene.bodies[0];
  const CylinderShape& cyl = std::get<CylinderShape>(arm.geometry);
  EXPECT_EQ(cyl.axis, 1);
  EXPECT_EQ(cyl.radius, 0.5);
  EXPECT_EQ(cyl.length, 6.0);
  EXPECT_EQ(cyl.origin, Vec3(1, 0, 0));
  EXPECT_EQ(arm.integration.per_cell, 3);
  EXPECT_EQ(arm.neighbours, 6);
  EXPECT_EQ(*arm.density, 1000.0);

  const BodySpec& blob = scene.bodies[1];
  ASSERT_TRUE(blob.frames.explicit_list);
  ASSERT_EQ(blob.frames.positions.size(), 3u);
  ASSERT_EQ(blob.frames.orientations.size(), 3u);
  EXPECT_EQ(blob.frames.positions[2], Vec3(0, 1, 1));
  EXPECT_TRUE(blob.frames.orientations[0].isApprox(Quat::Identity()));
  EXPECT_TRUE(blob.frames.orientations[1].isApprox(Quat::Identity()));  // normalised
  EXPECT_NEAR(blob.frames.orientations[2].z(), 1.0, 1e-15);
  EXPECT_EQ(blob.material.poisson, 0.0);

  ASSERT_EQ(scene.constraints.size(), 3u);
  EXPECT_EQ(scene.constraints[0].region.kind, RegionSpec::Kind::All);
  EXPECT_EQ(scene.constraints[0].dofs, (std::array<bool, 6>{true, false, true, false, false, true}));
  const ConstraintSpec& pull = scene.constraints[1];
  EXPECT_EQ(pull.kind, ConstraintKind::Translate);
  EXPECT_EQ(pull.region.kind, RegionSpec::Kind::Sphere);
  EXPECT_EQ(pull.region.radius, 0.6);
  EXPECT_EQ(pull.translation, Vec3(0.5, 0, 0));
  EXPECT_EQ(pull.dofs, (std::array<bool, 6>{true, false, false, false, false, false}));
  ASSERT_TRUE(pull.duration.has_value());
  EXPECT_EQ(*pull.duration, 0.5);
  const ConstraintSpec& twist = scene.constraints[2];
  EXPECT_EQ(twist.kind, ConstraintKind::Rotate);
  EXPECT_EQ(twist.axis, Vec3(0, 0, 1));
  EXPECT_NEAR(twist.angle, std::numbers::pi, 1e-15);
  EXPECT_EQ(twist.center, Vec3(0, 0.5, 0.5));
  EXPECT_EQ(twist.dofs, (std::array<bool, 6>{true, true, true, true, true, true}));
  EXPECT_EQ(twist.where.line, 26);
  EXPECT_FALSE(twist.duration.has_value());

  ASSERT_EQ(scene.loads.size(), 2u);
  EXPECT_EQ(scene.loads[0].kind, LoadKind::RegionForce);
  EXPECT_EQ(scene.loads[0].force, Vec3(0, 0, -300));
  EXPECT_EQ(scene.loads[1].kind, LoadKind::PointForce);
  EXPECT_EQ(scene.loads[1].point, Vec3(1, 1, 1));

  const SolverSpec& s = scene.solver;
  EXPECT_EQ(s.kind, SolverKind::ImplicitEuler);
  EXPECT_EQ(s.dt, 0.005);
  EXPECT_EQ(s.steps, 200);
  EXPECT_EQ(s.max_iterations, 5);
  EXPECT_EQ(s.tolerance, 1.0e-8);
  EXPECT_EQ(s.rayleigh_mass, 0.1);
  EXPECT_EQ(s.rayleigh_stiffness, 0.001);
  EXPECT_EQ(s.linear_solver, LinearSolverKind::Cg);
  EXPECT_EQ(s.preconditioner, PreconditionerKind::Jacobi);
  EXPECT_EQ(s.linear_tolerance, 1.0e-10);
  EXPECT_EQ(s.linear_max_iterations, 500);
  EXPECT_EQ(s.geometric_stiffness, GeometricStiffness::Off);
  EXPECT_EQ(s.mass_matrix, MassMatrixKind::Consistent);
  EXPECT_EQ(s.output_every, 10);

  ASSERT_EQ(scene.probes.size(), 2u);
  EXPECT_EQ(scene.probes[0].kind, ProbeKind::Frame);
  EXPECT_EQ(scene.probes[0].position, Vec3(1, 6, 0));
  EXPECT_EQ(scene.probes[1].kind, ProbeKind::Point);
}

TEST(SceneLoader, ExampleScenesInTheDocsLoad) {
  // Every ```yaml block of docs/scene-format.md that starts with a full scene must load.
  std::ifstream in(std::string(FASCIA_SOURCE_DIR) + "/docs/scene-format.md");
  ASSERT_TRUE(in) << "docs/scene-format.md missing";
  std::string line, block;
  bool inside = false;
  int loaded = 0;
  while (std::getline(in, line)) {
    if (!inside && line == "```yaml") {
      inside = true;
      block.clear();
    } else if (inside && line == "```") {
      inside = false;
      if (block.find("bodies:") != std::string::npos) {
        EXPECT_NO_THROW(load_scene_from_string(block, "docs.yaml")) << block;
        ++loaded;
      }
    } else if (inside) {
      block += line + "\n";
    }
  }
  EXPECT_GE(loaded, 2);
}

TEST(SceneLoader, LoadsFromFileAndNamesThePathAsGiven) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path();
  const std::string path = (dir / "fascia_test_scene_loader.yaml").string();
  {
    std::ofstream out(path);
    out << replaced(kSmallScene, "poisson: 0.3", "poisson: 0.7");
  }
  try {
    load_scene(path);
    ADD_FAILURE() << "no error";
  } catch (const SceneError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ":5: bodies[0].material.poisson: ", 0), 0u)
        << e.what();
  }
  {
    std::ofstream out(path);
    out << kSmallScene;
  }
  const SceneSpec scene = load_scene(path);
  EXPECT_EQ(scene.bodies[0].where.file, path);
  EXPECT_TRUE(std::filesystem::path(scene.file).is_absolute());
  std::filesystem::remove(path);

  try {
    load_scene("/nonexistent/scene.yaml");
    ADD_FAILURE() << "no error";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/scene.yaml"), std::string::npos);
  }
}

// --- errors -----------------------------------------------------------------------------------

TEST(SceneErrors, UnknownTopLevelKey) {
  expect_error(kSmallScene + "gravty: [0, 0, -9.81]\n", 7, "gravty", "unknown key 'gravty'");
}

TEST(SceneErrors, UnknownNestedKey) {
  expect_error(replaced(kSmallScene, "poisson: 0.3}", "poisson: 0.3, colour: red}"), 5,
               "bodies[0].material.colour", "unknown key");
  expect_error(replaced(kSmallScene, "mass: 1", "mass: 1\n    colour: red"), 7,
               "bodies[0].colour", "accepted:");
}

TEST(SceneErrors, DuplicateKey) {
  expect_error(replaced(kSmallScene, "mass: 1", "mass: 1\n    mass: 2"), 7, "bodies[0].mass",
               "duplicate key");
}

TEST(SceneErrors, WrongTypes) {
  expect_error(replaced(kSmallScene, "young: 1.0e6", "young: soft"), 5, "bodies[0].material.young",
               "expected a number");
  expect_error(replaced(kSmallScene, "young: 1.0e6", "young: \"1.0e6\""), 5,
               "bodies[0].material.young", "string");
  expect_error(replaced(kSmallScene, "mass: 1", "mass: [1, 2]"), 6, "bodies[0].mass",
               "expected a number");
  expect_error(replaced(kSmallScene, "grid: [2, 2, 2]", "grid: [2, 2.5, 2]"), 4,
               "bodies[0].frames.grid[1]", "must be an integer");
  expect_error(replaced(kSmallScene, "min: [0, 0, 0]", "min: [0, 0]"), 3,
               "bodies[0].geometry.box.min", "3 numbers");
  expect_error(replaced(kSmallScene, "material: {law: stvk, young: 1.0e6, poisson: 0.3}",
                        "material: stvk"),
               5, "bodies[0].material", "expected a map, got 'stvk'");
  expect_error("bodies: {name: cube}\n", 1, "bodies", "expected a sequence");
  expect_error("- 1\n- 2\n", 1, "", "expected a map");
}

TEST(SceneErrors, NonFiniteNumbers) {
  expect_error(replaced(kSmallScene, "young: 1.0e6", "young: .inf"), 5, "bodies[0].material.young",
               "finite");
  expect_error(replaced(kSmallScene, "mass: 1", "mass: .nan"), 6, "bodies[0].mass", "finite");
  expect_error(replaced(kSmallScene, "mass: 1", "mass: 1e400"), 6, "bodies[0].mass", "");
}

TEST(SceneErrors, PoissonRatioOutOfRange) {
  expect_error(replaced(kSmallScene, "poisson: 0.3", "poisson: 0.5"), 5,
               "bodies[0].material.poisson", "must lie in (-1, 0.5), got 0.5");
  expect_error(replaced(kSmallScene, "poisson: 0.3", "poisson: -1"), 5,
               "bodies[0].material.poisson", "got -1");
}

TEST(SceneErrors, YoungModulusNotPositive) {
  expect_error(replaced(kSmallScene, "young: 1.0e6", "young: 0"), 5, "bodies[0].material.young",
               "must be > 0");
  expect_error(replaced(kSmallScene, "young: 1.0e6", "young: -3"), 5, "bodies[0].material.young",
               "must be > 0");
}

TEST(SceneErrors, MassNotPositive) {
  expect_error(replaced(kSmallScene, "mass: 1", "mass: 0"), 6, "bodies[0].mass", "must be > 0");
  expect_error(replaced(kSmallScene, "mass: 1", "mass: -2"), 6, "bodies[0].mass", "must be > 0");
}

TEST(SceneErrors, BothMassAndDensity) {
  expect_error(replaced(kSmallScene, "mass: 1", "mass: 1\n    density: 1000"), 7,
               "bodies[0].density", "only one of mass or density");
  expect_error(replaced(kSmallScene, "    mass: 1\n", ""), 2, "bodies[0]",
               "give one of mass or density");
}

TEST(SceneErrors, MissingRequiredKey) {
  expect_error(replaced(kSmallScene, "    material: {law: stvk, young: 1.0e6, poisson: 0.3}\n", ""),
               2, "bodies[0]", "missing required key 'material'");
  expect_error(replaced(kSmallScene, "young: 1.0e6, ", ""), 5, "bodies[0].material",
               "missing required key 'young'");
  expect_error("gravity: [0, 0, 0]\n", 1, "", "missing required key 'bodies'");
  expect_error("bodies: []\n", 1, "bodies", "at least one body");
}

TEST(SceneErrors, GridWithOneFrameOnAnAxis) {
  expect_error(replaced(kSmallScene, "grid: [2, 2, 2]", "grid: [2, 1, 2]"), 4,
               "bodies[0].frames.grid[1]", "fewer than 2 frames along a volume's axis");
}

TEST(SceneErrors, SheetGridWithThreeEntries) {
  const std::string sheet = replaced(kSmallScene, "box: {min: [0, 0, 0], max: [1, 1, 1]}",
                                     "sheet: {min: [0, 0, 0], max: [1, 1, 0], thickness: 0.01}");
  EXPECT_EQ(error_of(replaced(sheet, "grid: [2, 2, 2]", "grid: [2, 2]")), "");
  expect_error(sheet, 4, "bodies[0].frames.grid", "a sheet takes 2 frame counts, got 3");
}

TEST(SceneErrors, BadGeometry) {
  expect_error(replaced(kSmallScene, "max: [1, 1, 1]", "max: [1, 0, 1]"), 3,
               "bodies[0].geometry.box.max", "must be > min");
  expect_error(replaced(kSmallScene, "box: {min: [0, 0, 0], max: [1, 1, 1]}",
                        "sheet: {min: [0, 0, 0], max: [1, 1, 1], thickness: 0.01}"),
               3, "bodies[0].geometry.sheet.max", "exactly one zero extent");
  expect_error(replaced(kSmallScene, "box: {min: [0, 0, 0], max: [1, 1, 1]}",
                        "cylinder: {axis: w, radius: 1, length: 2}"),
               3, "bodies[0].geometry.cylinder.axis", "accepted: x, y or z");
  expect_error(replaced(kSmallScene, "box: {min: [0, 0, 0], max: [1, 1, 1]}",
                        "rod: {from: [1, 0, 0], to: [1, 0, 0], area: 1}"),
               3, "bodies[0].geometry.rod.to", "must differ");
  expect_error(replaced(kSmallScene, "{box: {min: [0, 0, 0], max: [1, 1, 1]}}",
                        "{box: {min: [0, 0, 0], max: [1, 1, 1]}, rod: {}}"),
               3, "bodies[0].geometry.rod", "only one of box, cylinder, sheet or rod");
}

TEST(SceneErrors, UnknownShapeFunction) {
  expect_error(replaced(kSmallScene, "mass: 1", "mass: 1\n    shape_function: cubic"), 7,
               "bodies[0].shape_function", "accepted: trilinear, linear, shepard, wendland or mls");
}

TEST(SceneErrors, ShapeFunctionOptions) {
  expect_error(replaced(kSmallScene, "mass: 1", "mass: 1\n    neighbours: 4"), 7,
               "bodies[0].neighbours", "only used with shape_function: shepard");
  expect_error(replaced(kSmallScene, "frames: {grid: [2, 2, 2]}",
                        "frames: {list: [{position: [0, 0, 0]}, {position: [1, 1, 1]}]}"),
               4, "bodies[0].frames.list", "shepard, wendland or mls");
  expect_error(replaced(kSmallScene, "mass: 1", "mass: 1\n    shape_function: shepard\n"
                                                "    neighbours: 9"),
               8, "bodies[0].neighbours", "number of frames (8)");
  expect_error(replaced(kSmallScene, "frames: {grid: [2, 2, 2]}",
                        "frames: {list: [{position: [0, 0, 0], orientation: [0, 0, 0, 0]}]}\n"
                        "    shape_function: wendland"),
               4, "bodies[0].frames.list[0].orientation", "must not be zero");
}

TEST(SceneLoader, ShepardNeighboursDefaultIsClampedToTheFrameCount) {
  const std::string sheet = replaced(
      replaced(kSmallScene, "box: {min: [0, 0, 0], max: [1, 1, 1]}",
               "sheet: {min: [0, 0, 0], max: [1, 1, 0], thickness: 0.01}"),
      "grid: [2, 2, 2]}", "grid: [2, 2]}\n    shape_function: shepard");
  EXPECT_EQ(load_scene_from_string(sheet, kFile).bodies[0].neighbours, 4);
  EXPECT_EQ(load_scene_from_string(replaced(sheet, "mass: 1", "mass: 1\n    neighbours: 3"), kFile)
                .bodies[0]
                .neighbours,
            3);
}

TEST(SceneErrors, UnknownModel) {
  expect_error(replaced(kSmallScene, "mass: 1", "mass: 1\n    model: fem"), 7, "bodies[0].model",
               "accepted: frames");
}

TEST(SceneErrors, UnknownBodyInConstraint) {
  expect_error(kSmallScene + "constraints:\n  - {body: beam, region: all, fix: all}\n", 8,
               "constraints[0].body", "no body named 'beam' (bodies: cube)");
}

TEST(SceneErrors, DuplicateBodyName) {
  const std::string second = R"(  - name: cube
    geometry: {box: {min: [0, 0, 0], max: [1, 1, 1]}}
    frames: {grid: [2, 2, 2]}
    material: {young: 1.0e6, poisson: 0.3}
    mass: 1
)";
  expect_error(kSmallScene + second, 7, "bodies[1].name", "duplicate body name 'cube'");
}

TEST(SceneErrors, BadConstraints) {
  const std::string head = kSmallScene + "constraints:\n";
  expect_error(head + "  - {body: cube, region: all, fix: [x, x]}\n", 8,
               "constraints[0].fix[1]", "listed twice");
  expect_error(head + "  - {body: cube, region: all, fix: []}\n", 8, "constraints[0].fix",
               "empty");
  expect_error(head + "  - {body: cube, region: all, fix: [x, w]}\n", 8, "constraints[0].fix[1]",
               "unknown DOF 'w'");
  expect_error(head + "  - {body: cube, region: all, translate: [1, 0, 0], dofs: [rx]}\n", 8,
               "constraints[0].dofs[0]", "unknown DOF 'rx'");
  expect_error(head + "  - {body: cube, region: all, fix: all, dofs: [x]}\n", 8,
               "constraints[0].dofs", "only used with translate");
  expect_error(head + "  - {body: cube, region: all}\n", 8, "constraints[0]",
               "give one of fix, translate or rotate");
  expect_error(head + "  - {body: cube, region: all, fix: all, translate: [1, 0, 0]}\n", 8,
               "constraints[0].translate", "only one of");
  expect_error(head + "  - {body: cube, region: everything, fix: all}\n", 8,
               "constraints[0].region", "expected 'all'");
  expect_error(head + "  - {body: cube, region: {sphere: {center: [0, 0, 0], radius: 0}}, "
                      "fix: all}\n",
               8, "constraints[0].region.sphere.radius", "must be > 0");
  expect_error(head + "  - body: cube\n    region: all\n"
                      "    rotate: {axis: [0, 0, 0], angle_deg: 90, center: [0, 0, 0]}\n",
               10, "constraints[0].rotate.axis", "must not be zero");
  expect_error(head + "  - {body: cube, region: all, fix: all, duration: 0}\n", 8,
               "constraints[0].duration", "must be > 0");
}

TEST(SceneErrors, BadLoadsAndProbes) {
  expect_error(kSmallScene + "loads:\n  - {body: cube, force: [0, 0, 1]}\n", 8, "loads[0]",
               "give one of region or point");
  expect_error(kSmallScene + "probes:\n  - {name: p, body: cube, point: [0, 0, 0]}\n"
                             "  - {name: p, body: cube, frame_near: [0, 0, 0]}\n",
               9, "probes[1].name", "duplicate probe name 'p'");
}

TEST(SceneErrors, BadSolverOptions) {
  expect_error(kSmallScene + "solver: {kind: explicit}\n", 7, "solver.kind",
               "accepted: static or implicit_euler");
  expect_error(kSmallScene + "solver: {tolerance: 1}\n", 7, "solver.tolerance", "(0, 1)");
  expect_error(kSmallScene + "solver:\n  kind: implicit_euler\n  steps: 0\n", 9, "solver.steps",
               "must be >= 1");
  expect_error(kSmallScene + "solver: {geometric_stiffness: full, linear_solver: cg}\n", 7, "solver.geometric_stiffness",
               "needs a direct linear_solver (cholmod or ldlt");
  expect_error(kSmallScene + "solver: {linear_solver: lu}\n", 7, "solver.linear_solver",
               "accepted: cholmod, ldlt, cg, cg_assembled, cg_matrix_free or ldlt_reused");
  expect_error(kSmallScene + "units: inch\n", 7, "units", "accepted: m, cm or mm");
}

TEST(SceneErrors, BadYamlSyntax) {
  const std::string message =
      error_of(replaced(kSmallScene, "poisson: 0.3}", "poisson: 0.3]"));
  EXPECT_EQ(message.rfind("test.yaml:5: ", 0), 0u) << message;
  EXPECT_NE(message.find("YAML syntax error"), std::string::npos) << message;
}

TEST(SceneErrors, EmptyScene) {
  EXPECT_NE(error_of("").find("test.yaml"), std::string::npos);
  EXPECT_NE(error_of("# nothing\n").find("empty"), std::string::npos);
}

}  // namespace
}  // namespace fascia

namespace fascia {
namespace {

// --- the words of the model's enums -------------------------------------------------------------

TEST(SceneWords, EveryEnumValueReadsBackFromItsWord) {
  for (const LinearSolverKind k : {LinearSolverKind::Ldlt, LinearSolverKind::Lu, LinearSolverKind::Cg,
                                   LinearSolverKind::CgAssembled, LinearSolverKind::CgMatrixFree,
                                   LinearSolverKind::LdltReused, LinearSolverKind::Cholmod})
    EXPECT_EQ(linear_solver_kind(to_string(k)), k) << to_string(k);
  for (const ShapeFunctionKind k : {ShapeFunctionKind::Trilinear, ShapeFunctionKind::Linear, ShapeFunctionKind::Shepard,
                                    ShapeFunctionKind::Wendland, ShapeFunctionKind::Mls})
    EXPECT_EQ(shape_function_kind(to_string(k)), k) << to_string(k);
  EXPECT_FALSE(linear_solver_kind("cholesky").has_value());
  EXPECT_FALSE(shape_function_kind("").has_value());
  EXPECT_STREQ(to_string(LinearSolverKind::CgMatrixFree), "cg_matrix_free");
  EXPECT_STREQ(to_string(SolverMode::Interactive), "interactive");
  EXPECT_STREQ(to_string(GeometricStiffness::Symmetric), "symmetric");
}

}  // namespace
}  // namespace fascia
