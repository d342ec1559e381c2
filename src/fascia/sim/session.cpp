#include "fascia/sim/session.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iterator>
#include <limits>
#include <stdexcept>

#include "fascia/geometry/primitive.hpp"
#include "fascia/builders/body_builder.hpp"
#include "fascia/material/constitutive_law.hpp"
#include "fascia/solve/implicit_euler.hpp"
#include "fascia/solve/static_solver.hpp"

namespace fascia {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point started) {
  return std::chrono::duration<double>(Clock::now() - started).count();
}

void check_index(int k, std::size_t size, const char* what) {
  if (k < 0 || static_cast<std::size_t>(k) >= size)
    throw std::invalid_argument(std::string(what) + " " + std::to_string(k) + " does not exist (the scene has " +
                                std::to_string(size) + ")");
}

}  // namespace

Session::Session(Model& model) : m_model(model) {
  m_scene.point_forces = model.point_forces;
  m_scene.frame_forces = model.frame_forces;
  m_scene.constraints = model.constraints;
  m_scene.gravity = model.gravity;
  reset();
}

Session::~Session() = default;

void Session::reset() {
  m_model.point_forces = m_scene.point_forces;
  m_model.frame_forces = m_scene.frame_forces;
  m_model.constraints = m_scene.constraints;
  m_model.gravity = m_scene.gravity;
  m_grabs.clear();
  m_model.grabs = GrabSprings{};
  m_integrator.reset();
  m_state = make_rest_state(m_model);
  m_status = RunStatus::Running;
  m_report = SolveReport{};
  m_history.clear();
  m_wall_s = 0.0;
  sample(0, 0.0, nullptr);
}

void Session::sample(int step, double at, const VecX* support) {
  m_history.push_back(sample_step(m_model, m_state, step, at, support));
  trim_history();
}

std::size_t Session::history_limit() const {
  const int scene = m_model.solver.kind == SolverKind::Static ? m_model.solver.load_steps : m_model.solver.steps;
  return static_cast<std::size_t>(std::max(kMinHistory, scene + 1));
}

void Session::trim_history() {
  const std::size_t limit = history_limit();
  if (m_history.size() <= limit + limit / 2) return;  // trimmed in chunks: amortised O(1) a step
  const std::size_t drop = m_history.size() - limit;
  m_history.erase(m_history.begin(), m_history.begin() + static_cast<std::ptrdiff_t>(drop));
  std::vector<StepReport>& steps = m_report.step_reports;
  if (steps.size() > limit) {
    const std::size_t old = steps.size() - limit;
    std::size_t residuals = 0;
    for (std::size_t k = 0; k < old; ++k) residuals += steps[k].residuals.size();
    steps.erase(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(old));
    residuals = std::min(residuals, m_report.residuals.size());
    m_report.residuals.erase(m_report.residuals.begin(), m_report.residuals.begin() + static_cast<std::ptrdiff_t>(residuals));
  }
}

RunStatus Session::step(int count, const NewtonMonitor& monitor) {
  if (m_model.solver.kind != SolverKind::ImplicitEuler)
    throw std::invalid_argument("step(): the scene's solver is static (solver.kind: static); call solve_static(), "
                                "or give the scene solver.kind: implicit_euler");
  if (count < 0) throw std::invalid_argument("step(): the number of steps must be >= 0, got " + std::to_string(count));
  const Clock::time_point started = Clock::now();
  if (!m_integrator) m_integrator = std::make_unique<ImplicitEuler>(m_model);
  m_integrator->set_monitor(monitor);
  m_report.converged = true;
  m_report.message.clear();
  const StepObserver observer = [this](const State& s, const StepReport& sr) {
    sample(sr.step, s.time, &m_integrator->support_force());
  };
  try {
    m_status = m_integrator->run_steps(m_state, count, m_report, observer) ? RunStatus::Converged : RunStatus::Diverged;
  } catch (const SolveInterrupted& e) {
    m_status = RunStatus::Interrupted;
    m_report.converged = false;
    m_report.message = e.what();
  }
  m_wall_s += seconds_since(started);
  return m_status;
}

RunStatus Session::solve_static(const NewtonMonitor& monitor) {
  const Clock::time_point started = Clock::now();
  StaticSolver solver(m_model);
  solver.set_monitor(monitor);
  const StepObserver observer = [&](const State&, const StepReport& sr) {
    sample(sr.step, sr.load_factor, &solver.support_force());
  };
  try {
    m_report = solver.solve(m_state, observer);
    m_status = m_report.converged ? RunStatus::Converged : RunStatus::Diverged;
  } catch (const SolveInterrupted& e) {
    m_status = RunStatus::Interrupted;
    m_report.converged = false;
    m_report.message = e.what();
    m_report.steps = m_history.back().step;
  }
  m_wall_s += seconds_since(started);
  return m_status;
}

RunResult Session::result() const {
  RunResult r;
  r.status = m_status;
  r.report = m_report;
  r.history = m_history;
  r.state = m_state;
  r.wall_s = m_wall_s;
  complete_result(m_model, r);
  return r;
}

const SceneLoad& Session::scene_load(int load) const {
  check_index(load, m_model.scene_loads.size(), "load");
  return m_model.scene_loads[static_cast<std::size_t>(load)];
}

void Session::set_load_force(int load, const Vec3& force) {
  const SceneLoad& l = scene_load(load);
  if (!force.allFinite()) throw std::invalid_argument("set_load: the force must be finite");
  if (l.kind == LoadKind::PointForce) {
    m_model.point_forces[static_cast<std::size_t>(l.first_point_force)].force = force;
  } else if (l.kind == LoadKind::RegionForce) {
    for (int k = 0; k < l.frame_force_count; ++k)
      m_model.frame_forces[static_cast<std::size_t>(l.first_frame_force + k)].force = force / l.frame_force_count;
  } else {
    throw std::invalid_argument("set_load: load " + std::to_string(load) +
                                " is a pressure or a body force, not a force; scale it with scale_load");
  }
}

void Session::scale_load(int load, double factor) {
  const SceneLoad& l = scene_load(load);
  if (!std::isfinite(factor)) throw std::invalid_argument("scale_load: the factor must be finite");
  for (int k = l.first_point_force; k < l.first_point_force + l.point_force_count; ++k)
    m_model.point_forces[static_cast<std::size_t>(k)].force = factor * m_scene.point_forces[static_cast<std::size_t>(k)].force;
  for (int k = l.first_frame_force; k < l.first_frame_force + l.frame_force_count; ++k)
    m_model.frame_forces[static_cast<std::size_t>(k)].force = factor * m_scene.frame_forces[static_cast<std::size_t>(k)].force;
}

void Session::set_gravity(const Vec3& gravity) {
  if (!gravity.allFinite()) throw std::invalid_argument("set_gravity: the gravity must be finite");
  m_model.gravity = gravity;
}

void Session::move_constraint(int constraint, const Vec3& translation) {
  check_index(constraint, m_model.constraints.size(), "constraint");
  Constraint& c = m_model.constraints[static_cast<std::size_t>(constraint)];
  if (c.kind == ConstraintKind::Rotate)
    throw std::invalid_argument("move_constraint: constraint " + std::to_string(constraint) + " is a rotation");
  if (!translation.allFinite()) throw std::invalid_argument("move_constraint: the translation must be finite");
  c.kind = ConstraintKind::Translate;
  c.translation = translation;
  c.duration = std::numeric_limits<double>::min();  // reached at once: the ramp is 1 at any time > 0
}

int Session::grab(int body, const Vec3& point, const Vec3& target, double stiffness) {
  check_index(body, m_model.bodies.size(), "body");
  if (!point.allFinite() || !target.allFinite()) throw std::invalid_argument("grab: the point and the target must be finite");
  if (!(stiffness > 0.0) || !std::isfinite(stiffness))
    throw std::invalid_argument("grab: the stiffness must be positive and finite");
  const Body& b = m_model.bodies[static_cast<std::size_t>(body)];
  if (!b.fem && !b.shell && !contains(b.geometry, point))
    throw std::invalid_argument("grab: the point lies outside body '" + b.name + "'");
  Grab g;
  g.point = skin_points(m_model, body, {point});  // FEM: std::invalid_argument outside the mesh
  g.target = target;
  g.stiffness = stiffness;
  const int id = m_next_grab++;
  m_grabs.emplace(id, std::move(g));
  rebuild_grabs();
  return id;
}

void Session::move_grab(int id, const Vec3& target) {
  if (!target.allFinite()) throw std::invalid_argument("move_grab: the target must be finite");
  auto it = m_grabs.find(id);
  if (it == m_grabs.end()) throw std::invalid_argument("move_grab: no grab has id " + std::to_string(id));
  it->second.target = target;
  m_model.grabs.target[static_cast<std::size_t>(std::distance(m_grabs.begin(), it))] = target;
}

void Session::release(int id) {
  if (m_grabs.erase(id) == 0) throw std::invalid_argument("release: no grab has id " + std::to_string(id));
  rebuild_grabs();
}

double Session::default_grab_stiffness(int body) const {
  check_index(body, m_model.bodies.size(), "body");
  const Body& b = m_model.bodies[static_cast<std::size_t>(body)];
  return 0.1 * p_wave_modulus(*b.law) * b.characteristic_length;
}

void Session::rebuild_grabs() {
  GrabSprings springs;
  for (const auto& [id, g] : m_grabs) {
    append_point(g.point, 0, springs.points);
    springs.target.push_back(g.target);
    springs.stiffness.push_back(g.stiffness);
  }
  m_model.grabs = std::move(springs);
  m_integrator.reset();  // the next step builds one on the new potentials
}

}  // namespace fascia
