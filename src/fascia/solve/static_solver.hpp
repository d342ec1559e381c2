#pragma once
/// @file
/// Static equilibrium \f$\nabla \Pi(q) = 0\f$ (SPEC section 5) by Newton's method with a
/// backtracking line search on the energy \f$\Pi\f$, over load steps: the loads and the
/// prescribed motions are ramped by the load factor \f$t_k = k / n\f$. A load step whose Newton
/// iteration fails is retried from the last equilibrium with halved increments (down to
/// 1 / 2^kMaxBisections of the nominal one; see reason_to_stop for the other limits) before the
/// solve gives up.
///
/// Convergence: \f$\|\nabla\Pi\|_g \le \mathrm{tol} \cdot \max(\|f_{ext}\|_g, \|\nabla\Pi_0\|_g)\f$, where
/// \f$\|\cdot\|_g\f$ divides torques by the model's characteristic length and \f$\nabla\Pi_0\f$ is the
/// largest initial residual of the load steps so far. A residual that stagnates at its round-off
/// floor (see stagnated_at_roundoff) also ends the iteration, flagged `roundoff_limited`.

#include <memory>

#include "fascia/solve/linear_solver.hpp"
#include "fascia/solve/mechanical_system.hpp"
#include "fascia/solve/solve_report.hpp"

namespace fascia {

class StaticSolver {
 public:
  explicit StaticSolver(const Model& model);
  /// Solves from `state` (usually the rest state) through all load steps. Returns the report;
  /// on failure `converged` is false, `message` says where, and `state` is the last equilibrium.
  SolveReport solve(State& state, const StepObserver& observer = {});
  /// Called at every residual evaluation of Newton (may throw SolveInterrupted).
  void set_monitor(NewtonMonitor monitor) { m_monitor = std::move(monitor); }
  /// Generalised force of the supports at the last converged step (reactions), before the
  /// final one that solve() puts in its report.
  const VecX& support_force() const { return m_support; }

  static constexpr int kMaxBisections = 8;
  /// Consecutive halvings whose Newton iteration never went below its first residual after
  /// which halving is judged futile (the loads are beyond what the model can carry).
  static constexpr int kMaxFutileHalvings = 2;
  /// Newton iterations one load step may spend over all its halvings, in units of
  /// solver.max_iterations: a step that needs more is reported as a divergence.
  static constexpr int kLoadStepBudget = 4;
  /// Newton iterations the whole solve may spend, in units of max_iterations x load_steps (a
  /// solve that creeps through ever smaller increments is reported, not left running).
  static constexpr int kSolveBudget = 6;
  static constexpr int kMaxLineSearch = 40;
  static constexpr double kArmijo = 1e-4;

 private:
  StepReport newton(State& state, double load_factor);
  /// The first guess of the load step from the equilibrium `state` at `done` to `target`: the
  /// prescribed DOF at their targets and, with solver.tangent_predictor, the free DOF moved by the
  /// linearised response K_ff dq_f = -(g_f + K_fp dq_p) (g at `target`, K at `state`), kept when
  /// its energy at `target` is below that of the prescribed motions alone. Sets m_predicted. After
  /// Newton has once failed from a prediction (near an instability the linearised response can
  /// lead it to another branch; the step is then retried from the plain start), or after two
  /// rejected predictions in a row, the solve predicts no more.
  State first_guess(const State& state, double target);
  /// `state` with the prescribed DOF moved to their values at `target`, the rest where they are.
  State prescribed_start(const State& state, double target) const;
  double potential(double load_factor);

  void notify(int iteration, double load_factor, double residual) const;
  /// Where the halving of load increments stands.
  struct Halving {
    double increment = 1.0;  ///< load factor increment of the next attempt
    int futile = 0;          ///< consecutive failed attempts that never went below their first residual
    int spent = 0;           ///< Newton iterations of the load step being solved, over its attempts
    int total = 0;           ///< Newton iterations of the whole solve
  };
  /// After a failed attempt: "" to halve the increment and try again, else why the solve stops.
  std::string reason_to_stop(const StepReport& attempt, Halving& halving) const;

  const Model& m_model;
  MechanicalSystem m_system;
  std::unique_ptr<LinearSolver> m_solver;
  GeometricStiffness m_mode;
  double m_reference = 0.0;
  NewtonMonitor m_monitor;
  VecX m_support;
  int m_step = 0;          ///< 1-based step being solved (for the monitor)
  bool m_fatal = false;    ///< the last failure cannot be cured by a smaller load increment
  bool m_progress = false; ///< the last Newton iteration went below its first residual
  bool m_predicted = false; ///< the last first_guess kept the tangent predictor
  bool m_predictor_off = false;   ///< no more predictions in this solve (see first_guess)
  int m_predictions_rejected = 0; ///< predictions in a row whose energy was not the lower
};

/// Largest relative residual accepted as converged when Newton stagnates at the round-off floor.
inline constexpr double kStagnationAcceptance = 1e-7;
/// Largest relative residual accepted as converged when the Newton correction itself is at the
/// round-off level of the positions (increment_at_roundoff): a model whose force round-off is
/// not seen in the summed magnitudes (shells' membrane forces under a small load).
inline constexpr double kRoundoffIncrementAcceptance = 1e-5;

/// True when the residual history has stopped decreasing (no halving over three iterations)
/// at a level below kStagnationAcceptance times the reference: the round-off floor, which in
/// double precision lies above a relative 1e-10 for stiff slender bodies.
bool stagnated_at_roundoff(const std::vector<double>& residuals, double reference);

/// The linear solver options of a model (the direct solver becomes LU for the full,
/// non-symmetric geometric stiffness). Throws std::invalid_argument for CG with it.
LinearSolverOptions linear_solver_options(const SolverOptions& options);

}  // namespace fascia
