#pragma once
/// @file
/// The beam of the paper's Table 3 through the scene path, for the CUDA backend's tests (the
/// benchmark uses make_beam_benchmark of validate/benchmark_scenes.hpp, which builds any point
/// count): 16 x 0.5 x 0.5 m, steel-like (E = 200 GPa, nu = 0.3, 7800 kg/m^3), 8 x 3 x 3 = 72 frames, Shepard weights on the
/// 4 nearest frames, per_cell^3 Gauss points in each of the 7 x 2 x 2 cells (28 p^3 points),
/// clamped at x = 0 under gravity; one linearised implicit Euler step per step with
/// matrix-free CG, no enhanced strain and no gauge stabilisation (the backend's model class).

#include "fascia/scene/scene_spec.hpp"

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
  b.shape_function = ShapeFunctionKind::Shepard;
  b.neighbours = 4;
  b.material.law = "stvk";
  b.material.young = 2e11;
  b.material.poisson = 0.3;
  b.density = 7800.0;
  b.gauge_stabilization = 0.0;
  b.enhanced_strain = false;
  spec.bodies.push_back(b);
  ConstraintSpec c;
  c.kind = ConstraintKind::Fix;
  c.body = "beam";
  c.region.kind = RegionSpec::Kind::Box;
  c.region.min = Vec3(-0.01, -1.0, -1.0);
  c.region.max = Vec3(0.01, 1.0, 1.0);
  spec.constraints.push_back(c);
  spec.solver.kind = SolverKind::ImplicitEuler;
  spec.solver.dt = 0.01;
  spec.solver.steps = 1000;
  spec.solver.max_iterations = 1;
  spec.solver.linear_solver = LinearSolverKind::CgMatrixFree;
  spec.solver.linear_max_iterations = cg_iterations;
  spec.solver.linear_tolerance = 1e-12;
  return spec;
}

}  // namespace fascia::gpu
