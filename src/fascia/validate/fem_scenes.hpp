#pragma once
/// @file
/// FEM scenes built in code, for sweeps (the validation driver): a clamped box cantilever meshed
/// with hexahedra or tetrahedra, under its own weight and an optional tip force.

#include <array>
#include <string>

#include "fascia/scene/scene_spec.hpp"

namespace fascia {

/// Defaults: the figure-8 beam of the paper (16 x 1 x 1 m, 5 kg, E = 40 kPa, nu = 0.3, own
/// weight, clamped at x = 0), 16 x 1 x 1 corotational hexahedra, 20 load steps.
struct FemCantileverOptions {
  std::string model = "fem_hex";              ///< fem_hex | fem_tet (tets: 6 per grid cell)
  std::string formulation = "corotational";   ///< corotational | stvk
  std::array<int, 3> grid = {16, 1, 1};       ///< grid cells along x, y, z
  double length = 16.0;                       ///< along x (m); section centred on the x axis
  double width = 1.0;                         ///< along y (m)
  double height = 1.0;                        ///< along z (m)
  double young = 40000.0;                     ///< Pa
  double poisson = 0.3;
  double mass = 5.0;                          ///< kg
  double gravity = -9.81;                     ///< z (m/s^2)
  double tip_force = 0.0;                     ///< z force at the tip centre (N)
  int load_steps = 20;
  double tolerance = 1e-10;
  std::string linear_solver = "ldlt";
};

/// The scene as YAML (docs/scene-format.md); probe `tip` at the tip centre (length, 0, 0).
std::string fem_cantilever_yaml(const FemCantileverOptions& options);

/// The loaded scene (file name "fem_cantilever.yaml" in messages): pass it to build_model.
SceneSpec fem_cantilever_scene(const FemCantileverOptions& options);

}  // namespace fascia
