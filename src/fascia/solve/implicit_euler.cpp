#include "fascia/solve/implicit_euler.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "fascia/math/rotation.hpp"
#include "fascia/solve/constraints.hpp"
#include "fascia/solve/newton_guard.hpp"
#include "fascia/solve/static_solver.hpp"

namespace fascia {

namespace {

/// A residual or force in a message: three significant digits at any magnitude (std::to_string
/// printed 1e-9 as "0.000000").
std::string significant(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", x);
  return text;
}

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

/// out <- q_n (+) h v (assignment into `out`: no allocation once it has the size).
void advance(const State& start, const VecX& v, double h, State& out) {
  out = start;
  apply_increment(out, v, h);
  out.velocity = v;
}

/// Velocities that bring the prescribed DOF from `start` to their targets in one step.
void prescribed_velocities(const Model& model, const State& start, const std::vector<char>& mask,
                           double time_end, double total_time, double h, VecX& v, State& target,
                           std::vector<double>& ramp) {
  target = start;
  dynamic_ramp(model, time_end, total_time, ramp);
  apply_prescribed(model, ramp, target);
  for (int i = 0; i < start.frame_count(); ++i) {
    const Vec3 dx = (target.displacement[i] - start.displacement[i]) / h;
    const Vec3 dtheta = rotation_vector_from_quat(target.orientation[i] * start.orientation[i].conjugate()) / h;
    for (int d = 0; d < 3; ++d) {
      if (mask[6 * i + d]) v[6 * i + d] = dx[d];
      if (mask[6 * i + 3 + d]) v[6 * i + 3 + d] = dtheta[d];
    }
  }
}

}  // namespace

ImplicitEuler::ImplicitEuler(const Model& model, bool threaded_kernels)
    : m_model(model),
      m_system(model, threaded_kernels),
      m_solver(make_linear_solver(linear_solver_options(model.solver))),
      m_position_roundoff_force(position_roundoff_force(model)) {
  if (m_solver->storage_is_automatic()) {
    const int iterations = model.solver.linear_max_iterations > 0 ? model.solver.linear_max_iterations : 100;
    m_solver->use_matrix_free(!m_system.assembly_pays_off(iterations));
  }
}

namespace {

/// A Newton update after which the residual is more than this many times the last one is halved,
/// at most kMaxBacktracks times in a row.
constexpr double kBacktrackGrowth = 2.0;
constexpr int kMaxBacktracks = 30;

}  // namespace

StepReport ImplicitEuler::step(State& state) { return step_in_place(state); }

void ImplicitEuler::notify(int step, double time, int iteration, double residual) const {
  fascia::notify(m_monitor, {.step = step, .time = time, .iteration = iteration, .residual = residual});
}

void ImplicitEuler::diverge(const State& state, const StepReport& report, int iteration, const std::string& why) const {
  throw SimulationDiverged("implicit Euler: Newton stopped at step " + std::to_string(state.step + 1) + " (t = " +
                           std::to_string(report.time) + " s), iteration " + std::to_string(iteration) + ": " + why);
}

bool ImplicitEuler::needs_new_matrix(int it, bool stalled) const {
  const int every = m_model.solver.refactor_every;
  if (every == 0 || !m_matrix_ready || stalled) return true;
  return it == 0 && m_matrix_age >= every;
}

const StepReport& ImplicitEuler::step_in_place(State& state) {
  const SolverOptions& o = m_model.solver;
  const double h = o.dt, alpha = o.rayleigh_mass, beta = o.rayleigh_stiffness;
  const double length = m_model.characteristic_length();
  const double total_time = o.steps * o.dt;
  const std::vector<char>& mask = m_system.prescribed();
  StepReport& report = m_report;
  std::vector<double> residuals = std::move(report.residuals);  // keep the history's capacity
  residuals.clear();
  report = StepReport{};
  report.residuals = std::move(residuals);
  report.time = state.time + h;

  m_system.set_state(state);
  m_system.assemble_mass();
  VecX &v = m_v, &g = m_g, &ext = m_ext, &Mdv = m_Mdv, &Mv = m_Mv, &Kv = m_Kv, &r = m_r, &dv = m_dv,
       &magnitude = m_magnitude;
  v = state.velocity;
  prescribed_velocities(m_model, state, mask, report.time, total_time, h, v, m_target, m_ramp);
  double reference = 0.0;
  const bool linearised = o.max_iterations == 1;
  if (m_matrix_ready) ++m_matrix_age;
  const int factorizations_before = m_solver->factorizations();
  bool stalled = false;
  NewtonGuard guard;
  int backtracks = 0;
  for (int it = 0;; ++it) {
    const auto force_started = Clock::now();
    State& trial = m_trial;
    advance(state, v, h, trial);
    if (linearised && it == 1) {
      // The linearised step takes the first Newton update as it is: no second residual (its
      // only use would be the report). Reactions are those of the start of the step.
      report.converged = true;
      state = trial;
      state.time = report.time;
      report.force_ms += ms_since(force_started);
      report.factorizations = m_solver->factorizations() - factorizations_before;
      return report;
    }
    m_system.set_state(trial);
    // The first Newton iteration always goes on to a solve (unless at rest): its stiffness is
    // computed in the same pass as the forces. Later iterations may converge, so not there.
    if (it == 0 && m_solver->needs_matrix() && needs_new_matrix(0, false))
      m_system.gradient_and_stiffness(1.0, g, &magnitude, o.geometric_stiffness);
    else
      m_system.gradient(1.0, g, &magnitude);
    // Newton's damping stiffness is frozen at the first trial state (the predictor): a damping
    // force beta K(q) v taken at each trial q makes the residual nonlinear in v through K, and the
    // tangent misses h beta h dK/dq[v]. Newton cycled on a rod turned fast (docs/validation.md).
    if (it == 0 && beta != 0.0 && !linearised) m_system.freeze_stiffness(1.0);
    report.force_ms += ms_since(force_started);
    zero_prescribed(mask, magnitude);
    m_dv_start = v - state.velocity;
    m_system.apply_mass(m_dv_start, Mdv);
    r = Mdv + h * g;
    if (alpha != 0.0) {
      m_system.apply_mass(v, Mv);
      r += h * alpha * Mv;
    }
    if (beta != 0.0) {
      if (linearised)
        m_system.apply_stiffness(1.0, GeometricStiffness::Symmetric, v, Kv);
      else
        m_system.apply_frozen_stiffness(v, Kv);
      r += h * beta * Kv;
    }
    m_support = r / h;  // reactions: M a + D v + grad Pi on the prescribed DOF
    zero_prescribed(mask, r);
    const double rn = r.allFinite() ? generalized_norm(r, length) : NAN;
    if (it > 0 && backtracks < kMaxBacktracks && !(rn <= kBacktrackGrowth * report.residuals.back())) {
      // The full Newton step overshot (a stiff tie turning with its frames, measured on the
      // liver's ligament): go back half of it, and do not count the trial as an iteration.
      dv *= 0.5;
      v -= dv;
      ++backtracks;
      --it;
      continue;
    }
    backtracks = 0;
    stalled = !report.residuals.empty() && rn >= report.residuals.back();
    report.residuals.push_back(rn);
    notify(state.step + 1, report.time, it, rn);
    if (it == 0) {
      m_system.external_gradient(1.0, ext);
      reference = std::max(rn, h * generalized_norm(ext, length));
      if (!std::isfinite(reference) && std::isfinite(rn))
        diverge(state, report, it, "the external loads are not finite (they overflow double precision)");
      if (linearised) check_linearised_growth(state, report, rn, reference);
    }
    if (!std::isfinite(rn)) diverge(state, report, it, guard.check_residual(rn));
    const double floor = h * std::max(roundoff_floor(magnitude, length), m_position_roundoff_force);
    if (rn <= o.tolerance * reference || rn <= floor || stagnated_at_roundoff(report.residuals, reference)) {
      report.converged = true;
      report.roundoff_limited = rn > o.tolerance * reference && !linearised;
      state = trial;
      state.time = report.time;
      report.factorizations = m_solver->factorizations() - factorizations_before;
      return report;
    }
    if (it >= o.max_iterations)
      diverge(state, report, it, "no convergence in " + std::to_string(it) + " iterations (solver.max_iterations), residual " +
                                     significant(rn) + " against the tolerance's " + significant(o.tolerance * reference) +
                                     " (reference " + significant(reference) + ")");
    if (std::string why = guard.check_residual(rn); !why.empty()) diverge(state, report, it, why);
    report.newton_iterations = it + 1;
    if (needs_new_matrix(it, stalled)) {
      const auto assembly_started = Clock::now();
      // The tangent (1 + h alpha) M + h^2 K(q) + h beta K_frozen; at the predictor (it == 0, the only
      // iteration of a linearised step) K(q) is K_frozen, so it is one term there.
      const bool at_predictor = it == 0;
      const double c_stiffness = h * h + (at_predictor ? h * beta : 0.0), c_frozen = at_predictor ? 0.0 : h * beta;
      const LinearSystem& A =
          m_system.linear_system(1.0 + h * alpha, c_stiffness, c_frozen, 1.0,
                                 o.geometric_stiffness, m_solver->needs_matrix(), m_solver->needs_compressed_matrix());
      report.assembly_ms += ms_since(assembly_started);
      const auto factor_started = Clock::now();
      m_solver->factorize(A);
      report.solve_ms += ms_since(factor_started);
      m_matrix_ready = true;
      m_matrix_age = 0;
      ++report.matrix_updates;
      if ((stalled || linearised) && o.geometric_stiffness == GeometricStiffness::Symmetric &&
          m_solver->negative_pivots() > 0) {
        // The residual did not go down, and the step's Hessian has negative eigenvalues (a
        // compressed corotational element, a tie or a grab turning its frames' lever arms): Newton's
        // update need not go downhill, and Newton cycles (measured: the liver grabbed sideways).
        // This iteration solves with the material stiffness instead, whose terms are positive
        // semi-definite. (Negative eigenvalues alone are common and harmless, gravity at the frames'
        // lever arms in a free fall: Newton is left alone while it makes progress.) A linearised
        // step cannot see whether it made progress, and with an indefinite M + h^2 K it runs away
        // along the negative directions (measured: the liver, linearised, blew up at step 12 once
        // 7 negative pivots appeared): it always takes the material stiffness then.
        const auto material_started = Clock::now();
        m_solver->factorize(m_system.linear_system(1.0 + h * alpha, c_stiffness, c_frozen, 1.0, GeometricStiffness::Off,
                                                   m_solver->needs_matrix(), m_solver->needs_compressed_matrix()));
        report.solve_ms += ms_since(material_started);
        ++report.matrix_updates;
        ++report.material_fallbacks;
      }
    }
    const auto solve_started = Clock::now();
    m_rhs = -r;
    // Warm start (mode: interactive): the last step's update is close to this one's.
    if (!(o.warm_start && linearised && dv.size() == m_model.dof_count())) dv.setZero(m_model.dof_count());
    const LinearSolveReport lin = m_solver->solve(m_rhs, dv);
    report.solve_ms += ms_since(solve_started);
    report.linear_iterations += lin.iterations;
    report.worst_linear_residual = std::max(report.worst_linear_residual, lin.relative_residual);
    report.tiny_pivots = std::max(report.tiny_pivots, lin.tiny_pivots);
    if (!dv.allFinite())
      throw SimulationDiverged("implicit Euler: linear solve gave non-finite values at step " +
                               std::to_string(state.step + 1) + ": " + lin.message);
    v += dv;
  }
}

void ImplicitEuler::check_linearised_growth(const State& state, const StepReport& report, double residual,
                                            double reference) {
  if (m_first_reference == 0.0 && std::isfinite(reference)) m_first_reference = reference;
  if (m_first_reference > 0.0 && residual > NewtonGuard::kGrowthLimit * m_first_reference)
    diverge(state, report, 0,
            "the linearised steps run away: the residual at the start of the step is " + significant(residual) +
                ", " + std::to_string(residual / m_first_reference) +
                " times the first step's (take a smaller dt, or Newton steps: max_iterations > 1)");
}

SolveReport ImplicitEuler::run(State& state, const StepObserver& observer) {
  SolveReport report;
  run_steps(state, m_model.solver.steps, report, observer);
  return report;
}

bool ImplicitEuler::run_steps(State& state, int count, SolveReport& report, const StepObserver& observer) {
  for (int k = 0; k < count; ++k) {
    const auto started = std::chrono::steady_clock::now();
    StepReport sr;
    try {
      sr = step(state);
    } catch (const SimulationDiverged& e) {
      report.converged = false;
      report.message = e.what();
      report.support_force = m_support;
      return false;
    }
    sr.wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
    state.step += 1;
    sr.step = state.step;
    report.steps = state.step;
    report.newton_iterations += sr.newton_iterations;
    report.residuals.insert(report.residuals.end(), sr.residuals.begin(), sr.residuals.end());
    report.step_reports.push_back(sr);
    if (observer) observer(state, sr);
  }
  report.support_force = m_support;
  return true;
}

}  // namespace fascia
