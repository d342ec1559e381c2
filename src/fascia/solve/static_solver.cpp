#include "fascia/solve/static_solver.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "fascia/math/rotation.hpp"
#include "fascia/solve/constraints.hpp"
#include "fascia/solve/newton_guard.hpp"

namespace fascia {

namespace {

double elapsed_ms(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - since).count();
}

bool all_finite(const VecX& v) { return v.allFinite(); }

}  // namespace

bool stagnated_at_roundoff(const std::vector<double>& residuals, double reference) {
  constexpr int kWindow = 3;
  const int n = static_cast<int>(residuals.size());
  if (n <= kWindow) return false;
  const double now = residuals.back();
  if (!(now <= kStagnationAcceptance * reference)) return false;
  // No halving over the last kWindow iterations: Newton has reached the floor.
  return now > 0.5 * residuals[n - 1 - kWindow];
}

LinearSolverOptions linear_solver_options(const SolverOptions& o) {
  LinearSolverOptions l;
  l.kind = o.linear_solver;
  l.preconditioner = o.preconditioner;
  l.tolerance = o.linear_tolerance;
  l.max_iterations = o.linear_max_iterations;
  if (const std::string conflict = solver_options_conflict(o); !conflict.empty()) throw std::invalid_argument(conflict);
  if (o.geometric_stiffness == GeometricStiffness::Full) l.kind = LinearSolverKind::Lu;
  return l;
}

StaticSolver::StaticSolver(const Model& model)
    : m_model(model), m_system(model), m_solver(make_linear_solver(linear_solver_options(model.solver))),
      m_mode(model.solver.geometric_stiffness) {
  if (m_solver->storage_is_automatic()) {
    const int iterations = model.solver.linear_max_iterations > 0 ? model.solver.linear_max_iterations : 100;
    m_solver->use_matrix_free(!m_system.assembly_pays_off(iterations));
  }
}

double StaticSolver::potential(double lf) { return m_system.elastic_energy() + m_system.external_energy(lf); }

void StaticSolver::notify(int iteration, double lf, double residual) const {
  fascia::notify(m_monitor, {.step = m_step, .load_factor = lf, .iteration = iteration, .residual = residual});
}

StepReport StaticSolver::newton(State& state, double lf) {
  StepReport report;
  report.load_factor = lf;
  m_fatal = false;
  m_progress = false;
  const double length = m_model.characteristic_length();
  const int max_it = m_model.solver.max_iterations;
  NewtonGuard guard;
  VecX g, ext, dq, magnitude;
  for (int it = 0;; ++it) {
    m_system.set_state(state);
    const double pi = m_system.gradient(lf, g, &magnitude);
    m_support = g;
    zero_prescribed(m_system.prescribed(), g);
    zero_prescribed(m_system.prescribed(), magnitude);
    const double rn = generalized_norm(g, length);
    report.residuals.push_back(rn);
    notify(it, lf, rn);
    if (it == 0) {
      m_system.external_gradient(lf, ext);
      const double load = generalized_norm(ext, length);
      if (!std::isfinite(load)) {
        report.failure = "the external loads are not finite (they overflow double precision)";
        m_fatal = true;
        return report;
      }
      m_reference = std::max({m_reference, rn, load});
    }
    if (!std::isfinite(pi) || !all_finite(g)) {
      report.failure = guard.check_residual(NAN);
      return report;
    }
    const double floor = roundoff_floor(magnitude, length);
    if (rn <= m_model.solver.tolerance * m_reference || rn <= floor ||
        stagnated_at_roundoff(report.residuals, m_reference)) {
      report.converged = true;
      report.roundoff_limited = rn > m_model.solver.tolerance * m_reference;
      return report;
    }
    if (std::string why = guard.check_residual(rn); !why.empty()) {
      report.failure = std::move(why);
      m_progress = guard.made_progress();
      return report;
    }
    m_progress = guard.made_progress();
    if (it >= max_it) {
      report.failure = "no convergence in " + std::to_string(max_it) + " Newton iterations (solver.max_iterations)";
      return report;
    }
    report.newton_iterations = it + 1;

    const LinearSystem& A = m_system.linear_system(0.0, 1.0, 0.0, lf, m_mode, m_solver->needs_matrix(),
                                                   m_solver->needs_compressed_matrix());
    m_solver->factorize(A);
    const LinearSolveReport lin = m_solver->solve(-g, dq);
    report.linear_iterations += lin.iterations;
    report.worst_linear_residual = std::max(report.worst_linear_residual, lin.relative_residual);
    report.tiny_pivots = std::max(report.tiny_pivots, lin.tiny_pivots);
    report.negative_pivots = lin.negative_pivots;
    double slope = g.dot(dq);
    if (all_finite(dq) && slope < 0.0 && rn <= kRoundoffIncrementAcceptance * m_reference &&
        increment_at_roundoff(m_model, state, dq)) {
      // Newton's correction would change the positions only in their last digits: the residual
      // left is round-off of the force sums, whatever the model.
      report.converged = true;
      report.roundoff_limited = true;
      return report;
    }
    if (!all_finite(dq) || !(slope < 0.0)) {
      // Not a descent direction (indefinite stiffness, failed solve): fall back to steepest
      // descent scaled by the diagonal.
      dq = -g;
      for (std::size_t i = 0; i < A.block_diagonal.size(); ++i)
        for (int a = 0; a < 6; ++a) {
          const double d = std::abs(A.block_diagonal[i](a, a));
          if (d > 0.0) dq[6 * i + a] /= d;
        }
      slope = g.dot(dq);
    }
    // Backtracking line search on the energy; near convergence energy differences drown in
    // round-off, so a step within round-off of the energy is accepted.
    const State start = state;
    const double roundoff = 1e-12 * (std::abs(pi) + std::abs(m_system.elastic_energy()) + 1e-300);
    double alpha = 1.0;
    bool accepted = false;
    int overflowed = 0;
    for (int ls = 0; ls < kMaxLineSearch; ++ls, alpha *= 0.5) {
      state = start;
      apply_increment(state, dq, alpha);
      m_system.set_state(state);
      const double trial = potential(lf);
      notify(it, lf, rn);
      if (!std::isfinite(trial)) ++overflowed;
      if (std::isfinite(trial) && trial <= pi + kArmijo * alpha * slope + roundoff) {
        accepted = true;
        break;
      }
    }
    if (!accepted) {
      state = start;
      report.failure = "the line search found no decrease of the energy along Newton's direction";
      if (overflowed > 0 || !std::isfinite(pi))
        report.failure += " (" + std::to_string(overflowed) + " of " + std::to_string(kMaxLineSearch) +
                          " trial energies were not finite: the loads, masses or parameters overflow double precision)";
      return report;
    }
    if (std::string why = guard.check_step_length(alpha); !why.empty()) {
      report.failure = std::move(why);
      return report;
    }
  }
}

namespace {

/// The increment that takes the prescribed DOF of `from` to those of `to` (translations, and
/// rotations as left increments exp([dtheta]x) R_from = R_to); zero on the free DOF.
VecX prescribed_increment(const std::vector<char>& prescribed, const State& from, const State& to) {
  VecX dq = VecX::Zero(static_cast<Eigen::Index>(prescribed.size()));
  for (int i = 0; i < from.frame_count(); ++i) {
    dq.segment<3>(kFrameDofs * i) = to.displacement[i] - from.displacement[i];
    dq.segment<3>(kFrameDofs * i + 3) = rotation_vector_from_quat(to.orientation[i] * from.orientation[i].conjugate());
  }
  for (std::size_t k = 0; k < prescribed.size(); ++k)
    if (!prescribed[k]) dq[static_cast<Eigen::Index>(k)] = 0.0;
  return dq;
}

}  // namespace

State StaticSolver::prescribed_start(const State& state, double target) const {
  State start = state;
  apply_prescribed(m_model, static_ramp(m_model, target), start);
  return start;
}

State StaticSolver::first_guess(const State& state, double target) {
  m_predicted = false;
  const State plain = prescribed_start(state, target);
  if (!m_model.solver.tangent_predictor || m_predictor_off) return plain;
  const std::vector<char>& prescribed = m_system.prescribed();
  const VecX dq_p = prescribed_increment(prescribed, state, plain);
  if (dq_p.cwiseAbs().maxCoeff() == 0.0) return plain;  // loads alone: Newton's first iteration is the predictor
  // rhs = -(g + K dq_p) on the free DOF, dq_p on the prescribed ones (the masked system's identity rows).
  m_system.set_state(state);
  VecX g, k_dq, dq;
  m_system.gradient(target, g);
  const GeometricStiffness mode = m_mode == GeometricStiffness::Full ? GeometricStiffness::Symmetric : m_mode;
  m_system.apply_stiffness(target, mode, dq_p, k_dq);
  VecX rhs = -(g + k_dq);
  for (std::size_t k = 0; k < prescribed.size(); ++k)
    if (prescribed[k]) rhs[static_cast<Eigen::Index>(k)] = dq_p[static_cast<Eigen::Index>(k)];
  const LinearSystem& A = m_system.linear_system(0.0, 1.0, 0.0, target, m_mode, m_solver->needs_matrix(),
                                                   m_solver->needs_compressed_matrix());
  m_solver->factorize(A);
  m_solver->solve(rhs, dq);
  if (!all_finite(dq)) return plain;
  State predicted = state;
  apply_increment(predicted, dq);
  apply_prescribed(m_model, static_ramp(m_model, target), predicted);  // exact prescribed values
  m_system.set_state(predicted);
  const double e_predicted = potential(target);
  m_system.set_state(plain);
  const double e_plain = potential(target);
  if (!(std::isfinite(e_predicted) && (e_predicted < e_plain || !std::isfinite(e_plain)))) {
    m_predictor_off = ++m_predictions_rejected >= 2;  // twice in a row: not worth its solve here
    return plain;
  }
  m_predictions_rejected = 0;
  m_predicted = true;
  return predicted;
}

std::string StaticSolver::reason_to_stop(const StepReport& sr, Halving& h) const {
  const int max_it = m_model.solver.max_iterations;
  // An attempt that had the time to make progress and made none.
  const bool had_time = sr.newton_iterations >= NewtonGuard::kStallIterations;
  h.futile = m_progress || !had_time ? 0 : h.futile + 1;
  h.spent += sr.newton_iterations;
  if (m_fatal) return sr.failure;
  if (h.futile >= kMaxFutileHalvings)
    return sr.failure + "; halving the load increment did not help " + std::to_string(h.futile) + " times in a row";
  if (h.spent >= kLoadStepBudget * max_it)
    return sr.failure + "; the load step used its budget of " + std::to_string(h.spent) +
           " Newton iterations over its halvings (" + std::to_string(kLoadStepBudget) + " x solver.max_iterations)";
  if (h.total >= kSolveBudget * max_it * m_model.solver.load_steps)
    return sr.failure + "; the solve used its budget of " + std::to_string(h.total) + " Newton iterations (" +
           std::to_string(kSolveBudget) + " x solver.max_iterations x solver.load_steps: raise load_steps if the loads "
           "need smaller increments)";
  const double smallest = 1.0 / (m_model.solver.load_steps * static_cast<double>(1 << kMaxBisections));
  if (0.5 * h.increment < smallest * (1.0 - 1e-12))
    return sr.failure + "; the load increment was halved to 1/" + std::to_string(1 << kMaxBisections) +
           " of load_steps' increment";
  return "";
}

SolveReport StaticSolver::solve(State& state, const StepObserver& observer) {
  SolveReport report;
  const int n = m_model.solver.load_steps;
  double done = 0.0;  // load factor of the last equilibrium
  Halving halving;
  halving.increment = 1.0 / n;
  int step = 0;
  m_reference = 0.0;
  m_predictor_off = false;
  m_predictions_rejected = 0;
  while (done < 1.0 - 1e-12) {
    const double target = std::min(1.0, done + halving.increment);
    const auto started = std::chrono::steady_clock::now();
    m_step = step + 1;
    State trial = first_guess(state, target);
    StepReport sr = newton(trial, target);
    sr.tangent_predictor = m_predicted;
    if (!sr.converged && m_predicted && !m_fatal) {
      // Near an instability the predictor can lead Newton astray: the step again from the
      // prescribed motions alone, and no more predictions in this solve.
      report.newton_iterations += sr.newton_iterations;
      halving.total += sr.newton_iterations;
      m_predictor_off = true;
      trial = prescribed_start(state, target);
      sr = newton(trial, target);
    }
    sr.wall_ms = elapsed_ms(started);
    report.newton_iterations += sr.newton_iterations;
    halving.total += sr.newton_iterations;
    report.residuals.insert(report.residuals.end(), sr.residuals.begin(), sr.residuals.end());
    if (!sr.converged) {
      if (const std::string why = reason_to_stop(sr, halving); !why.empty()) {
        char text[300];
        std::snprintf(text, sizeof text,
                      "static Newton stopped in load step %d (load factor %.6g) after %d iterations, residual %.3g "
                      "(reference %.3g): ",
                      step + 1, target, sr.newton_iterations, sr.residuals.empty() ? NAN : sr.residuals.back(),
                      m_reference);
        report.converged = false;
        report.message = text + why;
        report.step_reports.push_back(sr);
        break;
      }
      halving.increment *= 0.5;
      continue;
    }
    state = trial;
    done = target;
    halving.futile = 0;
    halving.spent = 0;
    halving.increment = std::min(1.0 / n, 2.0 * halving.increment);  // grow back after a halving
    sr.step = ++step;
    report.steps = step;
    report.step_reports.push_back(sr);
    if (observer) observer(state, sr);
  }
  m_system.set_state(state);
  m_system.gradient(done, report.support_force);
  return report;
}

}  // namespace fascia
