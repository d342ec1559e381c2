#pragma once
/// @file
/// Thin-structure validation cases (SPEC section 6, "Thin structures"; issue 3): a square plate
/// under its own weight against Kirchhoff plate theory, a rod cantilever under a tip force
/// against Euler-Bernoulli, and a rod twisted at one end against Saint-Venant torsion. Each case
/// builds its scene (YAML text, then SceneSpec through the loader) from a few parameters, runs it,
/// and returns the measured value beside the theory. With `through_thickness` / `section_rings`
/// 0 the points lie on the mid-surface or the axis only (the paper), which misses the thickness.

#include <string>

#include "fascia/scene/scene_spec.hpp"

namespace fascia {

/// What a case measured and what theory says (same unit).
struct ThinCaseResult {
  double measured = 0.0;
  double theory = 0.0;
  bool converged = false;
  int frames = 0;
  int points = 0;
  std::string message;  ///< the solver's message when not converged
  /// measured / theory - 1.
  double relative_error() const { return measured / theory - 1.0; }
};

/// Square plate [0, a]^2 through the origin normal to a world axis (default z), thickness h,
/// loaded by its own weight q = rho h g along minus the normal.
struct PlateCase {
  int normal_axis = 2;        ///< 0, 1 or 2: the sheet's normal
  double side = 1.0;          ///< a (m)
  double thickness = 0.01;    ///< h (m)
  double young = 200.0e9;     ///< Pa
  double poisson = 0.3;
  double density = 7800.0;    ///< kg/m^3
  double gravity = 9.81;      ///< m/s^2
  int frames = 31;            ///< frames per side
  int per_cell = 1;           ///< in-plane Gauss points per cell axis
  int through_thickness = 2;  ///< 0: mid-surface points only
  bool clamped = true;        ///< edges clamped (all DOF); false: simply supported (translations)
  std::string shape_function = "trilinear";
};

/// Kirchhoff centre deflection \f$w = \alpha\, q a^4 / D\f$, \f$D = E h^3 / (12 (1 - \nu^2))\f$, with
/// \f$\alpha = 0.0012653\f$ (clamped edges) or 0.0040624 (simply supported) (Timoshenko and
/// Woinowsky-Krieger, tables 35 and 8).
double kirchhoff_centre_deflection(const PlateCase& c);
std::string plate_yaml(const PlateCase& c);
SceneSpec plate_scene(const PlateCase& c);
/// Centre deflection (along minus the normal) against kirchhoff_centre_deflection.
ThinCaseResult run_plate(const PlateCase& c);

/// Rod from the origin along `direction` (default +x), circular section of the given area,
/// clamped at the origin.
struct RodCase {
  Vec3 direction = Vec3::UnitX();  ///< unit vector along the rod
  double length = 1.0;       ///< L (m)
  double area = 3.14159265358979e-4;  ///< A (m^2): radius 0.01 m
  double young = 200.0e9;    ///< Pa
  double poisson = 0.3;
  int frames = 21;
  int per_cell = 1;          ///< Gauss points per cell along the axis
  int section_rings = 1;     ///< 0: axis points only
  int section_angles = 4;
  double tip_force = 1.0;    ///< cantilever: force at the tip, across the rod (N; see load_direction)
  double twist = 1e-3;       ///< torsion: angle (rad) turned at the far end about `direction`
  std::string shape_function = "trilinear";
};

/// Direction of the cantilever's tip force: -z made orthogonal to the rod (-y for a rod along z).
Vec3 load_direction(const RodCase& c);
/// Euler-Bernoulli tip deflection \f$P L^3 / (3 E I)\f$, \f$I = \pi r^4 / 4\f$, \f$A = \pi r^2\f$.
double euler_bernoulli_tip_deflection(const RodCase& c);
/// Saint-Venant torque \f$T = G J \varphi / L\f$, \f$J = \pi r^4 / 2\f$, \f$G = E / (2 (1 + \nu))\f$.
double saint_venant_torque(const RodCase& c);
std::string rod_cantilever_yaml(const RodCase& c);
std::string rod_torsion_yaml(const RodCase& c);
SceneSpec rod_cantilever_scene(const RodCase& c);
SceneSpec rod_torsion_scene(const RodCase& c);
/// Tip deflection along load_direction against euler_bernoulli_tip_deflection.
ThinCaseResult run_rod_cantilever(const RodCase& c);
/// Reaction torque about the rod's direction at the turned end against saint_venant_torque.
ThinCaseResult run_rod_torsion(const RodCase& c);

}  // namespace fascia
