#pragma once
/// @file
/// Shell benchmarks (shared by tests/shell and the validate cases):
/// - a square plate (a = 1 m, t = 1 cm, E = 1 GPa, nu = 0.3) under a uniform pressure q = 1 Pa,
///   clamped or simply supported (w = 0 on the edges, rotations free), against Kirchhoff plate
///   theory: \f$w_c = 0.00126532\, q a^4 / D\f$ (clamped), \f$0.00406235\, q a^4 / D\f$ (simply
///   supported), \f$D = E t^3 / (12 (1 - \nu^2))\f$. Built as a SceneSpec (the scene path of
///   `model: shell`, `loads: pressure`); the whole plate, n x n cells of two triangles.
/// - the Scordelis-Lo roof (MacNeal & Harder 1985): R = 25, L = 50, t = 0.25, E = 4.32e8, nu = 0,
///   80 degree arc, own weight 90 per unit area, ends on rigid diaphragms, free longitudinal
///   edges; vertical displacement at the midpoint of a free edge, reference 0.3024. Axis along x,
///   vertical z; one quarter (x in [0, L/2], arc angle in [0, 40 deg]) with symmetry conditions:
///   diaphragm x = 0: u_y = u_z = 0; x = L/2: u_x = 0, theta_y = theta_z = 0; crown y = 0:
///   u_y = 0, theta_x = theta_z = 0. n x n cells on the quarter. Solved at 1/1000 of the weight
///   (the reference is the linear solution; w / t = 1.2 at the full weight) and scaled back.

#include <functional>

#include "fascia/model/model.hpp"
#include "fascia/scene/scene_spec.hpp"
#include "fascia/shell/shell_mesh.hpp"

namespace fascia::validate {

struct ShellBenchmarkResult {
  double value = 0.0;      ///< measured (m)
  double reference = 0.0;  ///< theory / literature (m)
  int dofs = 0;
  int elements = 0;
  double wall_s = 0.0;
  bool converged = false;
  double error() const { return value / reference - 1.0; }
};

enum class PlateSupport { Clamped, SimplySupported };

/// The plate scene (n x n cells; the centre probe is named "center").
SceneSpec shell_plate_scene(int n, PlateSupport support);
ShellBenchmarkResult shell_plate(int n, PlateSupport support);

/// The (n + 1) x (n + 1) nodes position(i, j) (i fastest) of a mapped square, each cell split
/// along its (i, j)-(i + 1, j + 1) diagonal: the curved shell benchmarks' meshes.
ShellMesh mapped_grid_shell_mesh(int n, const std::function<Vec3(int i, int j)>& position);

/// The quarter Scordelis-Lo roof model (n x n cells, at 1/1000 of its weight), and its free-edge
/// midpoint deflection scaled to the full weight.
Model scordelis_lo_model(int n);
ShellBenchmarkResult scordelis_lo(int n);

}  // namespace fascia::validate
