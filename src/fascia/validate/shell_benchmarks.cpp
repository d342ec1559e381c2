#include "fascia/validate/shell_benchmarks.hpp"

#include <chrono>
#include <cmath>
#include <numbers>

#include "fascia/builders/shell_builder.hpp"
#include "fascia/builders/build_model.hpp"
#include "fascia/sim/simulation.hpp"

namespace fascia::validate {

namespace {

constexpr double kPlateSide = 1.0, kPlateThickness = 0.01, kPlateYoung = 1e9, kPlatePoisson = 0.3, kPressure = 1.0;
constexpr double kClampedCoefficient = 0.00126532, kSimplySupportedCoefficient = 0.00406235;

constexpr double kRoofRadius = 25.0, kRoofLength = 50.0, kRoofThickness = 0.25, kRoofYoung = 4.32e8;
constexpr double kRoofHalfAngleDeg = 40.0, kRoofWeight = 90.0, kRoofReference = 0.3024;
/// The references are linear: the roof carries this fraction of its weight and the deflection is
/// scaled back (measured at 8 x 8: the nonlinear solve at the full weight is 15 % stiffer,
/// 0.2240 against 0.2642, since w / t = 1.2).
constexpr double kRoofLoadScale = 1e-3;
/// Newton tolerance of the benchmarks (relative residual): above the round-off floor of the
/// finest meshes (measured 2e-7 on the 16 x 16 roof at 1/1000 of its weight), far below the
/// discretisation errors compared.
constexpr double kBenchmarkNewtonTolerance = 1e-6;

RegionSpec box(const Vec3& lo, const Vec3& hi) {
  RegionSpec r;
  r.kind = RegionSpec::Kind::Box;
  r.min = lo;
  r.max = hi;
  return r;
}

ConstraintSpec fix(const std::string& body, const RegionSpec& region, std::array<bool, 6> dofs) {
  ConstraintSpec c;
  c.kind = ConstraintKind::Fix;
  c.body = body;
  c.region = region;
  c.dofs = dofs;
  return c;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

SceneSpec shell_plate_scene(int n, PlateSupport support) {
  SceneSpec spec;
  spec.file = "shell_plate";
  BodySpec b;
  b.name = "plate";
  b.model = BodyModel::Shell;
  b.thickness = kPlateThickness;
  SheetShape sheet;
  sheet.min = Vec3::Zero();
  sheet.max = Vec3(kPlateSide, kPlateSide, 0.0);
  sheet.thickness = kPlateThickness;
  b.geometry = sheet;
  b.mesh.grid = {n, n, 0};
  b.material.young = kPlateYoung;
  b.material.poisson = kPlatePoisson;
  b.density = 1000.0;
  spec.bodies.push_back(b);
  const std::array<bool, 6> dofs = support == PlateSupport::Clamped ? std::array<bool, 6>{true, true, true, true, true, true}
                                                                   : std::array<bool, 6>{true, true, true, false, false, false};
  const double a = kPlateSide, e = 1e-9;
  spec.constraints.push_back(fix("plate", box(Vec3(-e, -e, -e), Vec3(e, a + e, e)), dofs));
  spec.constraints.push_back(fix("plate", box(Vec3(a - e, -e, -e), Vec3(a + e, a + e, e)), dofs));
  spec.constraints.push_back(fix("plate", box(Vec3(-e, -e, -e), Vec3(a + e, e, e)), dofs));
  spec.constraints.push_back(fix("plate", box(Vec3(-e, a - e, -e), Vec3(a + e, a + e, e)), dofs));
  LoadSpec load;
  load.kind = LoadKind::Pressure;
  load.body = "plate";
  load.pressure = kPressure;
  spec.loads.push_back(load);
  ProbeSpec probe;
  probe.kind = ProbeKind::Frame;
  probe.name = "center";
  probe.body = "plate";
  probe.position = Vec3(0.5 * a, 0.5 * a, 0.0);
  spec.probes.push_back(probe);
  spec.solver.tolerance = kBenchmarkNewtonTolerance;
  return spec;
}

ShellBenchmarkResult shell_plate(int n, PlateSupport support) {
  const auto t0 = std::chrono::steady_clock::now();
  const Model model = build_model(shell_plate_scene(n, support));
  const RunResult run = run_simulation(model);
  ShellBenchmarkResult r;
  r.converged = run.report.converged;
  r.value = run.probes.at(0).displacement.z();
  const double D = kPlateYoung * std::pow(kPlateThickness, 3) / (12.0 * (1.0 - kPlatePoisson * kPlatePoisson));
  const double c = support == PlateSupport::Clamped ? kClampedCoefficient : kSimplySupportedCoefficient;
  r.reference = c * kPressure * std::pow(kPlateSide, 4) / D;
  r.dofs = model.dof_count();
  r.elements = 2 * n * n;
  r.wall_s = seconds_since(t0);
  return r;
}

ShellMesh mapped_grid_shell_mesh(int n, const std::function<Vec3(int i, int j)>& position) {
  ShellMesh mesh;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) mesh.nodes.push_back(position(i, j));
  const auto id = [n](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      mesh.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      mesh.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return mesh;
}

Model scordelis_lo_model(int n) {
  const double phi_max = kRoofHalfAngleDeg * std::numbers::pi / 180.0;
  ShellMesh mesh = mapped_grid_shell_mesh(n, [&](int i, int j) {
    const double x = 0.5 * kRoofLength * i / n, phi = phi_max * j / n;
    return Vec3(x, kRoofRadius * std::sin(phi), kRoofRadius * std::cos(phi));
  });
  const auto id = [n](int i, int j) { return j * (n + 1) + i; };
  ShellMaterial material;
  material.young = kRoofYoung;
  material.poisson = 0.0;
  material.thickness = kRoofThickness;
  Model model;
  model.gravity = Vec3(0.0, 0.0, -kRoofLoadScale);
  BoxShape bounds;
  bounds.min = Vec3(0.0, 0.0, kRoofRadius * std::cos(phi_max));
  bounds.max = Vec3(0.5 * kRoofLength, kRoofRadius * std::sin(phi_max), kRoofRadius);
  const int body = add_shell_body(model, "roof", bounds, make_shell_body(std::move(mesh), material, kRoofWeight / kRoofThickness));
  const auto constrain = [&](auto select, std::array<bool, 6> dofs) {
    Constraint c;
    c.body = body;
    c.dofs = dofs;
    for (int f = 0; f < model.frame_count(); ++f)
      if (select(model.rest_position[f])) c.frames.push_back(f);
    model.constraints.push_back(c);
  };
  const double tol = 1e-9 * kRoofLength;
  constrain([&](const Vec3& x) { return std::abs(x.x()) < tol; }, {false, true, true, false, false, false});
  constrain([&](const Vec3& x) { return std::abs(x.x() - 0.5 * kRoofLength) < tol; }, {true, false, false, false, true, true});
  constrain([&](const Vec3& x) { return std::abs(x.y()) < tol; }, {false, true, false, true, false, true});
  Probe p;
  p.kind = ProbeKind::Frame;
  p.name = "free_edge_mid";
  p.body = body;
  p.frame = id(n, n);
  model.probes.push_back(p);
  model.solver.tolerance = kBenchmarkNewtonTolerance;
  return model;
}

ShellBenchmarkResult scordelis_lo(int n) {
  const auto t0 = std::chrono::steady_clock::now();
  const Model model = scordelis_lo_model(n);
  const RunResult run = run_simulation(model);
  ShellBenchmarkResult r;
  r.converged = run.report.converged;
  r.value = -run.probes.at(0).displacement.z() / kRoofLoadScale;
  r.reference = kRoofReference;
  r.dofs = model.dof_count();
  r.elements = 2 * n * n;
  r.wall_s = seconds_since(t0);
  return r;
}

}  // namespace fascia::validate
