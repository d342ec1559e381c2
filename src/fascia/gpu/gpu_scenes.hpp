#pragma once
/// @file
/// The beam of the paper's Table 3 for the CUDA backend's tests and benchmark: 16 x 0.5 x 0.5 m,
/// steel-like (E = 200 GPa, nu = 0.3, 7800 kg/m^3), 8 x 3 x 3 = 72 frames, Shepard weights on the
/// 4 nearest frames, per_cell^3 Gauss points in each of the 7 x 2 x 2 cells (28 p^3 points),
/// clamped at x = 0 under gravity; one linearised implicit Euler step per step with
/// matrix-free CG, no enhanced strain and no gauge stabilisation (the backend's model class).

#include <stdexcept>
#include <vector>

#include "fascia/model/body_builder.hpp"
#include "fascia/scene/scene_spec.hpp"
#include "fascia/sim/build_model.hpp"

namespace fascia::gpu {

inline SceneSpec table3_beam_spec(int per_cell, int cg_iterations = 60) {
  SceneSpec spec;
  spec.file = "gpu_table3_beam";
  spec.gravity = Vec3(0.0, 0.0, -9.81);
  BodySpec b;
  b.name = "beam";
  b.geometry = BoxShape{Vec3(0.0, -0.25, -0.25), Vec3(16.0, 0.25, 0.25)};
  b.frames.grid = {8, 3, 3};
  b.integration.per_cell = per_cell;
  b.shape_function = "shepard";
  b.neighbours = 4;
  b.material.law = "stvk";
  b.material.young = 2e11;
  b.material.poisson = 0.3;
  b.density = 7800.0;
  b.gauge_stabilization = 0.0;
  b.enhanced_strain = false;
  spec.bodies.push_back(b);
  ConstraintSpec c;
  c.kind = ConstraintSpec::Kind::Fix;
  c.body = "beam";
  c.region.kind = RegionSpec::Kind::Box;
  c.region.min = Vec3(-0.01, -1.0, -1.0);
  c.region.max = Vec3(0.01, 1.0, 1.0);
  spec.constraints.push_back(c);
  spec.solver.kind = SolverSpec::Kind::ImplicitEuler;
  spec.solver.dt = 0.01;
  spec.solver.steps = 1000;
  spec.solver.max_iterations = 1;
  spec.solver.linear_solver = "cg_matrix_free";
  spec.solver.linear_max_iterations = cg_iterations;
  spec.solver.linear_tolerance = 1e-12;
  return spec;
}

/// The Table 3 beam model with 28 p^3 integration points. The scene path allows per_cell <= 10
/// (Gauss-Legendre); beyond (p = 33 gives the 10^6 points of the benchmark) the points are
/// replaced by a uniform p x p x p midpoint grid in each cell, equal volumes, skinned by the
/// body's Shepard weights, and the frame inertia is recomputed.
inline Model table3_beam_model(int per_cell, int cg_iterations = 60) {
  if (per_cell < 1) throw std::invalid_argument("table3_beam_model: per_cell must be >= 1");
  if (per_cell <= 10) return build_model(table3_beam_spec(per_cell, cg_iterations));
  Model model = build_model(table3_beam_spec(2, cg_iterations));
  const int cells[3] = {7, 2, 2};
  const Vec3 lo(0.0, -0.25, -0.25), size(16.0, 0.5, 0.5);
  const double volume = size.prod() / (28.0 * per_cell * per_cell * per_cell);
  std::vector<Vec3> points;
  points.reserve(28 * static_cast<std::size_t>(per_cell) * per_cell * per_cell);
  const int n[3] = {cells[0] * per_cell, cells[1] * per_cell, cells[2] * per_cell};
  for (int i = 0; i < n[0]; ++i)
    for (int j = 0; j < n[1]; ++j)
      for (int k = 0; k < n[2]; ++k)
        points.push_back(lo + Vec3((i + 0.5) * size.x() / n[0], (j + 0.5) * size.y() / n[1], (k + 0.5) * size.z() / n[2]));
  const SkinningTable skin = skin_points(model, 0, points);
  IntegrationTable& t = model.bodies[0].points;
  static_cast<SkinningTable&>(t) = skin;
  t.volume.assign(points.size(), volume);
  compute_frame_inertia(model);
  return model;
}

}  // namespace fascia::gpu
