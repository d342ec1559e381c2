/// @file
/// The shell benchmarks of validate/shell_benchmarks.hpp as a validation case: the clamped and
/// simply supported plates against Kirchhoff theory over three meshes, and the Scordelis-Lo roof
/// against 0.3024 over three meshes; the finest of each within 2 %.

#include <cstdio>

#include "fascia/validate/registry.hpp"
#include "fascia/validate/shell_benchmarks.hpp"

namespace fascia::validate {

namespace {

constexpr double kShellTolerance = 0.02;  ///< acceptance on the finest mesh (the brief: 2 %)

Cell percent(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%+.2f %%", 100.0 * x);
  return Cell(std::string(b));
}

}  // namespace

CaseResult run_shells(const CaseContext& ctx) {
  CaseResult out;
  out.description =
      "Corotational DKT/CST triangles on 6-DOF node frames (`model: shell`). Square plate "
      "(a = 1 m, t = 1 cm, E = 1 GPa, nu = 0.3, q = 1 Pa) against Kirchhoff's centre deflection "
      "(clamped 0.00126532 q a^4/D, simply supported 0.00406235 q a^4/D); the Scordelis-Lo roof "
      "(quarter with symmetry, n x n cells, solved at 1/1000 of its weight and scaled: the reference is "
      "linear) against 0.3024.";
  const std::vector<int> plate_meshes = ctx.quick ? std::vector<int>{4, 8, 16} : std::vector<int>{8, 16, 32};
  const std::vector<int> roof_meshes = ctx.quick ? std::vector<int>{8, 16, 32} : std::vector<int>{8, 16, 32, 48};
  for (PlateSupport support : {PlateSupport::Clamped, PlateSupport::SimplySupported}) {
    const std::string name = support == PlateSupport::Clamped ? "clamped plate" : "simply supported plate";
    Table t;
    t.caption = name + ": centre deflection";
    t.header = {"cells", "DOF", "w_c (m)", "Kirchhoff (m)", "error", "wall (s)"};
    ShellBenchmarkResult last;
    for (int n : plate_meshes) {
      last = shell_plate(n, support);
      t.add({std::to_string(n) + " x " + std::to_string(n), last.dofs, Cell(last.value, "%.6e"), Cell(last.reference, "%.6e"),
             percent(last.error()), Cell(last.wall_s, "%.2f")});
      out.dofs = std::max(out.dofs, last.dofs);
    }
    out.tables.push_back(t);
    out.checks.push_back(relative_check(name + ", " + std::to_string(plate_meshes.back()) + " x " +
                                            std::to_string(plate_meshes.back()) + " cells",
                                        last.value, last.reference, "Kirchhoff plate", kShellTolerance));
  }
  Table t;
  t.caption = "Scordelis-Lo roof: vertical deflection at the free edge's midpoint";
  t.header = {"cells (quarter)", "DOF", "w (m)", "reference (m)", "error", "wall (s)"};
  ShellBenchmarkResult last;
  for (int n : roof_meshes) {
    last = scordelis_lo(n);
    t.add({std::to_string(n) + " x " + std::to_string(n), last.dofs, Cell(last.value, "%.5f"), Cell(last.reference, "%.4f"),
           percent(last.error()), Cell(last.wall_s, "%.2f")});
    out.dofs = std::max(out.dofs, last.dofs);
  }
  out.tables.push_back(t);
  out.checks.push_back(relative_check("Scordelis-Lo, " + std::to_string(roof_meshes.back()) + " x " +
                                          std::to_string(roof_meshes.back()) + " cells",
                                      last.value, last.reference, "MacNeal-Harder", kShellTolerance));
  return out;
}

}  // namespace fascia::validate
