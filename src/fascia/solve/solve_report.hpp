#pragma once
/// @file
/// What the integrators report: per step, Newton's residual history and the linear solves.

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "fascia/math/types.hpp"

namespace fascia {

struct State;

/// One load step (static) or time step (dynamic).
struct StepReport {
  int step = 0;                    ///< 1-based
  double load_factor = 1.0;        ///< static: fraction of the loads and prescribed motions
  double time = 0.0;               ///< dynamic: time at the end of the step
  bool converged = false;
  /// Converged at the round-off floor of the residual before reaching the relative tolerance.
  bool roundoff_limited = false;
  int newton_iterations = 0;
  /// Static: Newton started from the tangent predictor (StaticSolver::first_guess).
  bool tangent_predictor = false;
  std::vector<double> residuals;   ///< generalised residual norm at each Newton iterate
  int linear_iterations = 0;       ///< summed over the step's linear solves
  int matrix_updates = 0;          ///< system matrices built in the step
  /// Numeric factorisations of the step (implicit Euler; with ldlt_reused fewer than matrix_updates).
  int factorizations = 0;
  /// Implicit Euler: Newton iterations whose Hessian had negative eigenvalues and that solved with
  /// the material stiffness instead (ImplicitEuler::step_in_place).
  int material_fallbacks = 0;
  double worst_linear_residual = 0.0;
  /// Why Newton gave up on the step (NewtonGuard), when it did not converge.
  std::string failure;
  int tiny_pivots = 0;             ///< direct solver: pivots at the regularisation level (gauge modes)
  /// Direct solver: negative eigenvalues of the tangent at the last Newton iteration. Non-zero at
  /// a converged static step means the equilibrium is a saddle point (e.g. gauge modes turned
  /// unstable by prestress, SPEC 6b item 1), not a minimum.
  int negative_pivots = 0;
  double wall_ms = 0.0;
  /// Split of the step's time: residual (force) evaluations, building the linear systems
  /// (stiffness assembly or the matrix-free preparation), and the linear solves. With an
  /// assembled solver, the first Newton iteration computes the stiffness in the same pass over
  /// the points as the forces (MechanicalSystem::gradient_and_stiffness): that pass counts as
  /// force time, and assembly is then only the system's fill (mass, masking, sparse copy).
  double force_ms = 0.0;
  double assembly_ms = 0.0;
  double solve_ms = 0.0;
};

struct SolveReport {
  bool converged = true;
  int steps = 0;
  int newton_iterations = 0;
  std::vector<double> residuals;   ///< all steps' residual histories, concatenated
  std::vector<StepReport> step_reports;
  std::string message;             ///< why it stopped, when it did not converge
  VecX support_force;              ///< generalised force of the supports at the last state
};

/// Called after every completed step with the new state (output, probes, progress).
using StepObserver = std::function<void(const State&, const StepReport&)>;

/// Where a Newton iteration stands, passed to a NewtonMonitor at every residual evaluation
/// (iterations and line-search trials): for a progress line during long steps, and for a
/// caller that wants to stop the solve (a monitor may throw SolveInterrupted).
struct NewtonProgress {
  int step = 0;              ///< 1-based step being solved
  double load_factor = 1.0;  ///< static: the load factor aimed at
  double time = 0.0;         ///< dynamic: the time at the end of the step
  int iteration = 0;         ///< Newton iteration within the step
  double residual = 0.0;     ///< last residual norm (NaN before the first)
};
using NewtonMonitor = std::function<void(const NewtonProgress&)>;

/// Calls `monitor` (if set) with where Newton stands.
inline void notify(const NewtonMonitor& monitor, const NewtonProgress& progress) {
  if (monitor) monitor(progress);
}

/// Thrown by a NewtonMonitor to stop a solve (e.g. on SIGINT); the solvers leave their state at
/// the last completed step.
class SolveInterrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Thrown when a simulation diverges (Newton fails, a NaN appears); says where.
class SimulationDiverged : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace fascia
