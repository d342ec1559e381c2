#pragma once
/// @file
/// A simulation driven step by step, and steered while it runs: what the Python module and a
/// live viewer hold. It advances the same integrators as `run_simulation` (sim/simulation.hpp),
/// so `step(n)` in pieces gives the states, probes and summary of one `fascia run` of the scene.
///
/// Steering acts on the model between steps: the scene's loads (set or scaled), gravity, the
/// motion of a prescribed region, and springs that grab material points (Model::grabs). A spring
/// added or removed rebuilds the integrator on the new potentials (its stencil joins the
/// pattern); a target moved does not.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "fascia/model/model.hpp"
#include "fascia/model/state.hpp"
#include "fascia/sim/simulation.hpp"
#include "fascia/solve/solve_report.hpp"

namespace fascia {

class ImplicitEuler;

class Session {
 public:
  /// The session steers `model` (it must outlive the session); the scene's loads, constraints and
  /// gravity as they are now are what reset() restores.
  explicit Session(Model& model);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  const Model& model() const { return m_model; }
  const State& state() const { return m_state; }
  RunStatus status() const { return m_status; }

  /// `count` implicit Euler steps of the scene's dt (dynamic scenes only; it may go on past the
  /// scene's `steps`). Stops at a divergence (status Diverged, the state the last good one) or when
  /// the monitor throws SolveInterrupted (status Interrupted). Returns the status.
  RunStatus step(int count, const NewtonMonitor& monitor = {});
  /// Static equilibrium under the loads as they are now, through the scene's load steps, from
  /// the current state (as `fascia run` does for a static scene, from rest).
  RunStatus solve_static(const NewtonMonitor& monitor = {});
  /// Back to the rest state with the scene's loads, constraints and gravity, and no spring.
  void reset();

  /// Everything summary.json holds, at the current state (energies evaluated now). Its histories
  /// (probes, reactions, step reports, residuals) keep the last history_limit() steps: all of a
  /// run of the scene's length, and a window of them when a session runs on (so that memory
  /// stays bounded however long it runs).
  RunResult result() const;
  std::size_t history_limit() const;
  static constexpr int kMinHistory = 1000;

  // ---- Steering -----------------------------------------------------------------------------
  /// Scene load `load` (index in the scene's `loads`), a force (`region` or `point` loads):
  /// its total force becomes `force`. std::invalid_argument for another kind or a bad index.
  void set_load_force(int load, const Vec3& force);
  /// Scene load `load` of any kind scaled by `factor` from its value in the scene.
  void scale_load(int load, double factor);
  void set_gravity(const Vec3& gravity);
  /// Constraint `constraint` (index in the scene's `constraints`, a `fix` or `translate`) moves its
  /// held DOF to rest + `translation` from the next step on, without a ramp.
  void move_constraint(int constraint, const Vec3& translation);
  /// A spring of `stiffness` (N/m) from the material point at rest position `point` of body
  /// `body` to `target`; returns its id. std::invalid_argument if the point lies outside the body.
  int grab(int body, const Vec3& point, const Vec3& target, double stiffness);
  void move_grab(int id, const Vec3& target);
  void release(int id);
  /// A stiffness that moves body `body` visibly but gently: its Young's modulus times its size
  /// (N/m), a tenth of it (a 1 % stretch of the body for a pull of its size).
  double default_grab_stiffness(int body) const;

 private:
  struct SceneValues {
    std::vector<PointForce> point_forces;
    std::vector<FrameForce> frame_forces;
    std::vector<Constraint> constraints;
    Vec3 gravity = Vec3::Zero();
  };
  /// A spring as the user made it; Model::grabs is rebuilt from these, in id order.
  struct Grab {
    SkinningTable point;
    Vec3 target = Vec3::Zero();
    double stiffness = 0.0;
  };

  const SceneLoad& scene_load(int load) const;
  /// Model::grabs from m_grabs, and a new integrator on the model's potentials.
  void rebuild_grabs();
  void sample(int step, double at, const VecX* support);
  void trim_history();

  Model& m_model;
  SceneValues m_scene;
  State m_state;
  RunStatus m_status = RunStatus::Running;
  SolveReport m_report;
  std::vector<StepSample> m_history;
  std::unique_ptr<ImplicitEuler> m_integrator;  ///< built on the first step
  VecX m_support;
  double m_wall_s = 0.0;
  std::map<int, Grab> m_grabs;
  int m_next_grab = 1;
};

}  // namespace fascia
