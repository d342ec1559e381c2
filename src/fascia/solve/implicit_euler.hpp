#pragma once
/// @file
/// Implicit (backward) Euler with Newton iterations (SPEC section 5, eq. 19 onward).
///
/// Unknown: the end-of-step velocity \f$v\f$, with \f$q = q_n \oplus h v\f$. Residual
/// \f$r(v) = M (v - v_n) + h D v + h \nabla\Pi(q)\f$, with \f$D = \alpha M + \beta K(\tilde q)\f$ and \f$M\f$ the
/// mass at \f$q_n\f$. The damping stiffness is frozen over the step at the predictor
/// \f$\tilde q = q_n \oplus h v_0\f$ (the first trial, \f$v_0\f$ the start velocity with the prescribed
/// ones), so that \f$D v\f$ is linear in \f$v\f$: taken at every trial it adds a term
/// \f$h\beta\,\partial_q K[v]\f$ that the tangent lacked, and Newton cycled on a rod turned fast.
/// Newton solves \f$((1 + h\alpha) M + h^2 K(q) + h\beta K(\tilde q))\,\Delta v = -r\f$ (at the first
/// trial \f$((1 + h\alpha) M + (h\beta + h^2) K)\,\Delta v = -r\f$), until
/// \f$\|r\|_g \le \mathrm{tol} \cdot \max(\|r_0\|_g, h\|f_{ext}\|_g)\f$. With max_iterations = 1 it is
/// the classic linearised implicit Euler step: one solve, the update taken without evaluating the
/// residual again. Prescribed DOF follow their ramped targets.
///
/// Modified Newton (`refactor_every` k >= 1): the system matrix built (and factorised) at the
/// first iteration of every k-th step is reused by every iteration until the next one, so that
/// most iterations cost one residual and one back-substitution. The iterations converge
/// linearly instead of quadratically, to the same tolerance, hence to the same step; a fresh
/// matrix is built whenever the residual stops decreasing.

#include <memory>

#include "fascia/solve/linear_solver.hpp"
#include "fascia/solve/mechanical_system.hpp"
#include "fascia/solve/solve_report.hpp"

namespace fascia {

class ImplicitEuler {
 public:
  /// `threaded_kernels`: see MechanicalSystem.
  explicit ImplicitEuler(const Model& model, bool threaded_kernels = true);
  /// Advances `state` by one step of dt; throws SimulationDiverged if Newton fails or a NaN
  /// appears (the state is then left at the start of the step).
  StepReport step(State& state);
  /// The same, with the report kept inside the integrator (valid until the next step): after the
  /// first step, a step on the CG paths allocates nothing.
  const StepReport& step_in_place(State& state);
  /// Runs the model's `steps` steps, calling the observer after each one. A divergence ends the
  /// run: the report says where and `state` is the last good state.
  SolveReport run(State& state, const StepObserver& observer = {});
  /// `count` more steps from `state` (numbered on from state.step), added to `report`; false if
  /// one diverged (the report says where; `state` is the last good state). A run in pieces, e.g.
  /// an interactive session (sim/session.hpp), gives the same states as one run().
  bool run_steps(State& state, int count, SolveReport& report, const StepObserver& observer = {});
  /// Called at every residual evaluation of Newton (may throw SolveInterrupted).
  void set_monitor(NewtonMonitor monitor) { m_monitor = std::move(monitor); }
  /// Generalised force of the supports over the last step (reactions).
  const VecX& support_force() const { return m_support; }

 private:
  const Model& m_model;
  MechanicalSystem m_system;
  std::unique_ptr<LinearSolver> m_solver;
  /// True if the iteration `it` of this step builds a new system matrix (modified Newton
  /// reuses the last one; `stalled`: the residual did not decrease).
  bool needs_new_matrix(int it, bool stalled) const;
  void notify(int step, double time, int iteration, double residual) const;
  /// Throws SimulationDiverged saying where and why.
  [[noreturn]] void diverge(const State& state, const StepReport& report, int iteration, const std::string& why) const;
  /// Linearised steps (max_iterations = 1) take their update without checking it: a run that
  /// blows up shows as a start-of-step residual kGrowthLimit times the run's first reference.
  void check_linearised_growth(const State& state, const StepReport& report, double residual, double reference);
  NewtonMonitor m_monitor;
  double m_first_reference = 0.0;  ///< the first step's residual reference (linearised runs)
  bool m_matrix_ready = false;  ///< a factorised system matrix is held by m_solver
  int m_matrix_age = 0;         ///< steps begun since it was built
  double m_position_roundoff_force = 0.0;  ///< an absolute residual floor (position_roundoff_force)
  VecX m_support;
  // Work storage kept between steps (no allocation in the time loop).
  StepReport m_report;
  State m_trial, m_target;
  std::vector<double> m_ramp;
  VecX m_v, m_g, m_ext, m_Mdv, m_Mv, m_Kv, m_r, m_dv, m_magnitude, m_dv_start, m_rhs;
};

}  // namespace fascia
