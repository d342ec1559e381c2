#include "fascia/sim/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>

#include "fascia/forces/external_loads.hpp"
#include "fascia/forces/frame_elasticity.hpp"
#include "fascia/forces/mass.hpp"
#include "fascia/io/vtk_writer.hpp"
#include "fascia/math/rotation.hpp"
#include "fascia/shell/shell_body.hpp"
#include "fascia/sim/body_output.hpp"
#include "fascia/solve/implicit_euler.hpp"
#include "fascia/solve/mechanical_system.hpp"
#include "fascia/solve/static_solver.hpp"

namespace fascia {

namespace {

/// Writes the VTK files of one output step and keeps the .pvd collection up to date.
class VtkSeries {
 public:
  VtkSeries(const Model& model, std::string dir) : m_model(model), m_dir(std::move(dir)) {
    std::filesystem::create_directories(m_dir);
  }

  void write(const State& state, double time, int index) {
    FrameRotations r;
    r.update(m_model, state);
    for (std::size_t b = 0; b < m_model.bodies.size(); ++b) {
      const std::string& name = m_model.bodies[b].name;
      add(name + "_surface", index, time, surface_output(m_model, static_cast<int>(b), state, r));
      add(name + "_frames", index, time, frames_output(m_model, static_cast<int>(b), state, r));
      add(name + "_points", index, time, points_output(m_model, static_cast<int>(b), state, r));
    }
    write_pvd(m_dir + "/scene.pvd", m_entries);
  }

 private:
  void add(const std::string& block, int index, double time, const VtuData& data) {
    std::ostringstream file;
    file << block << "_" << std::setw(5) << std::setfill('0') << index << ".vtu";
    write_vtu(m_dir + "/" + file.str(), data);
    int part = 0;
    auto it = std::find(m_parts.begin(), m_parts.end(), block);
    if (it == m_parts.end()) {
      part = static_cast<int>(m_parts.size());
      m_parts.push_back(block);
    } else {
      part = static_cast<int>(it - m_parts.begin());
    }
    m_entries.push_back({time, part, block, file.str()});
  }

  const Model& m_model;
  std::string m_dir;
  std::vector<std::string> m_parts;
  std::vector<PvdEntry> m_entries;
};

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/// summary.json's "energy": the totals, and each potential's term.
nlohmann::json energy_json(const Model& model, const RunResult& result) {
  nlohmann::json terms = nlohmann::json::array();
  for (const PotentialEnergy& e : result.potential_energies) {
    nlohmann::json body = nullptr;
    if (e.body >= 0) body = model.bodies[static_cast<std::size_t>(e.body)].name;
    terms.push_back({{"potential", e.name}, {"body", body}, {"energy", e.energy}});
  }
  return {{"elastic", result.elastic_energy},
          {"external", result.external_energy},
          {"total_potential", result.total_potential_energy},
          {"load_factor", result.energy_load_factor},
          {"kinetic", result.kinetic_energy},
          {"gravity", result.gravity_energy},
          {"terms", terms}};
}

nlohmann::json vec(const Vec3& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }

/// The frames of other bodies that body b's points use (a tissue's shared frames), counted per
/// owning body: {"liver": 28, "diaphragm": 12}; empty for bodies that share nothing.
nlohmann::json shared_frames_json(const Model& model, int b) {
  const Body& body = model.bodies[static_cast<std::size_t>(b)];
  std::vector<int> frames(body.points.frame.begin(), body.points.frame.end());
  std::sort(frames.begin(), frames.end());
  frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
  nlohmann::json out = nlohmann::json::object();
  for (int f : frames) {
    const int owner = model.frame_body[static_cast<std::size_t>(f)];
    if (owner == b) continue;
    const std::string& name = model.bodies[static_cast<std::size_t>(owner)].name;
    out[name] = out.value(name, 0) + 1;
  }
  return out;
}

/// The organs a tissue is tied to by its penalty coupling (builders/tissue_interface.hpp), per organ:
/// {"liver": {"points": 96, "area": 0.0021, "stiffness": 4.5e9}}; empty for other bodies.
nlohmann::json interface_json(const Model& model, int b) {
  nlohmann::json out = nlohmann::json::object();
  for (const TissueInterface& in : model.interfaces) {
    if (in.tissue != b) continue;
    for (int q = 0; q < in.size(); ++q) {
      const std::size_t k = static_cast<std::size_t>(q);
      nlohmann::json& organ = out[model.bodies[static_cast<std::size_t>(in.organ[k])].name];
      if (organ.is_null()) organ = nlohmann::json::object();
      organ["points"] = organ.value("points", 0) + 1;
      organ["area"] = organ.value("area", 0.0) + in.area[k];
      organ["stiffness"] = in.stiffness[k];
    }
  }
  return out;
}

/// The body's entry of summary.json: counts of frames, points, DOF, elements or triangles.
nlohmann::json body_json(const Model& model, int k) {
  const Body& b = model.bodies[static_cast<std::size_t>(k)];
  nlohmann::json j = {{"frames", b.frame_count}, {"integration_points", b.points.size()},
                      {"dofs", model.reported_dof_count(k)}};
  if (b.fem) {
    j["model"] = b.fem->kind() == ElementKind::Tet4 ? "fem_tet" : "fem_hex";
    j["formulation"] = formulation_name(b.fem->formulation);
    j["elements"] = b.fem->mesh.element_count();
    j["nodes"] = b.fem->mesh.node_count();
  }
  if (b.shell) {
    j["model"] = "shell";
    j["triangles"] = b.shell->mesh.triangles.size();
    j["nodes"] = b.shell->node_frame.size();
  }
  if (nlohmann::json shared = shared_frames_json(model, k); !shared.empty()) j["shared_frames"] = shared;
  if (nlohmann::json tied = interface_json(model, k); !tied.empty()) j["interface"] = tied;
  return j;
}

/// One probe's values over the steps: {"load_factor" or "time": [...], "displacement": [[x,y,z], ...],
/// "position": [...], and "rotation_vector" for frame probes}.
nlohmann::json probe_history_json(const std::vector<StepSample>& history, std::size_t probe, const char* at_key) {
  nlohmann::json h = {{"step", nlohmann::json::array()}, {at_key, nlohmann::json::array()},
                      {"position", nlohmann::json::array()}, {"displacement", nlohmann::json::array()}};
  for (const StepSample& s : history) {
    if (probe >= s.probes.size()) continue;
    const ProbeResult& p = s.probes[probe];
    h["step"].push_back(s.step);
    h[at_key].push_back(s.at);
    h["position"].push_back(vec(p.position));
    h["displacement"].push_back(vec(p.displacement));
    if (p.rotation_vector) h["rotation_vector"].push_back(vec(*p.rotation_vector));
  }
  return h;
}

/// One constraint's reaction over the steps that have one (the rest state has none).
nlohmann::json reaction_history_json(const std::vector<StepSample>& history, std::size_t c, const char* at_key) {
  nlohmann::json h = {{"step", nlohmann::json::array()}, {at_key, nlohmann::json::array()},
                      {"reaction_force", nlohmann::json::array()}, {"reaction_torque", nlohmann::json::array()}};
  for (const StepSample& s : history) {
    if (c >= s.reactions.size()) continue;
    h["step"].push_back(s.step);
    h[at_key].push_back(s.at);
    h["reaction_force"].push_back(vec(s.reactions[c].force));
    h["reaction_torque"].push_back(vec(s.reactions[c].torque));
  }
  return h;
}

}  // namespace

std::vector<ProbeResult> evaluate_probes(const Model& model, const State& state) {
  FrameRotations r;
  r.update(model, state);
  std::vector<ProbeResult> out;
  for (const Probe& p : model.probes) {
    ProbeResult pr;
    pr.name = p.name;
    if (p.kind == ProbeKind::Point) {
      pr.position = skinned_position(p.point, 0, state, r);
      pr.displacement = skinned_displacement(p.point, 0, r);
    } else {
      pr.position = frame_position(model, state, p.frame);
      pr.displacement = state.displacement[p.frame];
      pr.rotation_vector = rotation_vector_from_quat(state.orientation[p.frame] * model.rest_orientation[p.frame].conjugate());
    }
    out.push_back(pr);
  }
  return out;
}

void fill_energies(const Model& model, RunResult& result) {
  MechanicalSystem system(model, false);
  system.set_state(result.state);
  const bool is_static = model.solver.kind == SolverKind::Static;
  result.energy_load_factor = is_static && !result.history.empty() ? result.history.back().at : 1.0;
  result.potential_energies = system.energies(result.energy_load_factor);
  result.elastic_energy = result.external_energy = result.total_potential_energy = 0.0;
  for (const PotentialEnergy& e : result.potential_energies) {
    (e.part == EnergyPart::Internal ? result.elastic_energy : result.external_energy) += e.energy;
    result.total_potential_energy += e.energy;
  }
  result.gravity_energy = gravity_energy(model, result.state, system.rotations());
  result.kinetic_energy = kinetic_energy(model, result.state, system.rotations(), system.pattern());
}

void complete_result(const Model& model, RunResult& result) {
  std::vector<double> times;
  for (const StepReport& sr : result.report.step_reports) times.push_back(sr.wall_ms);
  result.step_ms_median = median(times);
  result.probes = evaluate_probes(model, result.state);
  result.reactions.clear();
  if (result.report.support_force.size() == model.dof_count())
    result.reactions = constraint_reactions(model, result.state, result.report.support_force);
  fill_energies(model, result);
}

StepSample sample_step(const Model& model, const State& state, int step, double at, const VecX* support) {
  StepSample sample;
  sample.step = step;
  sample.at = at;
  sample.probes = evaluate_probes(model, state);
  if (support && support->size() == model.dof_count()) sample.reactions = constraint_reactions(model, state, *support);
  return sample;
}

namespace {

void write_running_summary(const std::string& dir, const Model& model) {
  nlohmann::json j = {{"status", run_status_name(RunStatus::Running)}, {"scene", model.scene_file}};
  write_file_atomically(dir + "/summary.json", j.dump(2) + "\n");
}

}  // namespace

RunResult run_simulation(const Model& model, const RunOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  RunResult result;
  result.state = make_rest_state(model);
  const bool has_output = !options.output_dir.empty();
  if (has_output) {
    prepare_output_folder(options.output_dir);
    write_running_summary(options.output_dir, model);
  }
  std::optional<VtkSeries> series;
  const bool write = has_output && options.write_vtk;
  if (write) {
    series.emplace(model, options.output_dir);
    series->write(result.state, 0.0, 0);
  }
  const bool is_static = model.solver.kind == SolverKind::Static;
  const int total = is_static ? model.solver.load_steps : model.solver.steps;
  result.history.push_back(sample_step(model, result.state, 0, 0.0, nullptr));
  int written = 0;
  std::function<const VecX*()> support_of_last_step;
  const StepObserver observer = [&](const State& s, const StepReport& sr) {
    const bool last = is_static ? sr.load_factor >= 1.0 : sr.step == total;
    if (write && (sr.step % model.solver.output_every == 0 || last))
      series->write(s, is_static ? sr.load_factor : s.time, ++written);
    result.history.push_back(sample_step(model, s, sr.step, is_static ? sr.load_factor : s.time, support_of_last_step()));
    if (options.on_step) options.on_step(sr, total);
  };
  try {
    if (is_static) {
      StaticSolver solver(model);
      solver.set_monitor(options.on_newton);
      support_of_last_step = [&solver] { return &solver.support_force(); };
      result.report = solver.solve(result.state, observer);
    } else {
      ImplicitEuler solver(model);
      solver.set_monitor(options.on_newton);
      support_of_last_step = [&solver] { return &solver.support_force(); };
      result.report = solver.run(result.state, observer);
    }
    result.status = result.report.converged ? RunStatus::Converged : RunStatus::Diverged;
  } catch (const SolveInterrupted& e) {
    result.status = RunStatus::Interrupted;
    result.report.converged = false;
    result.report.message = e.what();
    result.report.steps = result.history.back().step;
  }
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  complete_result(model, result);
  if (has_output) write_summary(options.output_dir + "/summary.json", model, result);
  return result;
}

void write_summary(const std::string& path, const Model& model, const RunResult& result) {
  write_file_atomically(path, summary_text(model, result));
}

std::string summary_text(const Model& model, const RunResult& result) {
  nlohmann::json j;
  for (std::size_t k = 0; k < model.bodies.size(); ++k)
    j["bodies"][model.bodies[k].name] = body_json(model, static_cast<int>(k));
  j["dofs"] = model.reported_dof_count();
  j["status"] = run_status_name(result.status);
  const char* at_key = model.solver.kind == SolverKind::Static ? "load_factor" : "time";
  j["probes"] = nlohmann::json::object();
  for (std::size_t k = 0; k < result.probes.size(); ++k) {
    const ProbeResult& p = result.probes[k];
    nlohmann::json pj = {{"position", vec(p.position)}, {"displacement", vec(p.displacement)}};
    if (p.rotation_vector) pj["rotation_vector"] = vec(*p.rotation_vector);
    pj["history"] = probe_history_json(result.history, k, at_key);
    j["probes"][p.name] = pj;
  }
  j["constraints"] = nlohmann::json::array();
  for (std::size_t c = 0; c < model.constraints.size(); ++c) {
    nlohmann::json cj = {{"body", model.bodies[model.constraints[c].body].name},
                         {"frames", model.constraints[c].frames.size()}};
    // How many frames hold each rotation because the constrained translations imply it.
    if (!model.constraints[c].held_rotations.empty()) {
      std::array<int, 3> count = {0, 0, 0};
      for (const std::array<bool, 3>& h : model.constraints[c].held_rotations)
        for (std::size_t d = 0; d < 3; ++d) count[d] += h[d] ? 1 : 0;
      cj["implied_rotations"] = {{"rx", count[0]}, {"ry", count[1]}, {"rz", count[2]}};
    }
    if (c < result.reactions.size()) {
      cj["reaction_force"] = vec(result.reactions[c].force);
      cj["reaction_torque"] = vec(result.reactions[c].torque);
    }
    cj["history"] = reaction_history_json(result.history, c, at_key);
    j["constraints"].push_back(cj);
  }
  const SolveReport& r = result.report;
  j["solver"] = {{"kind", to_string(model.solver.kind)},
                 {"converged", r.converged},
                 {"steps", r.steps},
                 {"newton_iterations", r.newton_iterations},
                 {"residuals", r.residuals}};
  if (!r.message.empty()) j["solver"]["message"] = r.message;
  int tiny = 0;
  double worst = 0.0;
  for (const StepReport& s : r.step_reports) {
    tiny = std::max(tiny, s.tiny_pivots);
    worst = std::max(worst, s.worst_linear_residual);
  }
  j["solver"]["linear_solver"] = to_string(model.solver.linear_solver);
  j["solver"]["worst_linear_residual"] = worst;
  j["solver"]["gauge_pivots"] = tiny;
  j["solver"]["predicted_steps"] = std::count_if(r.step_reports.begin(), r.step_reports.end(),
                                                 [](const StepReport& s) { return s.tangent_predictor; });
  j["solver"]["negative_pivots_last_step"] = r.step_reports.empty() ? 0 : r.step_reports.back().negative_pivots;
  int fallbacks = 0;
  for (const StepReport& s : r.step_reports) fallbacks += s.material_fallbacks;
  j["solver"]["material_fallbacks"] = fallbacks;
  if (model.solver.kind == SolverKind::ImplicitEuler) {
    int factorizations = 0, linear_iterations = 0;
    for (const StepReport& s : r.step_reports) {
      factorizations += s.factorizations;
      linear_iterations += s.linear_iterations;
    }
    j["solver"]["mode"] = to_string(model.solver.mode);
    j["solver"]["factorizations"] = factorizations;
    j["solver"]["linear_iterations"] = linear_iterations;
  }
  j["energy"] = energy_json(model, result);
  double step_ms_total = 0.0, force_ms = 0.0, assembly_ms = 0.0, solve_ms = 0.0;
  for (const StepReport& s : r.step_reports) {
    step_ms_total += s.wall_ms;
    force_ms += s.force_ms;
    assembly_ms += s.assembly_ms;
    solve_ms += s.solve_ms;
  }
  const double steps = std::max<double>(1.0, static_cast<double>(r.step_reports.size()));
  // step_ms_*: the solver's time per (time or load) step; wall_s also counts output and setup.
  j["timing"] = {{"wall_s", result.wall_s},
                 {"step_ms_median", result.step_ms_median},
                 {"step_ms_mean", r.step_reports.empty() ? 0.0 : step_ms_total / static_cast<double>(r.step_reports.size())},
                 {"steps_s", step_ms_total / 1000.0}};
  if (model.solver.kind == SolverKind::ImplicitEuler) {
    // The split of a time step (StepReport): forces (with the stiffness of the first Newton
    // iteration), the systems' fill, the linear solves; the rest is the state's update and checks.
    j["timing"]["force_ms_mean"] = force_ms / steps;
    j["timing"]["assembly_ms_mean"] = assembly_ms / steps;
    j["timing"]["solve_ms_mean"] = solve_ms / steps;
  }
  // nlohmann writes NaN as null: a NaN never passes silently as a number.
  return j.dump(2) + "\n";
}

}  // namespace fascia
