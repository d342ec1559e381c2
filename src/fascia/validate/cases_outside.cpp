/// @file
/// Beyond the paper: (a) the large-deflection cantilever under a dead tip load against the exact
/// elastica (elastica.hpp; Mattiasson 1981 tabulates it for P L^2 / EI = 1 to 10), with frames on a
/// slender beam and with CalculiX; (b) CalculiX (NLGEOM, C3D20R, Saint Venant-Kirchhoff as the
/// frames) as an outside reference for the figure 8 beam.

#include <chrono>
#include <cmath>
#include <optional>

#include "fascia/validate/calculix.hpp"
#include "fascia/validate/calculix_elastica.hpp"
#include "fascia/validate/elastica.hpp"
#include "fascia/validate/registry.hpp"
#include "fascia/validate/scenes.hpp"

namespace fascia::validate {

namespace {

/// Acceptance (issue 3): the elastica's tip within 1 % of the tabulated values; the figure 8
/// beam within 1 % of CalculiX.
constexpr double kElasticaTolerance = 0.01;
constexpr double kCalculixTolerance = 0.01;

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

/// The slender frame beam of the elastica case: L = 1 m, square h = 0.02 m, E = 1 MPa, nu = 0
/// (the elastica knows no Poisson effect; nu = 0 keeps the coarse section free of Poisson
/// stiffening, SPEC 6b item 3), massless, under a dead tip force P = k E I / L^2 along -z.
/// Gauge stabilisation of the elastica beam (scene key `gauge_stabilization`). At the default 1e-7
/// Newton stalls at k = 10 on 41 x 3 x 3 frames (tip rotation 82 degrees): gauge modes turned
/// unstable by the bending prestress make the path a saddle (docs/architecture.md). Measured on this
/// beam: 3e-7 converges at k = 10 (v/L +0.05 %); the stabilisation stiffens a slender beam, by
/// -0.45 % of v/L at k = 1 with 1e-6 and -4.2 % with 1e-5, against -0.03 % at 1e-7.
constexpr double kElasticaGaugeStabilization = 3e-7;

SceneSpec elastica_frames_scene(double k, const std::array<int, 3>& grid) {
  BeamScene beam;
  beam.length = 1.0;
  beam.width = beam.height = 0.02;
  beam.grid = grid;
  beam.young = 1e6;
  beam.poisson = 0.0;
  beam.mass = 1e-9;
  beam.gravity = 0.0;
  beam.load_steps = std::max(10, static_cast<int>(std::ceil(4 * k)));
  SceneSpec s = beam_scene(beam, "elastica_k" + std::to_string(static_cast<int>(k)));
  for (BodySpec& body : s.bodies) body.gauge_stabilization = kElasticaGaugeStabilization;
  LoadSpec load;
  load.kind = LoadKind::PointForce;
  load.body = "beam";
  load.point = Vec3(1.0, 0.0, 0.0);
  const double inertia = std::pow(0.02, 4) / 12.0;
  load.force = Vec3(0.0, 0.0, -k * beam.young * inertia);
  load.where.file = s.file;
  load.where.key = "loads[0]";
  s.loads.push_back(load);
  return s;
}

}  // namespace

CaseResult run_elastica_frames(const CaseContext& ctx) {
  CaseResult out;
  const std::array<int, 3> grid = ctx.quick ? std::array<int, 3>{21, 2, 2} : std::array<int, 3>{41, 3, 3};
  out.description =
      "A slender cantilever (L = 1 m, square section h = 0.02 m, E = 1 MPa, nu = 0) on " + grid_label(grid) +
      " trilinear frames (gauge_stabilization 3e-7: at the default 1e-7 Newton stalls at k = 10) under a dead "
      "tip force P = k E I / L^2 perpendicular to its axis, applied in 4 k load "
      "steps (at least 10), against the exact elastica (elliptic integrals, checked against Mattiasson 1981 to "
      "five digits): tip deflection v / L and shortening u / L at the material point (L, 0, 0). A 3D beam is "
      "not quite the elastica (it stretches and shears: relative corrections of order (h/L)^2, 1e-4 here).";
  Table t;
  t.header = {"k = P L^2 / EI", "v / L ours", "v / L exact", "error", "u / L ours", "u / L exact", "error",
              "Newton iterations", "wall (s)"};
  Series ours{"frames " + grid_label(grid), {}, {}, "o"}, exact{"elastica (exact)", {}, {}, "-"};
  const std::vector<double> loads = ctx.quick ? std::vector<double>{1.0, 10.0} : std::vector<double>{1.0, 2.0, 5.0, 10.0};
  for (double k : loads) {
    const auto started = std::chrono::steady_clock::now();
    std::optional<Measured> run;
    try {
      run = run_scene(elastica_frames_scene(k, grid));
    } catch (const std::exception& error) {
      // One load that does not converge must not hide the others: record it as a failed check.
      out.checks.push_back(condition_check("k = " + std::to_string(static_cast<int>(k)) + " converges (" +
                                           error.what() + ")", false));
      continue;
    }
    const Measured& m = *run;
    const double wall = seconds_since(started);
    const Vec3 tip = m.probe("tip");
    const ElasticaTip e = elastica_tip(k);
    const double v = -tip.z(), u = -tip.x();
    char ev[32], eu[32];
    std::snprintf(ev, sizeof ev, "%+.2f %%", 100.0 * (v - e.v_over_L) / e.v_over_L);
    std::snprintf(eu, sizeof eu, "%+.2f %%", 100.0 * (u - e.u_over_L) / e.u_over_L);
    t.add({Cell(k, "%.0f"), Cell(v, "%.5f"), Cell(e.v_over_L, "%.5f"), ev, Cell(u, "%.5f"), Cell(e.u_over_L, "%.5f"),
           eu, m.result.report.newton_iterations, Cell(wall, "%.1f")});
    out.checks.push_back(relative_check("v / L at k = " + std::to_string(static_cast<int>(k)), v, e.v_over_L,
                                        "elastica", kElasticaTolerance));
    out.checks.push_back(relative_check("u / L at k = " + std::to_string(static_cast<int>(k)), u, e.u_over_L,
                                        "elastica", kElasticaTolerance));
    ours.x.push_back(k);
    ours.y.push_back(v);
    out.dofs = m.dofs;
  }
  for (double k = 0.25; k <= 10.0 + 1e-9; k += 0.25) {
    exact.x.push_back(k);
    exact.y.push_back(elastica_tip(k).v_over_L);
  }
  out.tables.push_back(t);
  Plot p;
  p.file = "elastica.png";
  p.title = "Elastica: tip deflection against the load parameter";
  p.xlabel = "k = P L^2 / EI";
  p.ylabel = "v / L";
  p.series = {exact, ours};
  out.plots.push_back(p);
  return out;
}

CaseResult run_elastica_calculix(const CaseContext&) {
  CaseResult out;
  if (find_calculix().empty()) throw std::runtime_error("ccx (Debian package calculix-ccx) is not on PATH");
  out.description =
      "CalculiX (ccx, NLGEOM, C3D20R elements 100 x 2 x 2, L = 1 m, h = 0.01 m, nu = 0.3) under the same dead "
      "tip force, against the exact elastica: an outside check of the reference itself.";
  Table t;
  t.header = {"k", "v / L CalculiX", "v / L exact", "error", "u / L CalculiX", "u / L exact", "error", "ccx wall (s)"};
  for (double k : {1.0, 2.0, 5.0, 10.0}) {
    CalculixResult raw;
    const ElasticaTip c = calculix_elastica_tip(k, ElasticaBeam{}, CalculixOptions{}, &raw);
    const ElasticaTip e = elastica_tip(k);
    char ev[32], eu[32];
    std::snprintf(ev, sizeof ev, "%+.2f %%", 100.0 * (c.v_over_L - e.v_over_L) / e.v_over_L);
    std::snprintf(eu, sizeof eu, "%+.2f %%", 100.0 * (c.u_over_L - e.u_over_L) / e.u_over_L);
    t.add({Cell(k, "%.0f"), Cell(c.v_over_L, "%.5f"), Cell(e.v_over_L, "%.5f"), ev, Cell(c.u_over_L, "%.5f"),
           Cell(e.u_over_L, "%.5f"), eu, Cell(raw.wall_s, "%.1f")});
    out.checks.push_back(relative_check("CalculiX v / L at k = " + std::to_string(static_cast<int>(k)), c.v_over_L,
                                        e.v_over_L, "elastica", kElasticaTolerance));
    out.dofs = raw.dofs;
  }
  out.tables.push_back(t);
  return out;
}

CaseResult run_figure8_calculix(const CaseContext& ctx) {
  CaseResult out;
  if (find_calculix().empty()) throw std::runtime_error("ccx (Debian package calculix-ccx) is not on PATH");
  const std::array<int, 3> elements = ctx.quick ? std::array<int, 3>{32, 2, 2} : std::array<int, 3>{64, 4, 4};
  const std::array<int, 3> grid = ctx.quick ? std::array<int, 3>{21, 3, 3} : std::array<int, 3>{41, 5, 5};
  out.description =
      "The figure 8 beam (16 x 1 x 1 m, 5 kg, E = 40 kPa, nu = 0.3, own weight) in CalculiX: NLGEOM, " +
      grid_label(elements) +
      " C3D20R elements, the same Saint Venant-Kirchhoff law; tip = centre of the end face. Against the frames "
      "on " + grid_label(grid) + " trilinear frames.";
  CalculixBeamCase beam;
  beam.length = 16.0;
  beam.width = beam.height = 1.0;
  beam.young = 40000.0;
  beam.poisson = 0.3;
  beam.density = 5.0 / 16.0;
  beam.gravity = Vec3(0, 0, -9.81);
  beam.elements = elements;
  const CalculixResult ccx = run_calculix(beam);
  const Measured& frames = run_scene_cached("figure8_trilinear_" + grid_label(grid),
                                            beam_scene(figure8_beam(grid[0], grid[1], grid[2], "trilinear"), "figure8_trilinear"));
  const double wall = frames.wall_s;
  Table t;
  t.header = {"model", "DOF", "tip x (m)", "tip z (m)", "wall (s)"};
  t.add({"CalculiX " + grid_label(elements) + " C3D20R", ccx.dofs, Cell(ccx.tip_centre_displacement.x(), "%.4f"),
         Cell(ccx.tip_centre_displacement.z(), "%.4f"), Cell(ccx.wall_s, "%.1f")});
  t.add({"frames " + grid_label(grid) + " trilinear", frames.dofs, Cell(frames.probe("tip").x(), "%.4f"),
         Cell(frames.probe("tip").z(), "%.4f"), Cell(wall, "%.1f")});
  out.tables.push_back(t);
  out.checks.push_back(relative_check("tip deflection, frames against CalculiX", -frames.probe("tip").z(),
                                      -ccx.tip_centre_displacement.z(), "CalculiX", kCalculixTolerance));
  out.values.push_back({"calculix_tip_z", ccx.tip_centre_displacement.z(), "m"});
  out.dofs = std::max(frames.dofs, ccx.dofs);
  return out;
}

}  // namespace fascia::validate
