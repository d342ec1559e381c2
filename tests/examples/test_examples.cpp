/// @file
/// Smoke tests of the example scenes and of the `fascia` command line: every scene in examples/
/// checks and runs through the CLI, converges and writes a consistent ParaView series and
/// summary.json; a few physical facts per example are checked from summary.json; bad scenes exit
/// 2 with "FILE:LINE: KEY.PATH: message" on stderr; a diverging run exits 1 and keeps its output.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <numeric>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "fascia/math/types.hpp"
#include "fascia/scene/scene_loader.hpp"
#include "fascia/shell/shell_body.hpp"
#include "fascia/builders/build_model.hpp"
#include "util/cli_support.hpp"

namespace fascia {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kExamples = fs::path(FASCIA_SOURCE_DIR) / "examples";
const fs::path kBenchScenes = fs::path(FASCIA_SOURCE_DIR) / "bench" / "scenes";

/// Relative tolerances of the physical checks (see each example's comments).
constexpr double kCantileverTipTolerance = 0.015;  // 25 x 5 x 5 frames vs the paper's analytic tip
constexpr double kVpcsLateralTolerance = 0.005;    // the paper's VPCS result is within 0.7 %
constexpr double kRodAngleTolerance = 1e-6;        // prescribed half turn, rad
constexpr double kEquilibriumTolerance = 1e-8;     // reactions vs applied loads, relative
constexpr double kThinStructureTolerance = 0.02;   // plate and rod theory (issue 3 acceptance)
constexpr int kLiverSteps = 30;                    // liver_ligament.yaml has 50: shortened for CI
constexpr double kLiverSagBound = 0.04;            // m: the liver hangs within centimetres (measured: 24 mm)
constexpr double kLiverKineticFraction = 1e-2;     // kinetic / elastic energy once settled (measured: 1.5e-3)
constexpr double kLiverWeightTolerance = 0.01;     // rim reaction vs weight, relative, at 30 steps (measured: 0.15 %)

/// The files listed in a .pvd collection, in order.
std::vector<std::string> pvd_files(const fs::path& pvd) {
  const std::string text = read_text(pvd);
  std::vector<std::string> files;
  const std::regex dataset(R"re(<DataSet\b[^>]*\bfile="([^"]+)")re");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), dataset); it != std::sregex_iterator(); ++it)
    files.push_back((*it)[1]);
  return files;
}

/// Checks scene.pvd: well formed, every listed file exists and is a complete VTK XML file,
/// and the folder holds no .vtu it does not list. Returns the number of .vtu files.
int check_pvd(const fs::path& out) {
  const fs::path pvd = out / "scene.pvd";
  EXPECT_TRUE(fs::exists(pvd)) << pvd;
  const std::string text = read_text(pvd);
  EXPECT_NE(text.find("<VTKFile type=\"Collection\""), std::string::npos);
  EXPECT_NE(text.find("</VTKFile>"), std::string::npos) << "truncated " << pvd;
  const std::vector<std::string> listed = pvd_files(pvd);
  EXPECT_FALSE(listed.empty());
  for (const std::string& f : listed) {
    SCOPED_TRACE(f);
    EXPECT_TRUE(fs::exists(out / f));
    const std::string vtu = read_text(out / f);
    EXPECT_EQ(vtu.rfind("<?xml", 0), 0u);
    EXPECT_NE(vtu.find("</VTKFile>"), std::string::npos) << "truncated";
  }
  int vtu_count = 0;
  for (const auto& entry : fs::directory_iterator(out))
    if (entry.path().extension() == ".vtu") {
      ++vtu_count;
      EXPECT_NE(std::find(listed.begin(), listed.end(), entry.path().filename().string()), listed.end())
          << entry.path() << " is not listed in scene.pvd";
    }
  EXPECT_EQ(static_cast<std::size_t>(vtu_count), listed.size());
  return vtu_count;
}

/// The names of the scene files (.yaml) in `folder`, sorted, without their extension.
std::vector<std::string> scene_names(const fs::path& folder) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder))
    if (entry.path().extension() == ".yaml") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::vector<std::string> example_scenes() { return scene_names(kExamples); }

double norm(const json& v) {
  return std::sqrt(v[0].get<double>() * v[0].get<double>() + v[1].get<double>() * v[1].get<double>() +
                   v[2].get<double>() * v[2].get<double>());
}

// ------------------------------------------------------------------------------------------
// Every example.

class ExampleScene : public CliTest, public ::testing::WithParamInterface<std::string> {
 protected:
  fs::path scene() const { return kExamples / (GetParam() + ".yaml"); }
};

TEST_P(ExampleScene, Checks) {
  const CliResult r = run_cli("check " + quoted(scene()), dir());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("ok"), std::string::npos) << r.out;
}

TEST_P(ExampleScene, RunsConvergesAndWritesItsOutput) {
  const fs::path out = dir() / "out";
  const CliResult r = run_cli("run " + quoted(scene()) + " -o " + quoted(out), dir());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_TRUE(fs::exists(out / "summary.json"));
  const json summary = read_json(out / "summary.json");
  EXPECT_TRUE(summary["solver"]["converged"].get<bool>()) << summary["solver"].dump();

  const SceneSpec spec = load_scene(scene().string());
  const int steps = summary["solver"]["steps"].get<int>();
  if (spec.solver.kind == SolverKind::Static)
    EXPECT_GE(steps, spec.solver.load_steps);
  else
    EXPECT_EQ(steps, spec.solver.steps);
  // The rest state, every output_every-th step and the last one; three files per body each time.
  const int every = spec.solver.output_every;
  const int outputs = 1 + steps / every + (steps % every != 0 ? 1 : 0);
  const int bodies = static_cast<int>(summary["bodies"].size());
  EXPECT_EQ(bodies, static_cast<int>(spec.bodies.size()));
  EXPECT_EQ(check_pvd(out), 3 * bodies * outputs) << steps << " steps, output every " << every;
  for (const auto& [name, probe] : summary["probes"].items())
    for (const auto& x : probe["displacement"]) EXPECT_TRUE(x.is_number()) << name << " has a NaN";
}

INSTANTIATE_TEST_SUITE_P(Examples, ExampleScene, ::testing::ValuesIn(example_scenes()),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });

/// The benchmark scenes (bench/scenes, timed by scripts/time_user_path.sh) load and resolve, their
/// meshes found: a check, not a run (their runs are the performance tables).
std::vector<std::string> bench_scenes() { return scene_names(kBenchScenes); }

class BenchScene : public CliTest, public ::testing::WithParamInterface<std::string> {};

TEST_P(BenchScene, Checks) {
  const CliResult r = run_cli("check " + quoted(kBenchScenes / (GetParam() + ".yaml")), dir());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("ok"), std::string::npos) << r.out;
}

INSTANTIATE_TEST_SUITE_P(Bench, BenchScene, ::testing::ValuesIn(bench_scenes()),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });

// ------------------------------------------------------------------------------------------
// Physical facts, from summary.json.

class ExamplePhysics : public CliTest {
 protected:
  json run_example(const std::string& name) {
    const fs::path out = dir() / name;
    const CliResult r =
        run_cli("run " + quoted(kExamples / (name + ".yaml")) + " -o " + quoted(out) + " --no-vtk", dir());
    EXPECT_EQ(r.exit_code, 0) << r.err;
    json summary = read_json(out / "summary.json");
    EXPECT_TRUE(summary["solver"]["converged"].get<bool>());
    return summary;
  }
};

TEST_F(ExamplePhysics, CantileverTipMatchesTheAnalyticDeflectionAndTheClampCarriesTheWeight) {
  const json s = run_example("cantilever");
  const double tip = s["probes"]["tip"]["displacement"][2].get<double>();
  EXPECT_NEAR(tip, -0.1502, kCantileverTipTolerance * 0.1502);
  const double weight = 31200 * 9.81;
  const json& reaction = s["constraints"][0]["reaction_force"];
  EXPECT_NEAR(reaction[2].get<double>(), weight, kEquilibriumTolerance * weight);
  EXPECT_NEAR(reaction[0].get<double>(), 0.0, kEquilibriumTolerance * weight);
  EXPECT_NEAR(reaction[1].get<double>(), 0.0, kEquilibriumTolerance * weight);
  // The clamp's moment: the weight at the (deflected) centre of mass, about 8 m from the clamp.
  EXPECT_NEAR(-s["constraints"][0]["reaction_torque"][1].get<double>(), weight * 8.0, 1e-3 * weight * 8.0);
}

TEST_F(ExamplePhysics, DynamicCantileverSettles) {
  const json s = run_example("cantilever_dynamic");
  EXPECT_LT(s["energy"]["kinetic"].get<double>(), 1e-6 * s["energy"]["elastic"].get<double>());
  EXPECT_NEAR(s["constraints"][0]["reaction_force"][2].get<double>(), 31200 * 9.81, 1e-3 * 31200 * 9.81);
  EXPECT_LT(s["probes"]["tip"]["displacement"][2].get<double>(), -0.1);
}

TEST_F(ExamplePhysics, VpcsLateralDisplacementIsPoissonTimesStrainTimesRadius) {
  const json s = run_example("vpcs_traction");
  const double expected = 0.3 * (0.003 / 6.0) * 1.0;  // nu * axial strain * radius
  const json& p = s["probes"];
  // A = (3, 1, 0) and B = (3, -1, 0) move inwards along y, C = (3, 0, 1) along z.
  EXPECT_NEAR(p["A"]["displacement"][1].get<double>(), -expected, kVpcsLateralTolerance * expected);
  EXPECT_NEAR(p["B"]["displacement"][1].get<double>(), expected, kVpcsLateralTolerance * expected);
  EXPECT_NEAR(p["C"]["displacement"][2].get<double>(), -expected, kVpcsLateralTolerance * expected);
  EXPECT_NEAR(p["axis_end"]["displacement"][0].get<double>(), 0.003, 1e-12);
  // The two faces carry equal and opposite axial forces, and the rigid-mode supports carry none.
  const double pull = s["constraints"][3]["reaction_force"][0].get<double>();
  EXPECT_GT(pull, 0.0);
  EXPECT_NEAR(s["constraints"][0]["reaction_force"][0].get<double>(), -pull, kEquilibriumTolerance * pull);
  EXPECT_LT(norm(s["constraints"][1]["reaction_force"]), kEquilibriumTolerance * pull);
  EXPECT_LT(norm(s["constraints"][2]["reaction_force"]), kEquilibriumTolerance * pull);
}

TEST_F(ExamplePhysics, RodEndTurnsHalfATurnAndEveryFrameTwists) {
  const json s = run_example("rod_torsion");
  const json& p = s["probes"];
  EXPECT_NEAR(norm(p["frame9"]["rotation_vector"]), std::numbers::pi, kRodAngleTolerance);
  EXPECT_NEAR(norm(p["frame0"]["rotation_vector"]), 0.0, kRodAngleTolerance);
  double previous = 0.0;
  for (int k = 1; k <= 9; ++k) {
    SCOPED_TRACE(k);
    const json& rv = p["frame" + std::to_string(k)]["rotation_vector"];
    const double angle = norm(rv);
    EXPECT_GT(angle, previous + 0.1);  // all frames twist, more and more along the rod
    EXPECT_NEAR(std::abs(rv[0].get<double>()), angle, kRodAngleTolerance);  // about the rod's axis
    previous = angle;
  }
}

TEST_F(ExamplePhysics, SheetSupportsCarryThePush) {
  const json s = run_example("sheet");
  const json& c = s["constraints"];
  EXPECT_NEAR(c[0]["reaction_force"][2].get<double>() + c[1]["reaction_force"][2].get<double>(), 300.0,
              kEquilibriumTolerance * 300.0);
  EXPECT_NEAR(c[0]["reaction_force"][2].get<double>(), 150.0, 1e-6 * 300.0);  // symmetric
  EXPECT_LT(s["probes"]["centre"]["displacement"][2].get<double>(), 0.0);
}

TEST_F(ExamplePhysics, ClampedPlateMatchesKirchhoff) {
  // w = 0.0012653 q a^4 / D with q = rho h g (see the scene's header); issue 3: within 2 %.
  const json s = run_example("plate_clamped");
  const double a = 1.0, h = 0.01, young = 200.0e9, nu = 0.3, q = 7800.0 * h * 9.81;
  const double D = young * h * h * h / (12.0 * (1.0 - nu * nu));
  const double kirchhoff = 0.0012653 * q * a * a * a * a / D;
  EXPECT_NEAR(-s["probes"]["centre"]["displacement"][2].get<double>(), kirchhoff, kThinStructureTolerance * kirchhoff);
  double support = 0.0;  // each edge frame is held by one constraint
  for (int c = 0; c < 4; ++c) support += s["constraints"][c]["reaction_force"][2].get<double>();
  EXPECT_NEAR(support, q * a * a, kEquilibriumTolerance * q * a * a);
}

TEST_F(ExamplePhysics, RodCantileverMatchesEulerBernoulli) {
  // P L^3 / (3 E I), I = pi r^4 / 4 for the section of area pi 1e-4 m^2; issue 3: within 2 %.
  const json s = run_example("rod_cantilever");
  const double r = 0.01, I = std::numbers::pi * r * r * r * r / 4.0;
  const double euler_bernoulli = 1.0 / (3.0 * 200.0e9 * I);
  EXPECT_NEAR(-s["probes"]["tip"]["displacement"][2].get<double>(), euler_bernoulli,
              kThinStructureTolerance * euler_bernoulli);
  EXPECT_NEAR(s["constraints"][0]["reaction_force"][2].get<double>(), 1.0, kEquilibriumTolerance);
}

TEST_F(ExamplePhysics, ThreeBeamsTheSofterTheLower) {
  const json s = run_example("three_beams");
  for (int b = 0; b < 3; ++b)
    EXPECT_NEAR(s["constraints"][b]["reaction_force"][2].get<double>(), 0.3 * 9.81, kEquilibriumTolerance * 3.0);
  const double t18 = s["probes"]["tip_18kPa"]["displacement"][2].get<double>();
  const double t9 = s["probes"]["tip_9kPa"]["displacement"][2].get<double>();
  const double t3 = s["probes"]["tip_3kPa"]["displacement"][2].get<double>();
  EXPECT_LT(t18, 0.0);
  EXPECT_LT(t9, t18);
  EXPECT_LT(t3, t9);
}

TEST_F(ExamplePhysics, Figure8BeamCarriesItsWeight) {
  const json s = run_example("beam_figure8");
  EXPECT_NEAR(s["constraints"][0]["reaction_force"][2].get<double>(), 5 * 9.81, kEquilibriumTolerance * 50.0);
  EXPECT_LT(s["probes"]["tip"]["displacement"][2].get<double>(), -1.0);  // large deflection
}

TEST_F(ExamplePhysics, FemHexCantileverCarriesItsWeightAndIsStifferThanBeamTheory) {
  const json s = run_example("fem_cantilever_hex");
  const double weight = 31200 * 9.81;
  EXPECT_NEAR(s["constraints"][0]["reaction_force"][2].get<double>(), weight, kEquilibriumTolerance * weight);
  EXPECT_EQ(s["bodies"]["beam"]["dofs"].get<int>(), 3 * 49 * 4 * 4);
  // Timoshenko: q L^4 / (8 E I) + q L^2 / (2 k G A) = 0.1506 m. Locking hexes are stiffer:
  // measured 16 % on this mesh.
  const double tip = -s["probes"]["tip"]["displacement"][2].get<double>();
  EXPECT_GT(tip, 0.80 * 0.1506);
  EXPECT_LT(tip, 0.90 * 0.1506);
}

TEST_F(ExamplePhysics, FemTetRodCarriesItsWeightAndTipLoadAndBendsSymmetrically) {
  const json s = run_example("fem_beam_tet");
  const json& beam = s["bodies"]["rod"];
  EXPECT_EQ(beam["model"].get<std::string>(), "fem_tet");
  EXPECT_EQ(beam["dofs"].get<int>(), 3 * beam["nodes"].get<int>());  // rotations locked
  // Weight of the meshed volume (an inscribed polygon of the disk) plus the 1 kN tip load.
  const double weight = s["constraints"][0]["reaction_force"][2].get<double>() - 1000.0;
  const double disk = 1000 * std::numbers::pi * 0.25 * 0.25 * 4 * 9.81;
  EXPECT_GT(weight, 0.97 * disk);
  EXPECT_LT(weight, disk);
  const json& tip = s["probes"]["tip"]["displacement"];
  EXPECT_LT(tip[2].get<double>(), -0.1);
  EXPECT_LT(std::abs(tip[1].get<double>()), 1e-9);  // the reflected Kuhn split is symmetric
  // The tip probe sits on the tip's centre node: point and frame probes agree.
  EXPECT_NEAR(tip[2].get<double>(), s["probes"]["tip_node"]["displacement"][2].get<double>(), 1e-12);
}

/// The figure 12 scene's text with its mesh paths made absolute (so that a variant runs from any
/// folder).
std::string figure12_text() {
  std::string text = read_text(kExamples / "figure12_uterus_bladder.yaml");
  const std::string key = "file: meshes/";
  for (auto at = text.find(key); at != std::string::npos; at = text.find(key, at + 1))
    text.replace(at, key.size(), "file: " + (kExamples / "meshes").string() + "/");
  return text;
}

/// How many frames of body `organ` the integration points of body `tissue` use.
/// The area (m^2) of organ `organ` that the tissue's tie covers.
double tied_area(const Model& model, int tissue, int organ) {
  double area = 0.0;
  for (const TissueInterface& in : model.interfaces)
    if (in.tissue == tissue)
      for (int q = 0; q < in.size(); ++q)
        if (in.organ[static_cast<std::size_t>(q)] == organ) area += in.area[static_cast<std::size_t>(q)];
  return area;
}

/// Runs a variant of the figure 12 scene (text) through the CLI and returns its summary.
json run_figure12_variant(const std::string& text, const fs::path& dir, const std::string& name) {
  const fs::path scene = dir / (name + ".yaml"), out = dir / name;
  std::ofstream(scene) << text;
  const CliResult r = run_cli("run " + quoted(scene) + " -o " + quoted(out) + " --no-vtk", dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return read_json(out / "summary.json");
}

/// The figure 12 scene with another solver line.
std::string figure12_with_solver(const std::string& solver) {
  const std::string text = figure12_text();
  return text.substr(0, text.find("solver:")) + solver + "\n";
}

TEST_F(ExamplePhysics, Figure12BladderHangsFromTheTissueUnderTheHeldUterus) {
  // The example's tissue is tied to both organs' facing sides (a few cm^2 each). The static run
  // below shares frames: about 22 of its own and 800 integration points. Its equilibrium (static, the state the example's dynamics settles to: the same
  // probes within 0.1 mm) is finite, bounded, and the held uterus carries all the weight.
  const Model model = build_model(load_scene((kExamples / "figure12_uterus_bladder.yaml").string()));
  ASSERT_EQ(model.bodies.size(), 3u);
  std::printf("[ figure 12 ] the tissue is tied to %.3e m^2 of the uterus and %.3e m^2 of the bladder\n", tied_area(model, 2, 0),
              tied_area(model, 2, 1));
  EXPECT_GT(tied_area(model, 2, 0), 1e-4);
  EXPECT_GT(tied_area(model, 2, 1), 1e-4);
  double weight = 0.0;
  for (const Body& b : model.bodies)
    weight += 9.81 * (b.shell ? b.shell->area * b.shell->material.thickness * b.density
                              : b.density * std::accumulate(b.points.volume.begin(), b.points.volume.end(), 0.0));
  // Static with the paper's shared frames: with the default tie, static Newton on this scene
  // stalls along the tissue's gauge modes at default settings (it converges at
  // gauge_stabilization 1e-3; the example's dynamics converge): docs/validation.md, "Coupling",
  // known limits.
  std::string text = figure12_with_solver("solver: {kind: static, load_steps: 1, tolerance: 1.0e-8}");
  text.insert(text.find("constraints:"), "    coupling: shared_frames\n");
  const json s = run_figure12_variant(text, dir(), "static");
  EXPECT_TRUE(s["solver"]["converged"].get<bool>());
  const json& tissue = s["bodies"]["tissue"];
  EXPECT_NEAR(tissue["frames"].get<int>(), 22, 3);
  EXPECT_NEAR(tissue["integration_points"].get<int>(), 800, 50);
  for (const auto& [name, probe] : s["probes"].items())
    for (int k = 0; k < 3; ++k) ASSERT_TRUE(probe["displacement"][k].is_number()) << name;  // NaN is written as null
  // The bladder hangs from the tissue: it moves down and stretches (its bottom further than its
  // top), by a few mm, far less than its 50 mm height; the uterus sags less than the bladder.
  const double bottom = s["probes"]["bladder_bottom"]["displacement"][2].get<double>();
  const double top = s["probes"]["bladder_top"]["displacement"][2].get<double>();
  const double underside = s["probes"]["uterus_underside"]["displacement"][2].get<double>();
  std::printf("[ figure 12 ] bladder bottom %.2f mm, top %.2f mm, uterus underside %.2f mm\n", 1e3 * bottom, 1e3 * top, 1e3 * underside);
  EXPECT_LT(top, 0.0);
  EXPECT_LT(bottom, top);
  EXPECT_GT(bottom, -0.02);
  EXPECT_LT(underside, 0.0);
  EXPECT_GT(underside, top - 0.002);
  double held = 0.0;
  for (const json& c : s["constraints"]) held += c["reaction_force"][2].get<double>();
  EXPECT_NEAR(held, weight, 1e-6 * weight);
}

TEST_F(ExamplePhysics, Figure12BladderFallsWithoutTheTissue) {
  // The scene without its tissue, undamped, 4 steps: nothing holds the bladder, it falls as
  // backward Euler's free fall u_n = g h^2 n (n + 1) / 2 exactly; the held uterus stays (it
  // moves less than a tenth of that).
  std::string text = figure12_with_solver("solver: {kind: implicit_euler, dt: 0.02, steps: 4, tolerance: 1.0e-12}");
  text.erase(text.find("  - name: tissue"), text.find("constraints:") - text.find("  - name: tissue"));
  const json s = run_figure12_variant(text, dir(), "no_tissue");
  EXPECT_TRUE(s["solver"]["converged"].get<bool>());
  const double h = 0.02, n = 4, expected = 9.81 * h * h * n * (n + 1) / 2.0;
  EXPECT_NEAR(-s["probes"]["bladder_bottom"]["displacement"][2].get<double>(), expected, 1e-6 * expected);
  EXPECT_NEAR(-s["probes"]["bladder_top"]["displacement"][2].get<double>(), expected, 1e-6 * expected);
  const double underside = s["probes"]["uterus_underside"]["displacement"][2].get<double>();
  std::printf("[ figure 12 ] without tissue: bladder falls %.2f mm, uterus underside %.2f mm\n", 1e3 * expected, 1e3 * underside);
  EXPECT_LT(std::abs(underside), 0.1 * expected);
}

// ------------------------------------------------------------------------------------------
// The liver hung from the diaphragm by a ligament (examples/liver_ligament.yaml, issue 4).

/// The liver scene's text with its meshes named by absolute paths (so that it runs from the
/// test's folder), `steps` time steps, and the ligament left out if asked.
std::string liver_scene(int steps, bool ligament) {
  std::string text = read_text(kExamples / "liver_ligament.yaml");
  const std::string meshes = (kExamples / "meshes").string() + "/";
  for (const std::string mesh : {"liver_organ.msh", "diaphragm_dome.msh"})
    text = replaced(text, "file: meshes/" + mesh, "file: " + meshes + mesh);
  text = replaced(text, "steps: 50", "steps: " + std::to_string(steps));
  if (!ligament) {
    const std::size_t begin = text.find("  - name: ligament"), end = text.find("constraints:");
    EXPECT_LT(begin, end);
    text.erase(begin, end - begin);
  }
  return text;
}

class LiverExample : public CliTest {
 protected:
  json run(int steps, bool ligament) {
    const fs::path scene = dir() / (ligament ? "liver.yaml" : "liver_alone.yaml");
    std::ofstream(scene) << liver_scene(steps, ligament);
    const fs::path out = dir() / scene.stem();
    const CliResult r = run_cli("run " + quoted(scene) + " -o " + quoted(out) + " --no-vtk", dir());
    EXPECT_EQ(r.exit_code, 0) << r.err;
    json summary = read_json(out / "summary.json");
    EXPECT_TRUE(summary["solver"]["converged"].get<bool>()) << summary["solver"].dump();
    return summary;
  }
};

TEST_F(LiverExample, LigamentIsTiedToTheLiversTopAndTheDomesApex) {
  const json s = run(1, true);
  const json& tie = s["bodies"]["ligament"]["interface"];
  std::printf("[ liver ] the ligament is tied to %s\n", tie.dump().c_str());
  // The liver's top and the dome's underside inside the cylinder (radius 30 mm: 2.8e-3 m^2).
  for (const char* organ : {"liver", "diaphragm"}) {
    EXPECT_GT(tie[organ]["points"].get<int>(), 100) << organ;
    EXPECT_GT(tie[organ]["area"].get<double>(), 5e-4) << organ;
    EXPECT_LT(tie[organ]["area"].get<double>(), 5e-3) << organ;
  }
  // The liver's nodes keep their 3 DOF (the tie acts on their displacement only).
  const json& liver = s["bodies"]["liver"];
  EXPECT_EQ(liver["dofs"].get<int>(), 3 * liver["nodes"].get<int>());
  EXPECT_EQ(liver["elements"].get<int>(), 787);
  EXPECT_EQ(s["bodies"]["diaphragm"]["triangles"].get<int>(), 226);
}

/// Backward Euler's fall of a free body from rest under gravity g with mass-proportional damping
/// alpha: v_k = (v_{k-1} + h g) / (1 + h alpha), u_n = h (v_1 + ... + v_n) (alpha = 0: g h^2 n (n + 1) / 2).
double damped_free_fall(double g, double h, double alpha, int n) {
  double v = 0.0, u = 0.0;
  for (int k = 0; k < n; ++k) {
    v = (v + h * g) / (1.0 + h * alpha);
    u += h * v;
  }
  return u;
}

TEST_F(LiverExample, HangsFromTheLigamentAndSettlesWithoutItItFalls) {
  // Implicit Euler from rest (the scene's dt and damping). Held by the ligament, the liver drops
  // by a bounded amount, centimetres, and comes to rest.
  const SolverSpec solver = load_scene((kExamples / "liver_ligament.yaml").string()).solver;
  const double h = solver.dt, alpha = solver.rayleigh_mass;
  const int n = kLiverSteps;
  const json held = run(n, true);
  const double free_fall = damped_free_fall(9.81, h, alpha, n);
  for (const std::string probe : {"liver_bottom", "liver_centre", "liver_top", "left_lobe_tip"}) {
    SCOPED_TRACE(probe);
    const json& u = held["probes"][probe]["displacement"];
    std::printf("[ liver ] %s after %d steps: (%.4e, %.4e, %.4e) m; free fall %.4e m\n", probe.c_str(), n,
                u[0].get<double>(), u[1].get<double>(), u[2].get<double>(), free_fall);
    EXPECT_LT(u[2].get<double>(), 0.0);  // it sags
    EXPECT_LT(norm(u), kLiverSagBound);  // bounded: centimetres
    EXPECT_LT(norm(u), 0.1 * free_fall);
  }
  const double kinetic = held["energy"]["kinetic"].get<double>();
  const double elastic = held["energy"]["elastic"].get<double>();
  std::printf("[ liver ] kinetic %.3e J, elastic %.3e J\n", kinetic, elastic);
  EXPECT_LT(kinetic, kLiverKineticFraction * elastic);  // settling
  // Settled, the diaphragm's rim carries the weight of all three bodies (lumped masses).
  double mass = 0.0;
  for (const FrameInertia& fi : build_model(load_scene((kExamples / "liver_ligament.yaml").string())).frame_inertia)
    mass += fi.mass;
  const double rim = held["constraints"][0]["reaction_force"][2].get<double>();
  std::printf("[ liver ] rim reaction %.4f N, weight %.4f N (%.4f kg)\n", rim, 9.81 * mass, mass);
  EXPECT_NEAR(rim, 9.81 * mass, kLiverWeightTolerance * 9.81 * mass);

  // Without the ligament nothing holds the liver: every point falls as the damped free fall of
  // backward Euler, exactly (uniform gravity and damping on a free body).
  const int m = 10;
  const json fell = run(m, false);
  const double expected = damped_free_fall(9.81, h, alpha, m);
  for (const std::string probe : {"liver_bottom", "liver_top", "left_lobe_tip"}) {
    const double drop = -fell["probes"][probe]["displacement"][2].get<double>();
    std::printf("[ liver ] without the ligament, %s drops %.9e m after %d steps, free fall %.9e m\n", probe.c_str(),
                drop, m, expected);
    EXPECT_NEAR(drop, expected, 1e-8 * expected) << probe;
  }
}

// ------------------------------------------------------------------------------------------
// The command line on bad input and on divergence.

/// A small valid scene; each bad scene below changes one thing in it.
const std::string kSmallScene = R"(gravity: [0, 0, -9.81]
bodies:
  - name: beam
    geometry: {box: {min: [0, -0.25, -0.25], max: [4, 0.25, 0.25]}}
    frames: {grid: [5, 2, 2]}
    material: {young: 1.0e6, poisson: 0.3}
    density: 1000
constraints:
  - {body: beam, region: {box: {min: [-0.001, -1, -1], max: [0.001, 1, 1]}}, fix: all}
solver: {kind: static, load_steps: 1}
probes:
  - {name: tip, body: beam, point: [4, 0, 0]}
)";

/// 1-based line of the first occurrence of needle.

// ------------------------------------------------------------------------------------------
// The scenes of docs/performance.md.

class PerformanceScene : public CliTest {
 protected:
  static fs::path scene(const std::string& name) {
    return fs::path(FASCIA_SOURCE_DIR) / "docs" / "performance" / (name + ".yaml");
  }
  /// Runs a scene (its text) and returns its summary; the run must converge.
  json run(const std::string& name, const std::string& text) {
    const fs::path file = dir() / (name + ".yaml"), out = dir() / name;
    std::ofstream(file) << text;
    const CliResult r = run_cli("run " + quoted(file) + " -o " + quoted(out) + " --no-vtk", dir());
    EXPECT_EQ(r.exit_code, 0) << r.err;
    const json summary = read_json(out / "summary.json");
    EXPECT_TRUE(summary["solver"]["converged"].get<bool>()) << summary["solver"].dump();
    return summary;
  }
};

TEST_F(PerformanceScene, BothTissueScenesCheck) {
  for (const char* name : {"tissue22", "tissue22_interactive"}) {
    const CliResult r = run_cli("check " + quoted(scene(name)), dir());
    EXPECT_EQ(r.exit_code, 0) << name << ": " << r.err;
  }
}

TEST_F(PerformanceScene, InteractiveTissueSettlesOnItsStaticEquilibrium) {
  // Linearised implicit Euler with a matrix 20 steps old is not a converged backward Euler
  // step, but at rest its residual is the static one: after 1000 steps (1 s, settled) the
  // hanging tissue must sit on the static equilibrium of the same scene.
  const std::string text = read_text(scene("tissue22_interactive"));
  const json dynamic = run("interactive", text);
  std::string statics = std::regex_replace(text, std::regex("kind: implicit_euler"), "kind: static");
  statics = std::regex_replace(statics, std::regex("max_iterations: 1\n"), "max_iterations: 50\n");
  statics = std::regex_replace(statics, std::regex("tolerance: 1.0e-6"), "tolerance: 1.0e-10");
  const json equilibrium = run("static", statics);
  const json& a = dynamic["probes"]["bottom"]["displacement"];
  const json& b = equilibrium["probes"]["bottom"]["displacement"];
  const Vec3 da(a[0].get<double>(), a[1].get<double>(), a[2].get<double>());
  const Vec3 db(b[0].get<double>(), b[1].get<double>(), b[2].get<double>());
  std::cout << "[ tissue22 ] interactive bottom " << da.transpose() << " vs static " << db.transpose() << "\n";
  EXPECT_GT(db.norm(), 1e-4);  // it does hang (0.29 mm)
  // The sag to 1e-4; sideways, what is left of the vibration (kinetic energy ~1e-10 J, an
  // amplitude of a few 1e-7 m, as with full Newton) allows 2e-3 of the displacement.
  EXPECT_NEAR(da.z(), db.z(), 1e-4 * std::abs(db.z()));
  EXPECT_LT((da - db).norm(), 2e-3 * db.norm());
  EXPECT_LT(dynamic["energy"]["kinetic"].get<double>(), 1e-5 * std::abs(dynamic["energy"]["gravity"].get<double>()));
}

class CommandLine : public CliTest {
 protected:
  fs::path write(const std::string& name, const std::string& text) {
    const fs::path p = dir() / name;
    std::ofstream(p) << text;
    return p;
  }
  /// `fascia check` and `fascia run` both exit 2 and say "FILE:LINE: KEY: ..." on stderr.
  void expect_bad_input(const std::string& name, const std::string& text, int line, const std::string& key) {
    const fs::path scene = write(name, text);
    for (const std::string command : {"check ", "run "}) {
      SCOPED_TRACE(command + name);
      const CliResult r =
          run_cli(command + quoted(scene) + (command == "run " ? " -o " + quoted(dir() / "out") : ""), dir());
      EXPECT_EQ(r.exit_code, 2) << r.err;
      const std::string where = name + ":" + std::to_string(line) + ":";
      EXPECT_NE(r.err.find(where), std::string::npos) << "expected '" << where << "' in: " << r.err;
      EXPECT_NE(r.err.find(key), std::string::npos) << "expected '" << key << "' in: " << r.err;
    }
  }
};

TEST_F(CommandLine, TheSmallSceneIsValid) {
  const CliResult r = run_cli("check " + quoted(write("small.yaml", kSmallScene)), dir());
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST_F(CommandLine, UnknownKeyExitsTwoNamingFileLineAndKey) {
  const std::string text = replaced(kSmallScene, "    density: 1000\n", "    density: 1000\n    colour: red\n");
  expect_bad_input("unknown_key.yaml", text, line_of(text, "colour"), "bodies[0].colour");
}

TEST_F(CommandLine, PoissonOneHalfExitsTwoNamingFileLineAndKey) {
  const std::string text = replaced(kSmallScene, "poisson: 0.3", "poisson: 0.5");
  expect_bad_input("poisson.yaml", text, line_of(text, "poisson"), "bodies[0].material.poisson");
}

TEST_F(CommandLine, RegionSelectingNothingExitsTwoNamingFileLineAndKey) {
  const std::string text =
      replaced(kSmallScene, "min: [-0.001, -1, -1], max: [0.001, 1, 1]", "min: [10, -1, -1], max: [11, 1, 1]");
  expect_bad_input("empty_region.yaml", text, line_of(text, "min: [10"), "constraints[0].region");
}

TEST_F(CommandLine, YamlSyntaxErrorExitsTwoNamingFileAndLine) {
  const std::string text = replaced(kSmallScene, "fix: all}", "fix: all");
  const fs::path scene = write("syntax.yaml", text);
  const CliResult r = run_cli("check " + quoted(scene), dir());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  // The parser reports the line where it noticed the problem: at or after the unclosed brace.
  const std::regex where(R"(syntax\.yaml:(\d+): YAML syntax error)");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.err, m, where)) << r.err;
  EXPECT_GE(std::stoi(m[1]), line_of(text, "fix: all"));
}

TEST_F(CommandLine, MissingSceneFileExitsTwoNamingIt) {
  for (const std::string command : {"check ", "run "}) {
    const CliResult r = run_cli(command + quoted(dir() / "no_such_scene.yaml"), dir());
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("no_such_scene.yaml"), std::string::npos) << r.err;
  }
}

TEST_F(CommandLine, NoSubcommandExitsNonZero) {
  const CliResult r = run_cli("", dir());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_FALSE(r.err.empty() && r.out.empty());
}

TEST_F(CommandLine, DivergingRunExitsOneAndKeepsItsOutput) {
  // An absurdly soft beam under a huge gravity, one load step, three Newton iterations.
  std::string text = replaced(kSmallScene, "young: 1.0e6", "young: 1");
  text = replaced(text, "gravity: [0, 0, -9.81]", "gravity: [0, 0, -1.0e4]");
  text = replaced(text, "load_steps: 1}", "load_steps: 1, max_iterations: 3}");
  const fs::path out = dir() / "out";
  const CliResult r = run_cli("run " + quoted(write("diverging.yaml", text)) + " -o " + quoted(out), dir());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("diverged"), std::string::npos) << r.err;
  ASSERT_TRUE(fs::exists(out / "summary.json"));
  const json summary = read_json(out / "summary.json");
  EXPECT_FALSE(summary["solver"]["converged"].get<bool>());
  EXPECT_FALSE(summary["solver"]["message"].get<std::string>().empty());
  EXPECT_GE(check_pvd(out), 3);  // at least the rest state, every listed file complete
}

}  // namespace
}  // namespace fascia
