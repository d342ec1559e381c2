#include "fascia/validate/thin_structure_cases.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include "fascia/scene/scene_loader.hpp"
#include "fascia/builders/build_model.hpp"
#include "fascia/sim/simulation.hpp"

namespace fascia {
namespace {

/// Kirchhoff coefficients of the centre deflection of a uniformly loaded square plate (series
/// solutions; Timoshenko and Woinowsky-Krieger round them to 0.00126 and 0.00406).
constexpr double kClampedCoefficient = 0.0012653;
constexpr double kSimplySupportedCoefficient = 0.0040624;
/// Region half-width that selects the frames of an edge or an end (m, relative to the size).
constexpr double kSelectionMargin = 1e-6;

std::ostringstream precise_stream() {
  std::ostringstream s;
  s.precision(17);
  return s;
}

double section_radius_of(const RodCase& c) { return std::sqrt(c.area / std::numbers::pi); }

/// The `integration:` map of a rod.
std::string rod_integration(const RodCase& c) {
  std::ostringstream s;
  s << "{per_cell: " << c.per_cell;
  if (c.section_rings > 0) s << ", section_rings: " << c.section_rings << ", section_angles: " << c.section_angles;
  s << "}";
  return s.str();
}

std::string vec_text(const Vec3& v) {
  std::ostringstream o = precise_stream();
  o << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
  return o.str();
}

Vec3 rod_tip(const RodCase& c) { return c.length * c.direction.normalized(); }

/// A sphere region around a rod end that holds its end frame only.
std::string end_region(const RodCase& c, const Vec3& at) {
  std::ostringstream s = precise_stream();
  s << "{sphere: {center: " << vec_text(at) << ", radius: " << kSelectionMargin * c.length << "}}";
  return s.str();
}

/// The rod body and the clamp at the origin, shared by both rod cases.
std::string rod_body_yaml(const RodCase& c) {
  std::ostringstream s = precise_stream();
  s << "bodies:\n"
    << "  - name: rod\n"
    << "    geometry: {rod: {from: [0, 0, 0], to: " << vec_text(rod_tip(c)) << ", area: " << c.area << "}}\n"
    << "    frames: {grid: [" << c.frames << "]}\n"
    << "    integration: " << rod_integration(c) << "\n"
    << "    shape_function: " << c.shape_function << "\n"
    << "    material: {law: stvk, young: " << c.young << ", poisson: " << c.poisson << "}\n"
    << "    density: 1000\n"
    << "constraints:\n"
    << "  - {body: rod, region: " << end_region(c, Vec3::Zero()) << ", fix: all}\n";
  return s.str();
}

/// What a case measures from its run.
enum class Measure { ProbeDeflection, TurnedEndTorque };

/// Runs the scene; the measured value is the first probe's displacement or the reaction torque
/// of the second constraint (the turned end), along `direction`.
ThinCaseResult run_case(const SceneSpec& spec, Measure measure, const Vec3& direction) {
  const Model model = build_model(spec);
  const RunResult r = run_simulation(model);
  ThinCaseResult out;
  out.converged = r.report.converged;
  out.message = r.report.message;
  out.frames = model.frame_count();
  for (const Body& b : model.bodies) out.points += b.points.size();
  out.measured = measure == Measure::ProbeDeflection ? r.probes.at(0).displacement.dot(direction)
                                                     : r.reactions.at(1).torque.dot(direction);
  return out;
}

}  // namespace

double kirchhoff_centre_deflection(const PlateCase& c) {
  const double D = c.young * std::pow(c.thickness, 3) / (12.0 * (1.0 - c.poisson * c.poisson));
  const double q = c.density * c.thickness * c.gravity;
  return (c.clamped ? kClampedCoefficient : kSimplySupportedCoefficient) * q * std::pow(c.side, 4) / D;
}

std::string plate_yaml(const PlateCase& c) {
  std::ostringstream s = precise_stream();
  const int n = c.normal_axis, a0 = n == 0 ? 1 : 0, a1 = n == 2 ? 1 : 2;  // in-plane axes, increasing
  const double a = c.side, m = kSelectionMargin * c.side;
  const auto vec = [](const Vec3& v) {
    std::ostringstream o = precise_stream();
    o << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
    return o.str();
  };
  Vec3 corner = Vec3::Zero();
  corner[a0] = corner[a1] = a;
  s << "gravity: " << vec(-c.gravity * Vec3::Unit(n)) << "\n"
    << "bodies:\n"
    << "  - name: plate\n"
    << "    geometry: {sheet: {min: [0, 0, 0], max: " << vec(corner) << ", thickness: " << c.thickness << "}}\n"
    << "    frames: {grid: [" << c.frames << ", " << c.frames << "]}\n"
    << "    integration: {per_cell: " << c.per_cell;
  if (c.through_thickness > 0) s << ", through_thickness: " << c.through_thickness;
  s << "}\n"
    << "    shape_function: " << c.shape_function << "\n"
    << "    material: {law: stvk, young: " << c.young << ", poisson: " << c.poisson << "}\n"
    << "    density: " << c.density << "\n"
    << "constraints:\n";
  const std::string hold = c.clamped ? "fix: all" : "fix: [x, y, z]";
  // The four edges: a0 = 0, a0 = a, then a1 = 0, a1 = a without the corners (each frame is held
  // by one constraint, so the reactions sum to the load).
  for (int axis : {a0, a1})
    for (double at : {0.0, a}) {
      Vec3 lo = Vec3::Constant(-1.0), hi = Vec3::Constant(a + 1.0);
      if (axis == a1) {
        lo[a0] = m;
        hi[a0] = a - m;
      }
      lo[axis] = at - m;
      hi[axis] = at + m;
      s << "  - {body: plate, region: {box: {min: " << vec(lo) << ", max: " << vec(hi) << "}}, " << hold << "}\n";
    }
  Vec3 centre = 0.5 * corner;
  s << "solver: {kind: static, tolerance: 1.0e-10}\n"
    << "probes:\n"
    << "  - {name: centre, body: plate, point: " << vec(centre) << "}\n";
  return s.str();
}

SceneSpec plate_scene(const PlateCase& c) { return load_scene_from_string(plate_yaml(c), "plate.yaml"); }

ThinCaseResult run_plate(const PlateCase& c) {
  ThinCaseResult r = run_case(plate_scene(c), Measure::ProbeDeflection, -Vec3::Unit(c.normal_axis));
  r.theory = kirchhoff_centre_deflection(c);
  return r;
}

double euler_bernoulli_tip_deflection(const RodCase& c) {
  const double r = section_radius_of(c);
  const double I = std::numbers::pi * std::pow(r, 4) / 4.0;
  return c.tip_force * std::pow(c.length, 3) / (3.0 * c.young * I);
}

double saint_venant_torque(const RodCase& c) {
  const double r = section_radius_of(c);
  const double J = std::numbers::pi * std::pow(r, 4) / 2.0;
  const double G = c.young / (2.0 * (1.0 + c.poisson));
  return G * J * c.twist / c.length;
}

Vec3 load_direction(const RodCase& c) {
  const Vec3 e = c.direction.normalized();
  const Vec3 down = -Vec3::UnitZ() + e.z() * e;  // -z without its component along the rod
  return down.norm() > 1e-6 ? down.normalized() : Vec3(-Vec3::UnitY());
}

std::string rod_cantilever_yaml(const RodCase& c) {
  std::ostringstream s = precise_stream();
  s << rod_body_yaml(c)
    << "loads:\n"
    << "  - {body: rod, point: " << vec_text(rod_tip(c)) << ", force: " << vec_text(c.tip_force * load_direction(c)) << "}\n"
    << "solver: {kind: static, tolerance: 1.0e-10}\n"
    << "probes:\n"
    << "  - {name: tip, body: rod, point: " << vec_text(rod_tip(c)) << "}\n";
  return s.str();
}

std::string rod_torsion_yaml(const RodCase& c) {
  std::ostringstream s = precise_stream();
  s << rod_body_yaml(c)
    << "  - body: rod\n"
    << "    region: " << end_region(c, rod_tip(c)) << "\n"
    << "    rotate: {axis: " << vec_text(c.direction.normalized()) << ", angle_deg: " << c.twist * 180.0 / std::numbers::pi
    << ", center: " << vec_text(rod_tip(c)) << "}\n"
    << "solver: {kind: static, tolerance: 1.0e-10}\n";
  return s.str();
}

SceneSpec rod_cantilever_scene(const RodCase& c) {
  return load_scene_from_string(rod_cantilever_yaml(c), "rod_cantilever.yaml");
}

SceneSpec rod_torsion_scene(const RodCase& c) { return load_scene_from_string(rod_torsion_yaml(c), "rod_torsion.yaml"); }

ThinCaseResult run_rod_cantilever(const RodCase& c) {
  ThinCaseResult r = run_case(rod_cantilever_scene(c), Measure::ProbeDeflection, load_direction(c));
  r.theory = euler_bernoulli_tip_deflection(c);
  return r;
}

ThinCaseResult run_rod_torsion(const RodCase& c) {
  ThinCaseResult r = run_case(rod_torsion_scene(c), Measure::TurnedEndTorque, c.direction.normalized());
  r.theory = saint_venant_torque(c);
  return r;
}

}  // namespace fascia
