#pragma once
/// @file
/// Running a model: the integrator the scene asks for, ParaView output at every output step
/// (a .pvd kept valid at all times, so a run that stops early keeps what it wrote), probes,
/// reactions, energies and timings, and `summary.json`.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "fascia/model/model.hpp"
#include "fascia/model/state.hpp"
#include "fascia/potentials/potential_list.hpp"
#include "fascia/sim/output_folder.hpp"
#include "fascia/solve/constraints.hpp"
#include "fascia/solve/solve_report.hpp"

namespace fascia {

struct ProbeResult {
  std::string name;
  Vec3 position = Vec3::Zero();
  Vec3 displacement = Vec3::Zero();
  std::optional<Vec3> rotation_vector;  ///< frame probes: rotation from rest
};

/// The probes and reactions after one completed step (and at the start, step 0): summary.json's
/// histories, e.g. a torque-angle curve from one run.
struct StepSample {
  int step = 0;
  double at = 0.0;  ///< static: load factor; dynamic: time (s)
  std::vector<ProbeResult> probes;
  std::vector<Reaction> reactions;  ///< empty when the solver had no support force for the step
};

struct RunResult {
  RunStatus status = RunStatus::Running;
  SolveReport report;
  std::vector<StepSample> history;
  State state;
  std::vector<ProbeResult> probes;
  std::vector<Reaction> reactions;
  /// The final state's energies. `energy_load_factor`: the load factor of that state (static: the
  /// last one reached; dynamic: 1). `potential_energies`: every term of the total potential that
  /// Newton minimises (solve/mechanical_system.hpp), which add up to `total_potential_energy`;
  /// `elastic_energy` is the sum of the internal ones, `external_energy` that of the loads.
  double energy_load_factor = 1.0;
  std::vector<PotentialEnergy> potential_energies;
  double total_potential_energy = 0.0;
  double elastic_energy = 0.0;
  double external_energy = 0.0;
  double kinetic_energy = 0.0;
  double gravity_energy = 0.0;
  double wall_s = 0.0;
  double step_ms_median = 0.0;
};

struct RunOptions {
  std::string output_dir;  ///< empty: write nothing
  bool write_vtk = true;
  /// Called after each step with (step report, total steps expected), e.g. for a progress bar.
  std::function<void(const StepReport&, int)> on_step;
  /// Called at every residual evaluation of Newton, e.g. for a progress line during long steps;
  /// it may throw SolveInterrupted to stop the run (summary.json then says "interrupted").
  NewtonMonitor on_newton;
};

/// Runs the model from its rest state. Never throws for a diverging or interrupted simulation:
/// the status and the report say why it stopped, and everything written so far stays valid.
/// With an output folder, it is prepared first (prepare_output_folder: an earlier run's files
/// removed, OutputFolderError if it cannot be written) and summary.json says "running" until
/// the run ends.
RunResult run_simulation(const Model& model, const RunOptions& options = {});

std::vector<ProbeResult> evaluate_probes(const Model& model, const State& state);

/// Writes `summary.json` (see docs/scene-format.md, "Outputs").
void write_summary(const std::string& path, const Model& model, const RunResult& result);
/// The text of summary.json.
std::string summary_text(const Model& model, const RunResult& result);

/// The probes and reactions of `state` after step `step` (at load factor or time `at`); the
/// reactions from the supports' generalised force, when there is one of the model's size.
StepSample sample_step(const Model& model, const State& state, int step, double at, const VecX* support);

/// The energies of result.state, term by term from the same list of potentials as the solvers'
/// MechanicalSystem (the reference path: the threaded kernel lumps several bodies).
void fill_energies(const Model& model, RunResult& result);

/// The rest of a result once its status, report, history, state and wall time are set: the
/// median step time, the probes, the reactions and the energies of its state.
void complete_result(const Model& model, RunResult& result);

}  // namespace fascia
