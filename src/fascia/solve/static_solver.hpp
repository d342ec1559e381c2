#pragma once
/// @file
/// Static equilibrium \f$\nabla \Pi(q) = 0\f$ (SPEC section 5) by Newton's method with a
/// backtracking line search on the energy \f$\Pi\f$, over load steps: the loads and the
/// prescribed motions are ramped by the load factor \f$t_k = k / n\f$. A load step whose Newton
/// iteration fails is retried from the last equilibrium with halved increments (up to
/// kMaxBisections times) before the solve gives up.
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

  static constexpr int kMaxBisections = 8;
  static constexpr int kMaxLineSearch = 40;
  static constexpr double kArmijo = 1e-4;

 private:
  StepReport newton(State& state, double load_factor);
  double potential(double load_factor);

  const Model& m_model;
  MechanicalSystem m_system;
  std::unique_ptr<LinearSolver> m_solver;
  GeometricStiffness m_mode;
  double m_reference = 0.0;
};

/// Largest relative residual accepted as converged when Newton stagnates at the round-off floor.
inline constexpr double kStagnationAcceptance = 1e-7;

/// True when the residual history has stopped decreasing (no halving over three iterations)
/// at a level below kStagnationAcceptance times the reference: the round-off floor, which in
/// double precision lies above a relative 1e-10 for stiff slender bodies.
bool stagnated_at_roundoff(const std::vector<double>& residuals, double reference);

/// The linear solver options of a model (the direct solver becomes LU for the full,
/// non-symmetric geometric stiffness). Throws std::invalid_argument for CG with it.
LinearSolverOptions linear_solver_options(const SolverOptions& options);

}  // namespace fascia
