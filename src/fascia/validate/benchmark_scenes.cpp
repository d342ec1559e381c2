#include "fascia/validate/benchmark_scenes.hpp"

#include <cmath>
#include <stdexcept>

#include "fascia/builders/body_builder.hpp"
#include "fascia/shape/shape_factory.hpp"

namespace fascia {

namespace {

constexpr double kLength = 16.0, kSide = 1.0, kMass = 5.0, kYoung = 40000.0, kPoisson = 0.3;

std::vector<Vec3> grid_frames(const std::array<int, 3>& n) {
  std::vector<Vec3> frames;
  const Vec3 size(kLength, kSide, kSide), lo(0.0, -0.5 * kSide, -0.5 * kSide);
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i)
        frames.push_back(lo + Vec3(size.x() * i / (n[0] - 1), size.y() * j / (n[1] - 1), size.z() * k / (n[2] - 1)));
  return frames;
}

std::vector<QuadraturePoint> lattice_points(const std::array<int, 3>& n) {
  const Vec3 h(kLength / n[0], kSide / n[1], kSide / n[2]), lo(0.0, -0.5 * kSide, -0.5 * kSide);
  std::vector<QuadraturePoint> points;
  points.reserve(static_cast<std::size_t>(n[0]) * n[1] * n[2]);
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i)
        points.push_back({lo + Vec3((i + 0.5) * h.x(), (j + 0.5) * h.y(), (k + 0.5) * h.z()), h.prod(), -1});
  return points;
}

}  // namespace

std::array<int, 3> beam_point_lattice(int points) {
  if (points < 1) throw std::invalid_argument("beam benchmark: at least one integration point");
  const double aspect = kLength / kSide;
  const int m = std::max(1, static_cast<int>(std::lround(std::cbrt(points / aspect))));
  const int nx = std::max(1, static_cast<int>(std::lround(static_cast<double>(points) / (m * m))));
  return {nx, m, m};
}

Model make_beam_benchmark(const BeamBenchmark& c) {
  for (int a = 0; a < 3; ++a)
    if (c.frames[a] < 2) throw std::invalid_argument("beam benchmark: at least 2 frames per axis");
  Model model;
  model.gravity = Vec3(0.0, 0.0, -9.81);
  BodyDefinition d;
  d.name = "beam";
  d.geometry = BoxShape{Vec3(0.0, -0.5 * kSide, -0.5 * kSide), Vec3(kLength, 0.5 * kSide, 0.5 * kSide)};
  d.frame_positions = grid_frames(c.frames);
  RadialOptions radial;
  radial.neighbours = c.neighbours;
  d.shape = make_shepard(d.frame_positions, radial);
  d.points = lattice_points(beam_point_lattice(c.points));
  d.law = std::make_shared<SaintVenantKirchhoff>(kYoung, kPoisson);
  d.density = kMass / (kLength * kSide * kSide);
  d.gauge_stabilization = c.gauge_stabilization;
  add_body(model, d);
  compute_frame_inertia(model);

  Constraint clamp;
  for (int i = 0; i < model.frame_count(); ++i)
    if (model.rest_position[i].x() < 1e-9) clamp.frames.push_back(i);
  model.constraints.push_back(clamp);

  SolverOptions& s = model.solver;
  s.kind = SolverKind::ImplicitEuler;
  s.dt = 0.01;
  s.steps = 1;
  s.max_iterations = 1;
  s.linear_solver = c.linear_solver;
  s.linear_max_iterations = c.cg_iterations;
  s.linear_tolerance = 1e-300;  // never stop early: exactly cg_iterations
  s.geometric_stiffness = c.geometric_stiffness;
  return model;
}

}  // namespace fascia
