// fascia: the command-line front end. Subcommands:
//   fascia run SCENE [-o DIR] [--no-vtk]   simulate, write ParaView output and summary.json
//   fascia check SCENE                     validate a scene and print what it resolves to
//   fascia validate [--quick] [-o DIR]     run the validation cases, write DIR/report.md
// Logs go to stderr, results to files; exit code 0 on success, 1 on divergence, 2 on bad input.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>

#include "fascia/geometry/primitive.hpp"
#include "fascia/scene/scene_loader.hpp"
#include "fascia/sim/build_model.hpp"
#include "fascia/sim/simulation.hpp"
#include "fascia/validate/validate.hpp"

namespace {

constexpr int kExitDiverged = 1;
constexpr int kExitBadInput = 2;

/// A one-line progress bar on stderr, drawn only when stderr is a terminal.
void draw_progress(const fascia::StepReport& sr, int total) {
  constexpr int kWidth = 30;
  const int filled = total > 0 ? kWidth * sr.step / total : kWidth;
  std::fprintf(stderr, "\r[%s%s] step %d/%d, %d Newton iterations, %.1f ms", std::string(filled, '#').c_str(),
               std::string(kWidth - filled, '.').c_str(), sr.step, total, sr.newton_iterations, sr.wall_ms);
  if (sr.step >= total) std::fprintf(stderr, "\n");
  std::fflush(stderr);
}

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
  if (s.kind == fascia::SolverSpec::Kind::Static)
    std::cout << "solver: static, " << s.load_steps << " load steps, tolerance " << s.tolerance << ", "
              << s.linear_solver << "\n";
  else
    std::cout << "solver: implicit Euler, dt " << s.dt << " s, " << s.steps << " steps, tolerance " << s.tolerance
              << ", " << s.linear_solver << "\n";
}

int run(const std::string& scene, const std::string& out_dir, bool no_vtk) {
  const fascia::Model model = fascia::build_model(fascia::load_scene(scene));
  fascia::RunOptions options;
  options.output_dir = out_dir;
  options.write_vtk = !no_vtk;
  if (isatty(STDERR_FILENO)) options.on_step = draw_progress;
  const fascia::RunResult result = fascia::run_simulation(model, options);
  const auto& r = result.report;
  std::fprintf(stderr, "%s: %d steps in %.3f s (%.1f steps/s), %d Newton iterations%s\n",
               r.converged ? "done" : "stopped", r.steps, result.wall_s,
               result.wall_s > 0 ? r.steps / result.wall_s : 0.0, r.newton_iterations,
               out_dir.empty() ? "" : (", results in " + out_dir).c_str());
  if (r.converged && !r.step_reports.empty() && r.step_reports.back().negative_pivots > 0)
    std::fprintf(stderr,
                 "warning: the last equilibrium has %d directions of negative stiffness (a saddle point, "
                 "not a minimum): with frame grids these are usually gauge modes turned unstable by "
                 "prestress; a larger gauge_stabilization removes them (docs/architecture.md)\n",
                 r.step_reports.back().negative_pivots);
  if (!r.converged) {
    std::fprintf(stderr, "error: simulation diverged: %s\n", r.message.c_str());
    return kExitDiverged;
  }
  return 0;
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
  bool no_plots = false;
  validate_cmd->add_flag("--no-plots", no_plots, "do not run the plot script");
  CLI11_PARSE(app, argc, argv);
  try {
    if (run_cmd->parsed()) return run(scene, out_dir, no_vtk);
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
