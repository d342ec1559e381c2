/// @file
/// Thin structures (SPEC section 6, "Thin structures"), which the paper never validated: a
/// clamped square plate under its own weight against Kirchhoff, a rod cantilever under a tip
/// force against Euler-Bernoulli, a rod twisted at one end against Saint-Venant's G J; each with
/// points through the thickness / over the section (the fix) and with mid-surface / axis points
/// only (the paper's sheets and rods), to show what those miss. The scenes and theory come from
/// validate/thin_structure_cases.hpp.

#include <chrono>
#include <cmath>

#include "fascia/validate/thin_structure_cases.hpp"
#include "fascia/validate/registry.hpp"

namespace fascia::validate {

namespace {

/// Acceptance (issue 3): within 2 % of plate and beam theory with thickness / section points.
constexpr double kThinTolerance = 0.02;

struct ThinRow {
  std::string what;
  std::string points;
  int frames = 0;
  ThinCaseResult r;
  double wall_s = 0.0;
};

template <class Case, class Run>
ThinRow measure(const std::string& what, const std::string& points, const Case& c, Run run) {
  ThinRow row;
  row.what = what;
  row.points = points;
  const auto started = std::chrono::steady_clock::now();
  row.r = run(c);
  row.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return row;
}

}  // namespace

CaseResult run_thin_structures(const CaseContext& ctx) {
  CaseResult out;
  out.description =
      "A clamped square steel plate (1 m, 10 mm thick) under its own weight against Kirchhoff (w = 0.00126 q "
      "a^4 / D); a steel rod (1 m, radius 10 mm) clamped at one end under a 1 N tip force against "
      "Euler-Bernoulli (P L^3 / 3 E I); the same rod turned 1e-3 rad at its end against Saint-Venant "
      "(T = G J phi / L). Frames on the mid-surface / the axis, trilinear weights, one in-plane Gauss point per "
      "cell (31 x 31 frames on the plate); integration points through the thickness (2 per point) or over the section (1 ring of 4), and the "
      "same cases with mid-surface or axis points only (the paper's sheets and rods).";
  PlateCase plate;
  plate.frames = 31;  // 21 x 21: -2.6 % (measured), outside the 2 %
  RodCase rod;
  rod.frames = ctx.quick ? 11 : 21;
  std::vector<ThinRow> rows;
  rows.push_back(measure("plate, clamped", "through the thickness", plate, fascia::run_plate));
  rows.back().frames = plate.frames * plate.frames;
  rows.push_back(measure("rod, bending", "over the section", rod, fascia::run_rod_cantilever));
  rows.back().frames = rod.frames;
  rows.push_back(measure("rod, torsion", "over the section", rod, fascia::run_rod_torsion));
  rows.back().frames = rod.frames;
  PlateCase plate_mid = plate;
  plate_mid.frames = 11;
  plate_mid.through_thickness = 0;
  rows.push_back(measure("plate, clamped", "mid-surface only", plate_mid, fascia::run_plate));
  rows.back().frames = plate_mid.frames * plate_mid.frames;
  RodCase rod_axis = rod;
  rod_axis.section_rings = 0;
  rows.push_back(measure("rod, bending", "axis only", rod_axis, fascia::run_rod_cantilever));
  rows.back().frames = rod_axis.frames;
  rows.push_back(measure("rod, torsion", "axis only", rod_axis, fascia::run_rod_torsion));
  rows.back().frames = rod_axis.frames;
  Table t;
  t.caption = "Thin structures against plate and beam theory";
  t.header = {"case", "points", "frames", "integration points", "converged", "ours", "theory", "error", "wall (s)"};
  for (const ThinRow& row : rows) {
    char err[32];
    std::snprintf(err, sizeof err, "%+.2f %%", 100.0 * row.r.relative_error());
    t.add({row.what, row.points, row.frames, row.r.points, row.r.converged ? "yes" : "no: " + row.r.message,
           Cell(row.r.measured, "%.6g"), Cell(row.r.theory, "%.6g"), row.r.converged ? err : "-",
           Cell(row.wall_s, "%.1f")});
    out.dofs = std::max(out.dofs, 6 * row.frames);
    if (row.points.find("only") == std::string::npos) {
      if (!row.r.converged) throw std::runtime_error(row.what + " did not converge: " + row.r.message);
      out.checks.push_back(relative_check(row.what + " (" + row.points + ")", row.r.measured, row.r.theory,
                                          row.what.rfind("plate", 0) == 0 ? "Kirchhoff"
                                          : row.what == "rod, bending"    ? "Euler-Bernoulli"
                                                                          : "Saint-Venant G J",
                                          kThinTolerance));
    }
  }
  out.tables.push_back(t);
  out.notes.push_back(
      "Mid-surface or axis points only: the bending and torsion strains vanish where the points are, so what "
      "stiffness remains comes from the frame spacing (SPEC section 6); expect errors of many times the theory "
      "value, or no equilibrium from rest. Those rows are shown, not checked.");
  return out;
}

}  // namespace fascia::validate
