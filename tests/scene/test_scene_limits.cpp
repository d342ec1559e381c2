/// @file
/// Scene input that must never give a wrong answer that looks right (issue 14): counts beyond
/// the size limits (geometry/size_limits.hpp) fail at their key before anything is allocated,
/// names that could escape the output folder or break summary.json fail at load, geometry whose
/// extent overflows, directories and YAML tags are errors with a location; many probes and
/// listed frames are looked up correctly (and in about n log n: the times are printed).

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include "fascia/math/size_limits.hpp"
#include "fascia/builders/body_builder.hpp"
#include "fascia/model/model.hpp"
#include "fascia/scene/scene_loader.hpp"
#include "fascia/builders/build_model.hpp"
#include "scene/scene_test_support.hpp"

namespace fascia {
namespace {

constexpr const char* kFile = "test.yaml";

using test::kSmallScene;
using test::replaced;


/// The SceneError of loading (and, with `build`, building) `text`, or "".
std::string error_of(const std::string& text, bool build = false) {
  try {
    const SceneSpec spec = load_scene_from_string(text, kFile);
    if (build) build_model(spec);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

/// The error starts "test.yaml:LINE: KEY: " and contains every one of `parts`.
void expect_error(const std::string& text, int line, const std::string& key,
                  std::initializer_list<std::string> parts, bool build = false) {
  const auto start = std::chrono::steady_clock::now();
  const std::string message = error_of(text, build);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_FALSE(message.empty()) << "no error for:\n" << text.substr(0, 2000);
  const std::string prefix = std::string(kFile) + ":" + std::to_string(line) + ": " + (key.empty() ? "" : key + ": ");
  EXPECT_EQ(message.rfind(prefix, 0), 0u) << "message: " << message << "\nexpected: " << prefix;
  for (const std::string& what : parts) EXPECT_NE(message.find(what), std::string::npos) << "message: " << message;
  EXPECT_LT(seconds, 5.0) << "the error took " << seconds << " s: the limit must be checked before allocating";
}

// --- A: size limits -------------------------------------------------------------------------

TEST(SceneLimits, FrameGridBeyondTheLimitFailsAtItsKeyWithTheMemory) {
  expect_error(replaced(kSmallScene, "[2, 2, 2]", "[100000, 100000, 100000]"), 4, "bodies[0].frames.grid",
               {"asks for 1000000000000000 frames", "EB of memory", "the limit is 2000000 frames per body"});
  // The product of int counts overflows 32 and 64 bits: saturated, never wrapped to a small number.
  expect_error(replaced(kSmallScene, "[2, 2, 2]", "[2147483647, 2147483647, 2147483647]"), 4,
               "bodies[0].frames.grid", {"more than 9.2e18 frames", "the limit is 2000000"});
  expect_error(replaced(kSmallScene, "[2, 2, 2]", "[65536, 65536, 2]"), 4, "bodies[0].frames.grid",
               {"asks for 8589934592 frames"});
  EXPECT_EQ(error_of(replaced(kSmallScene, "[2, 2, 2]", "[100, 100, 100]")), "");
}

TEST(SceneLimits, FramesOfAllBodiesTogetherAreLimited) {
  // Five bodies of 1.7e6 frames each: every one is allowed, together they are not.
  std::string text = "bodies:\n";
  for (int k = 0; k < 5; ++k)
    text += "  - {name: b" + std::to_string(k) + ", geometry: {box: {min: [0, 0, 0], max: [1, 1, 1]}}, frames: {grid: [120, 120, 120]}, "
            "integration: {per_cell: 1}, material: {young: 1.0e6, poisson: 0.3}, mass: 1}\n";
  expect_error(text, 6, "bodies[4]", {"asks for 8640000 frames", "the limit is 8000000 frames per scene (all bodies together)"});
}

TEST(SceneLimits, IntegrationPointsBeyondTheLimitFailBeforeAnyIsPlaced) {
  // 10^6 frames (allowed), 99^3 cells of 3^3 points: 2.6e7 points.
  expect_error(replaced(kSmallScene, "frames: {grid: [2, 2, 2]}", "frames: {grid: [100, 100, 100]}\n    integration: {per_cell: 3}"),
               5, "bodies[0].integration", {"asks for 26198073 integration points", "the limit is 10000000"});
  expect_error(replaced(kSmallScene, "frames: {grid: [2, 2, 2]}", "frames: {grid: [2, 2, 2]}\n    integration: {per_cell: 11}"),
               5, "bodies[0].integration.per_cell", {"must be at most 10, got 11"});
  const std::string rod = R"(bodies:
  - name: rod
    geometry: {rod: {from: [0, 0, 0], to: [1, 0, 0], area: 0.01}}
    frames: {grid: [5]}
    integration: {section_rings: 2, section_angles: 1000000000}
    material: {law: stvk, young: 1.0e6, poisson: 0.3}
    mass: 1
)";
  expect_error(rod, 5, "bodies[0].integration.section_angles", {"must be at most 360, got 1000000000"});
  // Frames allowed, but their section points are not: 1.9e6 axis cells x 2 x 3 x 360.
  expect_error(replaced(replaced(rod, "[5]", "[1000000]"), "1000000000", "360"), 5, "bodies[0].integration",
               {"integration points", "the limit is 10000000"});
}

TEST(SceneLimits, ACylindersCutCellsCountInTheEstimate) {
  // 101 x 101 x 101 frames over a cylinder, per_cell 1: 1e6 whole cells of one point, but a cut
  // cell holds up to 8 (trilinear): the estimate takes the larger, an upper bound (it was 8 times
  // too low), before any rule is built.
  const std::string cylinder = R"(bodies:
  - name: c
    geometry: {cylinder: {axis: x, radius: 1, length: 1, origin: [0, 0, 0]}}
    frames: {grid: [101, 101, 101]}
    integration: {per_cell: 1}
    material: {young: 1.0e6, poisson: 0.3}
    mass: 1
)";
  EXPECT_EQ(error_of(cylinder), "");  // 8e6 at most
  expect_error(replaced(cylinder, "[101, 101, 101]", "[151, 101, 101]"), 5, "bodies[0].integration",
               {"asks for 12000000 integration points", "the limit is 10000000"});
  // Linear, per_cell 2: 56^3 cells of 6 tetrahedra, up to 10 points each in a cut one (8 whole).
  expect_error(replaced(replaced(cylinder, "[101, 101, 101]", "[57, 57, 57]"), "{per_cell: 1}",
                        "{per_cell: 2}\n    shape_function: linear"),
               5, "bodies[0].integration", {"asks for 10536960 integration points"});
}

TEST(SceneLimits, FemAndShellGridsBeyondTheLimitFailAtTheirGrid) {
  const std::string fem = R"(bodies:
  - name: block
    model: fem_tet
    geometry: {box: {min: [0, 0, 0], max: [1, 1, 1]}}
    mesh: {grid: [100000, 100000, 100000]}
    material: {law: stvk, young: 1.0e6, poisson: 0.3}
    mass: 1
)";
  expect_error(fem, 5, "bodies[0].mesh.grid", {"asks for 6000000000000000 elements", "the limit is 8000000 elements per mesh"});
  // 120^3 hexahedra are allowed; as tetrahedra (6 per cell) they are not.
  EXPECT_EQ(error_of(replaced(replaced(fem, "100000, 100000, 100000", "120, 120, 120"), "fem_tet", "fem_hex")), "");
  expect_error(replaced(fem, "100000, 100000, 100000", "120, 120, 120"), 5, "bodies[0].mesh.grid", {"asks for 10368000 elements"});
  const std::string shell = R"(bodies:
  - name: plate
    model: shell
    thickness: 0.01
    geometry: {sheet: {min: [0, 0, 0], max: [2, 1, 0], thickness: 0.01}}
    mesh: {grid: [100000, 100000]}
    material: {law: stvk, young: 1.0e9, poisson: 0.3}
    density: 1000
)";
  expect_error(shell, 6, "bodies[0].mesh.grid", {"asks for 20000000000 elements", "the limit is 8000000"});
}

TEST(SceneLimits, TooManyProbesFailAtTheList) {
  std::string text = kSmallScene + "probes:\n";
  for (std::int64_t k = 0; k <= kMaxProbes; ++k) text += "  - {name: p" + std::to_string(k) + ", body: cube, point: [0.5, 0.5, 0.5]}\n";
  const std::string message = error_of(text);
  EXPECT_EQ(message.rfind("test.yaml:8: probes: asks for 100001 probes", 0), 0u) << message;
  EXPECT_NE(message.find("the limit is 100000 probes per scene"), std::string::npos) << message;
}

TEST(SceneLimits, SceneFilesBeyond64MiBFailBeforeParsing) {
  const std::string big = kSmallScene + "# " + std::string(static_cast<std::size_t>(kMaxSceneFileBytes), 'x') + "\n";
  const auto start = std::chrono::steady_clock::now();
  const std::string message = error_of(big);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0);
  EXPECT_EQ(message.rfind("test.yaml: the scene file holds 67109040 bytes, more than the limit of 67108864 (64 MiB)", 0), 0u)
      << message;
}

// --- B: many probes and listed frames -------------------------------------------------------

TEST(SceneSize, TwentyThousandProbesFindTheirFramesAndPoints) {
  const std::string scene = R"(bodies:
  - name: slab
    geometry: {box: {min: [0, 0, 0], max: [4, 2, 1]}}
    frames: {grid: [41, 21, 11]}
    material: {law: stvk, young: 1.0e6, poisson: 0.3}
    mass: 1
  - name: block
    model: fem_hex
    geometry: {box: {min: [5, 0, 0], max: [7, 2, 1]}}
    mesh: {grid: [20, 20, 10]}
    material: {law: stvk, young: 1.0e6, poisson: 0.3}
    mass: 1
  - name: plate
    model: shell
    thickness: 0.01
    geometry: {sheet: {min: [0, 3, 0], max: [4, 5, 0], thickness: 0.01}}
    mesh: {grid: [40, 20]}
    material: {law: stvk, young: 1.0e9, poisson: 0.3}
    density: 1000
probes:
)";
  constexpr int kProbes = 20000;
  std::ostringstream text;
  text << scene;
  std::vector<Vec3> where(kProbes);
  std::vector<int> body(kProbes);
  std::vector<bool> frame(kProbes);
  std::uint64_t state = 12345;
  const auto uniform = [&state] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) * 0x1.0p-53;
  };
  for (int k = 0; k < kProbes; ++k) {
    body[k] = k % 3;
    frame[k] = (k / 3) % 2 == 0 && body[k] == 0;
    const Vec3 u(uniform(), uniform(), uniform());
    if (body[k] == 0) where[k] = Vec3(4 * u.x(), 2 * u.y(), u.z());
    if (body[k] == 1) where[k] = Vec3(5 + 2 * u.x(), 2 * u.y(), u.z());
    if (body[k] == 2) where[k] = Vec3(4 * u.x(), 3 + 2 * u.y(), 0.0);
    static const char* kNames[] = {"slab", "block", "plate"};
    text.precision(17);
    text << "  - {name: p" << k << ", body: " << kNames[body[k]] << ", " << (frame[k] ? "frame_near" : "point") << ": ["
         << where[k].x() << ", " << where[k].y() << ", " << where[k].z() << "]}\n";
  }
  const auto start = std::chrono::steady_clock::now();
  const Model model = build_model(load_scene_from_string(text.str(), kFile));
  std::printf("20000 probes: loaded and built in %.2f s\n",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  ASSERT_EQ(model.probes.size(), static_cast<std::size_t>(kProbes));
  for (int k = 0; k < kProbes; ++k) {
    const Probe& p = model.probes[static_cast<std::size_t>(k)];
    ASSERT_EQ(p.name, "p" + std::to_string(k));
    ASSERT_EQ(p.body, body[k]);
    const Body& b = model.bodies[static_cast<std::size_t>(body[k])];
    if (frame[k]) {  // the nearest frame of the body, the first of equally near ones
      int best = -1;
      double d = INFINITY;
      for (int i = b.first_frame; i < b.first_frame + b.frame_count; ++i)
        if ((model.rest_position[i] - where[k]).norm() < d) {
          d = (model.rest_position[i] - where[k]).norm();
          best = i;
        }
      ASSERT_EQ(p.frame, best) << k;
      continue;
    }
    // The point's own skinning, as the one-point lookup gives it.
    const SkinningTable one = skin_points(model, body[k], {where[k]});
    ASSERT_EQ(p.point.size(), 1);
    ASSERT_EQ(p.point.frame, one.frame) << k;
    ASSERT_EQ(p.point.weight, one.weight) << k;
    ASSERT_EQ(p.point.local, one.local) << k;
    if (b.fem) {  // the element's nodes interpolate the point
      Vec3 x = Vec3::Zero();
      for (int e = 0; e < p.point.entry_count(); ++e) x += p.point.weight[e] * model.rest_position[p.point.frame[e]];
      ASSERT_LT((x - where[k]).norm(), 1e-12) << k;
    }
  }
  if (model.bodies[2].shell) {  // the shell's nearest node, brute force
    const Body& plate = model.bodies[2];
    for (int k = 2; k < kProbes; k += 300) {
      int best = -1;
      double d = INFINITY;
      for (int i = plate.first_frame; i < plate.first_frame + plate.frame_count; ++i)
        if ((model.rest_position[i] - where[k]).squaredNorm() < d) {
          d = (model.rest_position[i] - where[k]).squaredNorm();
          best = i;
        }
      EXPECT_EQ(model.probes[static_cast<std::size_t>(k)].point.frame.front(), best) << k;
    }
  }
}

TEST(SceneSize, PointProbeOutsideAnFemMeshFailsAtItsProbe) {
  std::string text = R"(bodies:
  - name: block
    model: fem_tet
    geometry: {box: {min: [0, 0, 0], max: [1, 1, 1]}}
    mesh: {grid: [4, 4, 4]}
    material: {law: stvk, young: 1.0e6, poisson: 0.3}
    mass: 1
probes:
  - {name: in, body: block, point: [0.5, 0.5, 0.5]}
  - {name: out, body: block, point: [0.5, 0.5, 1.5]}
)";
  expect_error(text, 10, "probes[1]", {"body 'block': point (0.5, 0.5, 1.5) lies in no element of the mesh"}, /*build=*/true);
}

TEST(SceneSize, TwentyThousandListedFramesLoadAndBuild) {
  std::ostringstream text;
  text << "bodies:\n  - name: cloud\n    shape_function: wendland\n"
          "    geometry: {box: {min: [0, 0, 0], max: [1, 1, 1]}}\n    frames:\n      list:\n";
  constexpr int kSide = 28;  // 21952 frames on a jittered lattice
  std::uint64_t state = 99;
  const auto jitter = [&state] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return (static_cast<double>(state >> 11) * 0x1.0p-53 - 0.5) * 0.2 / (kSide - 1);
  };
  text.precision(17);
  for (int k = 0; k < kSide; ++k)
    for (int j = 0; j < kSide; ++j)
      for (int i = 0; i < kSide; ++i) {
        const auto c = [&](int n) { return std::clamp(n / double(kSide - 1) + jitter(), 0.0, 1.0); };
        text << "        - {position: [" << c(i) << ", " << c(j) << ", " << c(k) << "]}\n";
      }
  text << "    material: {law: stvk, young: 1.0e6, poisson: 0.3}\n    mass: 1\n";
  const auto start = std::chrono::steady_clock::now();
  const SceneSpec spec = load_scene_from_string(text.str(), kFile);
  ASSERT_EQ(spec.bodies[0].frames.positions.size(), static_cast<std::size_t>(kSide * kSide * kSide));
  const Model model = build_model(spec);
  std::printf("%d listed frames: loaded and built in %.2f s\n", kSide * kSide * kSide,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  EXPECT_EQ(model.bodies[0].frame_count, kSide * kSide * kSide);
  double volume = 0.0;
  for (double v : model.bodies[0].points.volume) volume += v;
  EXPECT_NEAR(volume, 1.0, 1e-9);
}

// --- C: names -------------------------------------------------------------------------------

TEST(SceneNames, BodyNamesAreSafeFileNames) {
  expect_error(replaced(kSmallScene, "name: cube", "name: ../../escaped"), 2, "bodies[0].name",
               {"must not start with '.'"});
  expect_error(replaced(kSmallScene, "name: cube", "name: out/escaped"), 2, "bodies[0].name",
               {"contains '/'", "letters, digits, '_', '-' and '.'"});
  expect_error(replaced(kSmallScene, "name: cube", "name: 'a\\b'"), 2, "bodies[0].name", {"contains '\\'"});
  expect_error(replaced(kSmallScene, "name: cube", "name: two words"), 2, "bodies[0].name", {"contains U+20"});
  expect_error(replaced(kSmallScene, "name: cube", "name: \"tab\\there\""), 2, "bodies[0].name", {"contains U+9"});
  expect_error(replaced(kSmallScene, "name: cube", "name: " + std::string(300, 'x')), 2, "bodies[0].name",
               {"is 300 bytes long, at most 64"});
  expect_error(replaced(kSmallScene, "name: cube", "name: \"nb\\u00A0sp\""), 2, "bodies[0].name", {"contains U+A0"});
  expect_error(replaced(kSmallScene, "name: cube", "name: \"\""), 2, "bodies[0].name", {"must not be empty"});
  // Latin-1 "utérus": not UTF-8.
  expect_error(replaced(kSmallScene, "name: cube", "name: ut\xE9rus"), 2, "bodies[0].name",
               {"is not valid UTF-8 (byte 3 is 0xE9)"});
  for (const std::string& ok : std::vector<std::string>{"ut\xC3\xA9rus", "liver_2", "Leber-links", "v1.2", "\xE8\x82\x9D\xE8\x87\x9F", std::string(64, 'a')})
    EXPECT_EQ(error_of(replaced(kSmallScene, "name: cube", "name: " + ok)), "") << ok;
}

TEST(SceneNames, ProbeNamesAreUtf8WithoutControls) {
  const std::string scene = kSmallScene + "probes:\n  - {name: NAME, body: cube, point: [0.5, 0.5, 0.5]}\n";
  expect_error(replaced(scene, "NAME", "ut\xE9rus"), 8, "probes[0].name", {"is not valid UTF-8"});
  expect_error(replaced(scene, "NAME", "\"bell\\a\""), 8, "probes[0].name", {"control characters"});
  expect_error(replaced(scene, "NAME", "\"\xC0\xAF\""), 8, "probes[0].name", {"is not valid UTF-8"});  // overlong '/'
  expect_error(replaced(scene, "NAME", "\"\xED\xA0\x80\""), 8, "probes[0].name", {"is not valid UTF-8"});  // surrogate
  EXPECT_EQ(error_of(replaced(scene, "NAME", "\"tip (mm) \xC3\xA9\"")), "");
  // Duplicates are found through a hash map (first line named).
  expect_error(scene + "  - {name: NAME, body: cube, point: [0.5, 0.5, 0.5]}\n", 9, "probes[1].name",
               {"duplicate probe name 'NAME' (first on line 8)"});
}

// --- D: geometry, directories, tags, shell volume ---------------------------------------------

TEST(SceneInput, GeometryWhoseExtentOverflowsFailsWithItsLocation) {
  expect_error(replaced(kSmallScene, "min: [0, 0, 0], max: [1, 1, 1]", "min: [-1e308, 0, 0], max: [1e308, 1, 1]"), 3,
               "bodies[0].geometry.box.max", {"the extent along x (max - min) overflows"});
  expect_error(replaced(kSmallScene, "min: [0, 0, 0], max: [1, 1, 1]", "min: [0, 0, 0], max: [1e200, 1e200, 1e200]"), 3,
               "bodies[0].geometry.box.max", {"volume overflows"});
  const std::string rod = R"(bodies:
  - name: rod
    geometry: {rod: {from: [-1e308, 0, 0], to: [1e308, 0, 0], area: 0.01}}
    frames: {grid: [5]}
    material: {law: stvk, young: 1.0e6, poisson: 0.3}
    mass: 1
)";
  expect_error(rod, 3, "bodies[0].geometry.rod.to", {"overflows"});
  const std::string cylinder = R"(bodies:
  - name: c
    geometry: {cylinder: {axis: z, radius: 1e300, length: 1, origin: [0, 0, 0]}}
    frames: {grid: [2, 2, 2]}
    material: {law: stvk, young: 1.0e6, poisson: 0.3}
    mass: 1
)";
  expect_error(cylinder, 3, "bodies[0].geometry.cylinder.radius", {"volume overflows"});
  expect_error(replaced(cylinder, "radius: 1e300, length: 1, origin: [0, 0, 0]", "radius: 1, length: 1e308, origin: [0, 0, 1e308]"),
               3, "bodies[0].geometry.cylinder", {"beyond double precision"});
}

TEST(SceneInput, ADirectoryIsNotAScene) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "fascia_scene_dir_test";
  std::filesystem::create_directories(dir);
  try {
    load_scene(dir.string());
    FAIL() << "no error";
  } catch (const SceneError& e) {
    EXPECT_EQ(std::string(e.what()), dir.string() + ": is a directory, not a scene file");
  }
}

TEST(SceneInput, YamlTagsAreErrorsWithTheirLine) {
  expect_error(replaced(kSmallScene, "mass: 1", "mass: !foo 1"), 6, "", {"YAML tag '!foo' is not supported"});
  expect_error(replaced(kSmallScene, "frames: {grid: [2, 2, 2]}", "frames: !!map {grid: [2, 2, 2]}"), 4, "",
               {"YAML tag 'tag:yaml.org,2002:map'"});
  // Quoted strings and anchors / aliases are no tags.
  EXPECT_EQ(error_of(replaced(replaced(kSmallScene, "name: cube", "name: \"cube\""), "mass: 1",
                              "mass: 1\n  - name: twin\n    geometry: &g {box: {min: [2, 0, 0], max: [3, 1, 1]}}\n"
                              "    frames: {grid: [2, 2, 2]}\n    material: {law: stvk, young: 1.0e6, poisson: 0.3}\n    mass: 1")),
            "");
}

TEST(SceneInput, ShellVolumeIsAreaTimesThickness) {
  const std::string shell = R"(bodies:
  - name: plate
    model: shell
    thickness: 0.01
    geometry: {sheet: {min: [0, 0, 0], max: [2, 1, 0], thickness: 0.01}}
    mesh: {grid: [4, 2]}
    material: {law: stvk, young: 1.0e9, poisson: 0.3}
    density: 1000
)";
  const Model model = build_model(load_scene_from_string(shell, kFile));
  EXPECT_NEAR(volume_of(model.bodies[0]), 2.0 * 0.01, 1e-15);
  EXPECT_NEAR(volume_of(model.bodies[0]) * model.bodies[0].density, 20.0, 1e-11);
  const Model cube = build_model(load_scene_from_string(kSmallScene, kFile));
  EXPECT_NEAR(volume_of(cube.bodies[0]), 1.0, 1e-12);
}

/// The SceneError of loading the scene file at `path`, or "".
std::string file_error_of(const std::string& path) {
  try {
    load_scene(path);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

TEST(SceneInput, CommasThatHungYamlCppAreSyntaxErrorsAtTheirLine) {
  // yaml-cpp 0.7's LoadAll never returns on these misplaced commas (found by fuzzing): the loader
  // reports each one as a syntax error at the comma (yaml_document.hpp), at once.
  const std::filesystem::path dir = std::filesystem::path(FASCIA_SOURCE_DIR) / "fuzz" / "regressions" / "scene";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"yaml-cpp-leading-comma.yaml", ":2: YAML syntax error: a ',' at column 1 where a value or a key is expected"},
      {"yaml-cpp-flow-root-then-comma.yaml", ":1: YAML syntax error: a ',' at column 8 where"},
      {"yaml-cpp-tag-then-comma-min.yaml", ":1: YAML syntax error: a ',' at column 2 where"},
      {"yaml-cpp-anchor-line-then-comma-min.yaml", ":3: YAML syntax error: a ',' at column 3 where"},
      {"yaml-cpp-anchor-root-then-comma.yaml", ":1: YAML syntax error: a ',' at column 26 where"},
      {"yaml-cpp-comma-after-carriage-return.yaml", ":2: YAML syntax error: a ',' at column 1 where"},
  };
  for (const auto& c : cases) {
    const std::string path = (dir / c.first).string();
    EXPECT_EQ(file_error_of(path).rfind(path + c.second, 0), 0u) << file_error_of(path);
  }
  for (const std::string& text : {std::string(","), std::string("[1]\n,"), std::string("{a: 1},{b: 2}"),
                                  std::string("'s' ,"), std::string("|\n,"), std::string("# c\n,")})
    EXPECT_NE(error_of(text).find("YAML syntax error: a ','"), std::string::npos) << text;
  EXPECT_EQ(error_of("bodies: []\n,"), std::string(kFile) + ":2: YAML syntax error: end of map not found");
  EXPECT_EQ(error_of("a: 1\n---\nb: 2\n"),
            std::string(kFile) + ":3: a scene file holds one YAML document; a second one starts here (after a '---' or '...' line)");
  EXPECT_EQ(error_of("# only a comment\n"), std::string(kFile) + ": the scene is empty");
}

}  // namespace
}  // namespace fascia
