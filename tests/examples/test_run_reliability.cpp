/// @file
/// A run never reports a wrong answer that looks right (issue 14): overflow is a divergence,
/// a divergence stops within a small Newton budget, the output folder is checked before the
/// solve and cleared of an earlier run's files, summary.json carries the run's status (also
/// after SIGINT) and the probes' and reactions' histories, a bad command line exits 2, and the
/// progress bar survives a static solve that halves its load steps under a real terminal.

#include <gtest/gtest.h>

#include <set>
#include <pty.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <set>
#include <string>
#include <thread>

#include "util/cli_support.hpp"

namespace fascia {
namespace {

/// A 4 m frame beam clamped at x = 0 under its own weight; linear enough at this load that the
/// displacement is proportional to the load factor to 1e-4.
const std::string kBeam = R"(gravity: [0, 0, -9.81]
bodies:
  - name: beam
    geometry: {box: {min: [0, -0.25, -0.25], max: [4, 0.25, 0.25]}}
    frames: {grid: [5, 2, 2]}
    material: {young: 1.0e9, poisson: 0.3}
    density: 1000
constraints:
  - {body: beam, region: {box: {min: [-0.001, -1, -1], max: [0.001, 1, 1]}}, fix: all}
loads:
  - {body: beam, point: [4, 0, 0], force: [0, 0, -10]}
solver: {kind: static, load_steps: 4}
probes:
  - {name: tip, body: beam, point: [4, 0, 0]}
)";

class RunReliability : public CliTest {
 protected:
  fs::path write(const std::string& name, const std::string& text) {
    const fs::path p = dir() / name;
    std::ofstream(p) << text;
    return p;
  }
  /// `fascia run` of a scene text into dir()/name; returns the CLI's result.
  CliResult run(const std::string& name, const std::string& text, const std::string& extra = " --no-vtk") {
    return run_cli("run " + quoted(write(name + ".yaml", text)) + " -o " + quoted(dir() / name) + extra, dir());
  }
  json summary(const std::string& name) { return read_json(dir() / name / "summary.json"); }
};

// ---- overflow is a divergence, never a convergence ----------------------------------------

void expect_overflow_diverges(RunReliability& t, CliResult r, const json& s) {
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(s["status"], "diverged");
  EXPECT_FALSE(s["solver"]["converged"].get<bool>());
  EXPECT_NE(s["solver"]["message"].get<std::string>().find("not finite"), std::string::npos) << s["solver"].dump();
  (void)t;
}

TEST_F(RunReliability, HugePointForceIsADivergenceNotAConvergence) {
  for (const char* force : {"1.0e155", "1.0e300"}) {
    SCOPED_TRACE(force);
    const std::string text = replaced(kBeam, "force: [0, 0, -10]", std::string("force: [0, 0, -") + force + "]");
    const CliResult r = run("force", text);
    const json s = summary("force");
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_EQ(s["status"], "diverged");
    EXPECT_FALSE(s["solver"]["converged"].get<bool>());
    EXPECT_LT(s["solver"]["newton_iterations"].get<int>(), 100);
  }
}

TEST_F(RunReliability, HugeMassIsADivergenceNotAConvergence) {
  const CliResult r = run("mass", replaced(kBeam, "density: 1000", "density: 1.0e160"));
  expect_overflow_diverges(*this, r, summary("mass"));
}

TEST_F(RunReliability, HugeTimeStepIsADivergenceNotAConvergence) {
  const std::string text = replaced(kBeam, "solver: {kind: static, load_steps: 4}",
                                    "solver: {kind: implicit_euler, dt: 1.0e150, steps: 2}");
  const CliResult r = run("dt", text);
  const json s = summary("dt");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(s["status"], "diverged");
  EXPECT_FALSE(s["solver"]["converged"].get<bool>());
}

TEST_F(RunReliability, HugeGravityIsADivergenceNotAConvergence) {
  for (const char* solver : {"{kind: static, load_steps: 4}", "{kind: implicit_euler, dt: 0.01, steps: 3}"}) {
    SCOPED_TRACE(solver);
    std::string text = replaced(kBeam, "gravity: [0, 0, -9.81]", "gravity: [0, 0, -1.0e308]");
    text = replaced(text, "{kind: static, load_steps: 4}", solver);
    const CliResult r = run("gravity", text);
    expect_overflow_diverges(*this, r, summary("gravity"));
  }
}

// ---- a divergence stops soon ---------------------------------------------------------------

TEST_F(RunReliability, AnAbsurdlySoftCantileverStopsWithinASmallNewtonBudget) {
  // examples/cantilever.yaml with young: 3 used to take 450 Newton iterations (309 s).
  const std::string text = replaced(read_text(fs::path(FASCIA_SOURCE_DIR) / "examples" / "cantilever.yaml"),
                                    "young: 200.0e9", "young: 3");
  const CliResult r = run("soft", text);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const json s = summary("soft");
  EXPECT_EQ(s["status"], "diverged");
  EXPECT_LE(s["solver"]["newton_iterations"].get<int>(), 200) << s["solver"]["message"];
  EXPECT_FALSE(s["solver"]["message"].get<std::string>().empty());
}

TEST_F(RunReliability, ALongRunPrintsProgressLinesWhenStderrIsNotATerminal) {
  // Not a timed test: a run of a few seconds must print at least its final line, and every
  // progress line has the documented form.
  const CliResult r = run("beam", kBeam);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::istringstream lines(r.err);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("progress:", 0) == 0) {
      EXPECT_NE(line.find("Newton iteration"), std::string::npos) << line;
    }
  }
  EXPECT_NE(r.err.find("done:"), std::string::npos) << r.err;
}

// ---- output folder --------------------------------------------------------------------------

TEST_F(RunReliability, AnUnusableOutputFolderFailsBeforeTheSolve) {
  const fs::path blocker = write("a_file", "not a folder\n");
  const CliResult r = run_cli("run " + quoted(write("beam.yaml", kBeam)) + " -o " + quoted(blocker / "out") + " --no-vtk",
                              dir());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("output folder"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find((blocker / "out").string()), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("done:"), std::string::npos) << "it solved before failing: " << r.err;
  const CliResult file_as_folder =
      run_cli("run " + quoted(dir() / "beam.yaml") + " -o " + quoted(blocker) + " --no-vtk", dir());
  EXPECT_EQ(file_as_folder.exit_code, 2) << file_as_folder.err;
  EXPECT_NE(file_as_folder.err.find("not a folder"), std::string::npos) << file_as_folder.err;
}

TEST_F(RunReliability, ARunRemovesTheEarlierRunsFilesAndKeepsTheUsers) {
  const fs::path out = dir() / "beam";
  fs::create_directories(out);
  for (const char* stale : {"summary.json", "scene.pvd", "liver_surface_00074.vtu", "beam_points_00003.vtu"})
    std::ofstream(out / stale) << "stale\n";
  std::ofstream(out / "notes.txt") << "mine\n";
  std::ofstream(out / "mesh.vtu") << "mine too\n";
  const CliResult r = run("beam", kBeam, "");  // with VTK output
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::exists(out / "liver_surface_00074.vtu"));
  EXPECT_TRUE(fs::exists(out / "notes.txt"));
  EXPECT_TRUE(fs::exists(out / "mesh.vtu"));
  EXPECT_EQ(summary("beam")["status"], "converged");
  EXPECT_NE(read_text(out / "scene.pvd"), "stale\n");
  EXPECT_NE(read_text(out / "beam_points_00003.vtu"), "stale\n");  // rewritten by this run
  EXPECT_FALSE(fs::exists(out / "beam_points_00005.vtu"));         // 4 load steps: 00000 to 00004
}

TEST_F(RunReliability, SigintStopsTheRunAndTheSummarySaysInterrupted) {
  // A dynamic run long enough to be interrupted: signal it once its summary says "running".
  std::string text = replaced(kBeam, "solver: {kind: static, load_steps: 4}",
                              "solver: {kind: implicit_euler, dt: 0.001, steps: 1000000}");
  const fs::path scene = write("long.yaml", text), out = dir() / "long";
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const std::string err = (dir() / "long_stderr.txt").string();
    freopen(err.c_str(), "w", stderr);
    execl(FASCIA_CLI, FASCIA_CLI, "run", scene.c_str(), "-o", out.c_str(), "--no-vtk", static_cast<char*>(nullptr));
    _exit(127);
  }
  bool running = false;
  for (int k = 0; k < 600 && !running; ++k) {  // at most 60 s to start
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    if (fs::exists(out / "summary.json")) running = read_text(out / "summary.json").find("running") != std::string::npos;
  }
  ASSERT_TRUE(running);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  kill(child, SIGINT);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by a signal instead of stopping cleanly";
  EXPECT_EQ(WEXITSTATUS(status), 130) << read_text(dir() / "long_stderr.txt");
  const json s = read_json(out / "summary.json");
  EXPECT_EQ(s["status"], "interrupted");
  EXPECT_GT(s["solver"]["steps"].get<int>(), 0);
  EXPECT_LT(s["solver"]["steps"].get<int>(), 1000000);
  EXPECT_NE(s["solver"]["message"].get<std::string>().find("SIGINT"), std::string::npos);
}

// ---- summary.json: histories -----------------------------------------------------------------

TEST_F(RunReliability, ProbeAndReactionHistoriesFollowTheLoadSteps) {
  const CliResult r = run("beam", kBeam);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json s = summary("beam");
  const json& h = s["probes"]["tip"]["history"];
  ASSERT_EQ(h["load_factor"].size(), 5u);  // the rest state and 4 load steps
  const double final_z = s["probes"]["tip"]["displacement"][2].get<double>();
  EXPECT_LT(final_z, 0.0);
  for (int k = 0; k <= 4; ++k) {
    EXPECT_EQ(h["step"][k].get<int>(), k);
    EXPECT_NEAR(h["load_factor"][k].get<double>(), 0.25 * k, 1e-15);
    // Small deflection (1e-3 of the length): the response is linear in the load to 1e-3.
    EXPECT_NEAR(h["displacement"][k][2].get<double>(), 0.25 * k * final_z, 1e-3 * std::abs(final_z));
  }
  EXPECT_EQ(h["displacement"][4], s["probes"]["tip"]["displacement"]);
  // The clamp carries the weight and the tip load at every step, in proportion (exact).
  const double weight = 1000 * 4 * 0.5 * 0.5 * 9.81, load = 10.0;
  const json& rh = s["constraints"][0]["history"];
  ASSERT_EQ(rh["load_factor"].size(), 4u);
  for (int k = 0; k < 4; ++k)
    EXPECT_NEAR(rh["reaction_force"][k][2].get<double>(), 0.25 * (k + 1) * (weight + load), 1e-8 * (weight + load));
}

TEST_F(RunReliability, DynamicProbeHistoryIsIndexedByTime) {
  const std::string text =
      replaced(kBeam, "solver: {kind: static, load_steps: 4}", "solver: {kind: implicit_euler, dt: 0.01, steps: 3}");
  ASSERT_EQ(run("dyn", text).exit_code, 0);
  const json s = summary("dyn");
  const json& h = s["probes"]["tip"]["history"];
  ASSERT_EQ(h["time"].size(), 4u);
  for (int k = 0; k <= 3; ++k) EXPECT_NEAR(h["time"][k].get<double>(), 0.01 * k, 1e-12);
  EXPECT_EQ(h["displacement"][0][2].get<double>(), 0.0);
  EXPECT_LT(h["displacement"][3][2].get<double>(), h["displacement"][1][2].get<double>());  // falling
}

// ---- summary.json: energies -----------------------------------------------------------------

TEST_F(RunReliability, ReportedEnergiesOfACoupledSceneObeyClapeyron) {
  // Two FEM blocks bound by an MLS tissue, hanging under gravity at small strain: at the static
  // equilibrium of a linear problem under dead loads, the elastic energy is half the
  // work of the loads (Clapeyron): U = -V_gravity / 2. summary.json's elastic energy used to
  // leave out the FEM (and shell, gauge) energies: then U was only the tissue's part.
  // At 1/100 of the example's gravity the strains are 5e-5: StVK's departure from linearity is
  // of that order, far below the tolerance.
  const std::string text = replaced(read_text(fs::path(FASCIA_SOURCE_DIR) / "examples" / "tissue_hanging_block.yaml"),
                                    "gravity: [0, 0, -9.81]", "gravity: [0, 0, -0.0981]");
  ASSERT_EQ(run("block", text).exit_code, 0);
  const json s = summary("block");
  const double elastic = s["energy"]["elastic"].get<double>(), gravity = s["energy"]["gravity"].get<double>();
  EXPECT_LT(gravity, 0.0);
  EXPECT_NEAR(elastic, -0.5 * gravity, 1e-3 * std::abs(gravity)) << "elastic " << elastic << ", gravity " << gravity;
  // The terms, one per potential and body, add up to the totals (gravity is the only load here).
  const json& e = s["energy"];
  double internal = 0.0, external = 0.0;
  std::set<std::string> names;
  for (const json& t : e["terms"]) {
    const std::string name = t["potential"].get<std::string>();
    (name == "external_loads" ? external : internal) += t["energy"].get<double>();
    names.insert(name + (t["body"].is_null() ? "" : ":" + t["body"].get<std::string>()));
  }
  EXPECT_EQ(names, (std::set<std::string>{"external_loads", "fem_elasticity:lower", "fem_elasticity:upper",
                                          "frame_elasticity:tissue", "gauge_stabilization:tissue",
                                          "interface_penalty:tissue"}));
  EXPECT_NEAR(internal, elastic, 1e-12 * elastic);
  EXPECT_NEAR(external, e["external"].get<double>(), 1e-12 * std::abs(external));
  EXPECT_NEAR(external, gravity, 1e-9 * std::abs(gravity));
  EXPECT_NEAR(e["total_potential"].get<double>(), elastic + external, 1e-12 * std::abs(external));
  EXPECT_EQ(e["load_factor"].get<double>(), 1.0);
}

// ---- the command line ------------------------------------------------------------------------

TEST_F(RunReliability, EveryBadCommandLineExitsTwo) {
  for (const std::string args : {"", "bogus", "run", "run a.yaml --bogus", "check", "check a.yaml b.yaml",
                                 "run a.yaml -o", "validate --only"}) {
    SCOPED_TRACE(args);
    const CliResult r = run_cli(args, dir());
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_FALSE(r.err.empty() && r.out.empty());
  }
  EXPECT_EQ(run_cli("--help", dir()).exit_code, 0);
}

// ---- the progress bar under a pseudo-terminal ----------------------------------------------

/// Runs the CLI with stdout and stderr on a pseudo-terminal; returns (exit code, what it printed).
std::pair<int, std::string> run_in_terminal(const std::vector<std::string>& args) {
  int master = -1;
  const pid_t child = forkpty(&master, nullptr, nullptr, nullptr);
  if (child < 0) return {-1, "forkpty failed"};
  if (child == 0) {
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(FASCIA_CLI));
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(FASCIA_CLI, argv.data());
    _exit(127);
  }
  std::string text;
  char buffer[4096];
  for (;;) {
    const ssize_t n = read(master, buffer, sizeof buffer);
    if (n <= 0) break;  // EIO once the child has closed the terminal
    text.append(buffer, static_cast<std::size_t>(n));
  }
  int status = 0;
  waitpid(child, &status, 0);
  close(master);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text};
}

TEST_F(RunReliability, ProgressBarSurvivesHalvedLoadStepsOnATerminal) {
  // A soft beam bent far in one load step with few Newton iterations allowed: the static
  // solver halves the increment, so it takes more steps than load_steps (the bar used to build
  // a string of negative length and the run died with "basic_string::_M_create").
  std::string text = replaced(kBeam, "young: 1.0e9", "young: 1.0e6");
  text = replaced(text, "solver: {kind: static, load_steps: 4}", "solver: {kind: static, load_steps: 1, max_iterations: 15}");
  const fs::path scene = write("bend.yaml", text), out = dir() / "bend";
  const auto [code, printed] = run_in_terminal({"run", scene.string(), "-o", out.string(), "--no-vtk"});
  EXPECT_EQ(code, 0) << printed;
  EXPECT_EQ(printed.find("basic_string"), std::string::npos) << printed;
  EXPECT_NE(printed.find("[##############################]"), std::string::npos) << printed;
  const json s = read_json(out / "summary.json");
  EXPECT_GT(s["solver"]["steps"].get<int>(), 1) << "the load step was not halved: the test no longer tests that";
}

}  // namespace
}  // namespace fascia
