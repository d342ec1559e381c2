// fascia: the command-line front end. Subcommands:
//   fascia run SCENE [-o DIR] [--no-vtk]   simulate, write ParaView output and summary.json
//   fascia check SCENE                     validate a scene and print what it resolves to
//   fascia validate [--quick] [-o DIR]     run the validation cases, write DIR/report.md
//   fascia view SCENE [--port N]           run it live, shown on a page at http://127.0.0.1:N/
// Logs go to stderr, results to files; exit code 0 on success, 1 on divergence, 2 on bad input.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "fascia/geometry/primitive.hpp"
#include "fascia/scene/scene_loader.hpp"
#include "fascia/builders/build_model.hpp"
#include "fascia/sim/simulation.hpp"
#include "fascia/validate/validate.hpp"

namespace {

constexpr int kExitDiverged = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitInterrupted = 130;  // 128 + SIGINT, the shells' convention

/// The signal that asked the run to stop (SIGINT, SIGTERM), 0 while none did.
volatile std::sig_atomic_t g_stop_signal = 0;

extern "C" void request_stop(int signal) { g_stop_signal = signal; }

/// SIGINT and SIGTERM stop the run at the next Newton iteration, which then writes its
/// summary.json with status "interrupted"; a second signal ends the program at once.
void install_stop_handlers() {
  struct sigaction action {};
  action.sa_handler = request_stop;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

/// Progress on stderr. On a terminal, a one-line bar redrawn at every step and, during long
/// steps, at most ten times a second; otherwise (a log file, CI) a line at least every
/// kLogPeriod while Newton works, so that a slow or stuck run is seen.
class Progress {
 public:
  explicit Progress(bool terminal) : m_terminal(terminal), m_last(Clock::now()) {}

  void on_step(const fascia::StepReport& sr, int total, bool is_static) {
    m_fraction = is_static ? sr.load_factor : (total > 0 ? static_cast<double>(sr.step) / total : 1.0);
    if (!m_terminal) return;
    draw(sr.step, total, sr.newton_iterations, sr.wall_ms);
    if (m_fraction >= 1.0) std::fprintf(stderr, "\n");
    std::fflush(stderr);
    m_last = Clock::now();
  }

  void on_newton(const fascia::NewtonProgress& p) {
    if (g_stop_signal != 0)
      throw fascia::SolveInterrupted(std::string("interrupted by ") + (g_stop_signal == SIGTERM ? "SIGTERM" : "SIGINT"));
    const auto now = Clock::now();
    const double since = std::chrono::duration<double>(now - m_last).count();
    if (since < (m_terminal ? 0.1 : kLogPeriod)) return;
    m_last = now;
    const double elapsed = std::chrono::duration<double>(now - m_started).count();
    if (m_terminal) {
      std::fprintf(stderr, "\r[%s] step %d, Newton iteration %d, residual %.3g   ", bar().c_str(), p.step, p.iteration,
                   p.residual);
    } else {
      std::fprintf(stderr, "progress: %.0f s, step %d (%s %.6g), Newton iteration %d, residual %.3g\n", elapsed, p.step,
                   p.time > 0.0 ? "t =" : "load factor", p.time > 0.0 ? p.time : p.load_factor, p.iteration,
                   p.residual);
    }
    std::fflush(stderr);
  }

  /// Ends the bar's line if a run stopped mid-way (divergence, interruption).
  void finish() const {
    if (m_terminal && m_fraction < 1.0) std::fprintf(stderr, "\n");
  }

 private:
  using Clock = std::chrono::steady_clock;
  static constexpr int kWidth = 30;
  static constexpr double kLogPeriod = 5.0;  // s

  /// The bar's '#' and '.' for the fraction done, clamped to [0, 1] (a static solve that halves
  /// its load increments takes more steps than load_steps).
  std::string bar() const {
    const int filled = std::clamp(static_cast<int>(kWidth * m_fraction), 0, kWidth);
    return std::string(static_cast<std::size_t>(filled), '#') + std::string(static_cast<std::size_t>(kWidth - filled), '.');
  }

  void draw(int step, int total, int iterations, double ms) const {
    std::fprintf(stderr, "\r[%s] step %d/%d, %d Newton iterations, %.1f ms   ", bar().c_str(), step,
                 std::max(total, step), iterations, ms);
  }

  bool m_terminal;
  Clock::time_point m_last;
  Clock::time_point m_started = Clock::now();
  double m_fraction = 0.0;
};

void print_model(const fascia::Model& model) {
  std::cout << "scene: " << model.scene_file << "\n";
  std::cout << "gravity: [" << model.gravity.transpose() << "] m/s^2\n";
  for (const fascia::Body& b : model.bodies) {
    const double volume = fascia::volume_of(b);
    const int index = static_cast<int>(&b - model.bodies.data());
    std::cout << "body " << b.name << ": " << fascia::primitive_name(b.geometry) << ", " << b.frame_count
              << " frames, " << b.points.size() << " integration points, ";
    if (b.fem) std::cout << b.fem->mesh.element_count() << " elements (" << fascia::formulation_name(b.fem->formulation) << "), ";
    std::cout << model.reported_dof_count(index) << " DOF, "
              << b.shape_function << " shape functions, " << b.law->name() << ", volume " << volume
              << " m^3, density " << b.density << " kg/m^3, mass " << volume * b.density << " kg\n";
  }
  for (const fascia::Constraint& c : model.constraints)
    std::cout << "constraint on " << model.bodies[c.body].name << ": " << c.frames.size() << " frames\n";
  std::cout << "loads: " << model.point_forces.size() << " point forces, " << model.frame_forces.size()
            << " frame forces\n";
  for (const fascia::Probe& p : model.probes) std::cout << "probe " << p.name << "\n";
  const auto& s = model.solver;
  if (s.kind == fascia::SolverKind::Static)
    std::cout << "solver: static, " << s.load_steps << " load steps, tolerance " << s.tolerance << ", "
              << fascia::to_string(s.linear_solver) << "\n";
  else
    std::cout << "solver: implicit Euler, dt " << s.dt << " s, " << s.steps << " steps, tolerance " << s.tolerance
              << ", " << fascia::to_string(s.linear_solver) << "\n";
}

/// True if the model has a body of frames (a frame body or a tissue), whose gauge modes can turn
/// unstable; FEM and shell bodies have none.
bool has_frame_bodies(const fascia::Model& model) {
  return std::any_of(model.bodies.begin(), model.bodies.end(),
                     [](const fascia::Body& b) { return !b.fem && !b.shell; });
}

/// The warning for a converged equilibrium whose tangent has `negative` negative eigenvalues.
void warn_saddle(const fascia::Model& model, int negative) {
  std::fprintf(stderr, "warning: the last equilibrium has %d directions of negative stiffness (a saddle point, not a minimum)",
               negative);
  if (has_frame_bodies(model))
    std::fprintf(stderr,
                 ": with frame and tissue bodies these are usually gauge modes turned unstable by prestress. To get "
                 "a minimum, raise `gauge_stabilization` on those bodies (default 1e-7; 1e-5 makes figure 11's a "
                 "minimum, its sag within 0.3 %%) and run again (docs/architecture.md, \"Gauge modes\")\n");
  else
    std::fprintf(stderr,
                 ": the FEM and shell bodies have no gauge modes, so the state is unstable (a buckled or "
                 "compressed structure that a perturbation would move elsewhere). Check it with smaller "
                 "load steps (`load_steps`) or in dynamics (`kind: implicit_euler`)\n");
}

int run(const std::string& scene, const std::string& out_dir, bool no_vtk) {
  // The output folder is checked (and an earlier run's files removed) before anything is
  // built or solved: an unusable folder fails in a moment, not after the solve.
  if (!out_dir.empty()) fascia::prepare_output_folder(out_dir);
  const fascia::Model model = fascia::build_model(fascia::load_scene(scene));
  const bool is_static = model.solver.kind == fascia::SolverKind::Static;
  Progress progress(isatty(STDERR_FILENO) != 0);
  fascia::RunOptions options;
  options.output_dir = out_dir;
  options.write_vtk = !no_vtk;
  options.on_step = [&](const fascia::StepReport& sr, int total) { progress.on_step(sr, total, is_static); };
  options.on_newton = [&](const fascia::NewtonProgress& p) { progress.on_newton(p); };
  install_stop_handlers();
  const fascia::RunResult result = fascia::run_simulation(model, options);
  progress.finish();
  const auto& r = result.report;
  std::fprintf(stderr, "%s: %d steps in %.3f s (%.1f steps/s), %d Newton iterations%s\n",
               r.converged ? "done" : "stopped", r.steps, result.wall_s,
               result.wall_s > 0 ? r.steps / result.wall_s : 0.0, r.newton_iterations,
               out_dir.empty() ? "" : (", results in " + out_dir).c_str());
  if (r.converged && !r.step_reports.empty() && r.step_reports.back().negative_pivots > 0)
    warn_saddle(model, r.step_reports.back().negative_pivots);
  if (result.status == fascia::RunStatus::Interrupted) {
    std::fprintf(stderr, "error: %s; summary.json says \"interrupted\" and keeps the last completed step\n",
                 r.message.c_str());
    return kExitInterrupted;
  }
  if (!r.converged) {
    std::fprintf(stderr, "error: simulation diverged: %s\n", r.message.c_str());
    return kExitDiverged;
  }
  return 0;
}

struct ViewOptions {
  int port = 8080;
  std::string host = "127.0.0.1";
  bool allow_remote = false;
};

/// `fascia view`: the Python module's viewer (python/fascia/viewer.py) of this build, which
/// checks the scene, serves the page and runs the simulation; this process becomes it.
int view(const std::string& scene, const ViewOptions& o) {
#ifdef FASCIA_PYTHON_EXECUTABLE
  const char* inherited = std::getenv("PYTHONPATH");
  const std::string path = std::string(FASCIA_PYTHON_PATH) + (inherited && *inherited ? std::string(":") + inherited : "");
  setenv("PYTHONPATH", path.c_str(), 1);
  std::vector<std::string> args = {FASCIA_PYTHON_EXECUTABLE, "-m", "fascia.viewer", scene, "--port",
                                   std::to_string(o.port), "--host", o.host};
  if (o.allow_remote) args.push_back("--allow-remote");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  execv(FASCIA_PYTHON_EXECUTABLE, argv.data());
  std::fprintf(stderr, "error: cannot start %s for the viewer: %s\n", FASCIA_PYTHON_EXECUTABLE, std::strerror(errno));
  return kExitBadInput;
#else
  (void)scene;
  (void)o;
  std::fprintf(stderr, "error: this fascia was built without the Python module, which runs the viewer "
                       "(Debian: pybind11-dev python3-dev; then configure again)\n");
  return kExitBadInput;
#endif
}

/// `fascia validate`: exit 0 when every case passes, 1 when one fails its tolerance or throws.
int validate(fascia::validate::ValidateOptions options, int argc, char** argv) {
  for (int i = 0; i < argc; ++i) options.command_line += (i ? " " : "") + std::string(argv[i]);
  options.log = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };
  const fascia::validate::ValidationSummary summary = fascia::validate::run_validation(options);
  std::fprintf(stderr, "%d passed, %d failed in %.1f s; report: %s\n", summary.passed, summary.failed,
               summary.wall_s, summary.report_path.c_str());
  return fascia::validate::exit_status(summary);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Fascia: frame-based meshless simulation of soft and connective tissue"};
  app.require_subcommand(1);
  std::string scene, out_dir = "out";
  bool no_vtk = false;
  CLI::App* run_cmd = app.add_subcommand("run", "simulate a scene and write ParaView output and summary.json");
  run_cmd->add_option("scene", scene, "scene file (YAML)")->required();
  run_cmd->add_option("-o,--output", out_dir, "output folder")->capture_default_str();
  run_cmd->add_flag("--no-vtk", no_vtk, "write summary.json only");
  CLI::App* check_cmd = app.add_subcommand("check", "validate a scene and print what it resolves to");
  check_cmd->add_option("scene", scene, "scene file (YAML)")->required();
  fascia::validate::ValidateOptions validation;
  validation.source_dir = FASCIA_SOURCE_DIR;
  std::string only;
  CLI::App* validate_cmd = app.add_subcommand("validate", "run the validation cases and write a report");
  validate_cmd->add_flag("--quick", validation.quick, "the CI subset, on coarse meshes");
  validate_cmd->add_option("-o,--output", validation.output_dir, "folder of results.json and the plots")
      ->capture_default_str();
  validate_cmd->add_option("--report", validation.report_path, "report path (default: OUTPUT/report.md)");
  validate_cmd->add_option("--only", only, "comma-separated case names");
  validate_cmd->add_option("--source", validation.source_dir, "repository root (examples/, scripts/)")
      ->capture_default_str();
  validate_cmd->add_option("--python", validation.python, "Python with matplotlib, for the plots")
      ->capture_default_str();
  ViewOptions view_options;
  CLI::App* view_cmd = app.add_subcommand("view", "run a scene live, shown on a page in the browser, where a drag grabs an organ");
  view_cmd->add_option("scene", scene, "scene file (YAML)")->required();
  view_cmd->add_option("--port", view_options.port, "port (0: any free one)")->capture_default_str()->check(CLI::Range(0, 65535));
  view_cmd->add_option("--host", view_options.host, "address to listen on")->capture_default_str();
  view_cmd->add_flag("--allow-remote", view_options.allow_remote, "allow a --host other than loopback");
  bool no_plots = false;
  validate_cmd->add_flag("--no-plots", no_plots, "do not run the plot script");
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // Every bad command line is bad input (exit 2), whatever CLI11's own code for it.
    app.exit(e);
    return kExitBadInput;
  }
  try {
    if (run_cmd->parsed()) return run(scene, out_dir, no_vtk);
    if (view_cmd->parsed()) return view(scene, view_options);
    if (validate_cmd->parsed()) {
      validation.plots = !no_plots;
      std::stringstream names(only);
      for (std::string name; std::getline(names, name, ',');)
        if (!name.empty()) validation.only.push_back(name);
      return validate(validation, argc, argv);
    }
    print_model(fascia::build_model(fascia::load_scene(scene)));
    std::cout << "ok\n";
    return 0;
  } catch (const fascia::SceneError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitBadInput;
  }
}
