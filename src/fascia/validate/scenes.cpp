#include "fascia/validate/scenes.hpp"

#include <chrono>
#include <map>
#include <mutex>
#include <stdexcept>

#include "fascia/scene/scene_loader.hpp"
#include "fascia/builders/build_model.hpp"

namespace fascia::validate {

namespace {

SourceLocation here(const std::string& label, const std::string& key) {
  SourceLocation w;
  w.file = "validate:" + label;
  w.line = 0;
  w.key = key;
  return w;
}

RegionSpec slab_at_x(double x, double half_extent, const std::string& label) {
  RegionSpec r;
  r.kind = RegionSpec::Kind::Box;
  r.min = Vec3(x - 1e-3, -half_extent, -half_extent);
  r.max = Vec3(x + 1e-3, half_extent, half_extent);
  r.where = here(label, "constraints[0].region");
  return r;
}

}  // namespace

SceneSpec beam_scene(const BeamScene& beam, const std::string& label) {
  SceneSpec s;
  s.file = "validate:" + label;
  s.gravity = Vec3(0, 0, beam.gravity);
  BodySpec b;
  b.name = "beam";
  b.geometry = BoxShape{Vec3(0, -beam.width / 2, -beam.height / 2), Vec3(beam.length, beam.width / 2, beam.height / 2)};
  b.frames.grid = beam.grid;
  b.integration.per_cell = beam.per_cell;
  b.shape_function = shape_function_kind(beam.shape_function).value();  // a name, so cases label their tables by it
  b.material.young = beam.young;
  b.material.poisson = beam.poisson;
  b.mass = beam.mass;
  b.where = here(label, "bodies[0]");
  s.bodies.push_back(b);
  ConstraintSpec clamp;
  clamp.kind = ConstraintKind::Fix;
  clamp.body = "beam";
  clamp.region = slab_at_x(0.0, 2 * (beam.width + beam.height), label);
  clamp.where = here(label, "constraints[0]");
  s.constraints.push_back(clamp);
  ProbeSpec tip;
  tip.name = "tip";
  tip.body = "beam";
  tip.position = Vec3(beam.length, 0, 0);
  tip.where = here(label, "probes[0]");
  s.probes.push_back(tip);
  ProbeSpec end = tip;
  end.name = "end";
  end.kind = ProbeKind::Frame;
  end.where = here(label, "probes[1]");
  s.probes.push_back(end);
  s.solver.kind = SolverKind::Static;
  s.solver.load_steps = beam.load_steps;
  s.solver.max_iterations = beam.max_iterations;
  s.solver.tolerance = beam.tolerance;
  s.solver.linear_solver = beam.linear_solver;
  s.solver.geometric_stiffness = beam.geometric_stiffness;
  s.solver.where = here(label, "solver");
  return s;
}

BeamScene steel_cantilever(int nx, int ny, int nz) {
  BeamScene b;
  b.grid = {nx, ny, nz};
  return b;
}

BeamScene figure8_beam(int nx, int ny, int nz, const std::string& shape_function) {
  BeamScene b;
  b.length = 16.0;
  b.width = 1.0;
  b.height = 1.0;
  b.grid = {nx, ny, nz};
  b.shape_function = shape_function;
  b.young = 40000.0;
  b.poisson = 0.3;
  b.mass = 5.0;
  b.load_steps = 20;
  b.max_iterations = 30;
  return b;
}

SceneSpec load_example(const std::string& source_dir, const std::string& name) {
  return load_scene(source_dir + "/examples/" + name + ".yaml");
}

const ProbeResult& Measured::probe_result(const std::string& name) const {
  for (const ProbeResult& p : result.probes)
    if (p.name == name) return p;
  throw std::runtime_error("no probe named '" + name + "'");
}

Vec3 Measured::probe(const std::string& name) const { return probe_result(name).displacement; }

Measured run_scene_allow_divergence(const SceneSpec& spec) {
  const auto started = std::chrono::steady_clock::now();
  const Model model = build_model(spec);
  Measured m;
  m.result = run_simulation(model);
  m.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  m.dofs = model.reported_dof_count();  // 6 per frame, 3 per FEM node
  m.frames = model.frame_count();
  for (const Body& b : model.bodies) m.points += static_cast<int>(b.points.size());
  return m;
}

Measured run_scene(const SceneSpec& spec) {
  Measured m = run_scene_allow_divergence(spec);
  if (!m.result.report.converged)
    throw std::runtime_error(spec.file + ": the simulation did not converge: " + m.result.report.message);
  return m;
}

const Measured& run_scene_cached(const std::string& key, const SceneSpec& spec) {
  static std::mutex mutex;
  static std::map<std::string, Measured> cache;
  std::lock_guard<std::mutex> lock(mutex);
  auto it = cache.find(key);
  if (it == cache.end()) it = cache.emplace(key, run_scene(spec)).first;
  return it->second;
}

std::string grid_label(const std::array<int, 3>& grid) {
  std::string s = std::to_string(grid[0]);
  if (grid[1] > 0) s += " x " + std::to_string(grid[1]);
  if (grid[2] > 0) s += " x " + std::to_string(grid[2]);
  return s;
}

}  // namespace fascia::validate
