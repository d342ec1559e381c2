/// @file
/// Numerical convergence: (c) the order of the discretisation error against the frame spacing
/// h, for trilinear and linear shape functions; (d) Newton's convergence with and without the
/// geometric stiffness; and the direct and CG linear solvers agreeing on the same equilibrium.

#include <algorithm>
#include <chrono>
#include <cmath>

#include "fascia/validate/beam_theory.hpp"
#include "fascia/validate/registry.hpp"
#include "fascia/validate/scenes.hpp"

namespace fascia::validate {

namespace {

/// Ours: the fitted order of the tip error of both shape functions must be at least this
/// (a first-order method at worst; measured about 2).
constexpr double kMinimumOrder = 1.0;
/// Newton with the geometric stiffness converges quadratically (the acceptance): the
/// ratio r_{k+1} / r_k^2 (residuals in units of the step's largest) stays at most this.
// Quadratic convergence bounds r_{k+1} / r_k^2 by a constant of order one (measured medians: 0.43
// without and 1.2 with the enhanced-strain modes on 9 x 2 x 2 frames); linear convergence makes it grow
// like c / r_k, far above 10 this close to the solution.
constexpr double kQuadraticRatioBound = 10.0;
/// Direct and CG solves of the same scene: tip displacements agree to this, relative.
constexpr double kSolverAgreement = 1e-8;

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

/// The smallest \f$r_{k+1} / r_k^2\f$ of one Newton solve near its solution, residuals in units of
/// the step's largest one (the first iterate can overshoot the load increment's residual), over
/// the pairs with \f$r_k\f$ below `near` and decreasing. Quadratic convergence keeps it bounded
/// (of order 1 or below); linear convergence \f$r_{k+1} \approx c\,r_k\f$ makes it \f$c / r_k\f$,
/// large as \f$r_k\f$ falls. NaN when the step has no such pair.
double smallest_quadratic_ratio(const std::vector<double>& r, double near = 1e-2) {
  if (r.size() < 3) return std::nan("");
  const double top = *std::max_element(r.begin(), r.end());
  double best = std::nan("");
  for (std::size_t k = 1; k + 1 < r.size(); ++k) {
    const double now = r[k] / top, next = r[k + 1] / top;
    if (now > near || !(r[k] < r[k - 1]) || !(next > 0)) continue;
    const double ratio = next / (now * now);
    if (!(ratio >= best)) best = ratio;
  }
  return best;
}

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

CaseResult run_convergence_order(const CaseContext& ctx) {
  CaseResult out;
  const double g = 9.81, mass = 31200.0, young = 200e9;
  const CantileverTheory t0 = cantilever_own_weight(16.0, 0.5, 0.5, mass, young, 0.0, g);
  out.description =
      "The figures 6-7 steel cantilever with nu = 0 (no Poisson stiffening, so Timoshenko with kappa = 5/6 is "
      "the reference, to the small effect of the clamped end face) refined uniformly: grid (8k+1) x (k+1) x "
      "(k+1), h = 2/k m along the beam and 0.5/k m across. The error of the tip deflection against h, and its "
      "least-squares slope in log-log (the convergence order), for trilinear and linear (Kuhn) shape "
      "functions.";
  const std::vector<int> levels = ctx.quick ? std::vector<int>{1, 2, 3} : std::vector<int>{1, 2, 3, 4, 5};
  Table table;
  table.caption = "Tip error against the frame spacing (nu = 0)";
  table.header = {"shape", "frames", "h along (m)", "DOF", "tip (m)", "Timoshenko (m)", "error", "wall (s)"};
  Plot plot;
  plot.file = "convergence_order.png";
  plot.title = "Convergence: tip error against frame spacing (nu = 0 cantilever)";
  plot.xlabel = "h along the beam (m)";
  plot.ylabel = "|relative error|";
  plot.log_x = plot.log_y = true;
  for (const std::string shape : {"trilinear", "linear"}) {
    std::vector<double> hs, errors;
    for (int k : levels) {
      BeamScene beam = steel_cantilever(8 * k + 1, k + 1, k + 1);
      beam.poisson = 0.0;
      beam.shape_function = shape;
      const auto started = std::chrono::steady_clock::now();
      const Measured m = run_scene(beam_scene(beam, "order_" + shape + std::to_string(k)));
      const double wall = seconds_since(started);
      const double tip = -m.probe("tip").z();
      const double err = (tip - t0.timoshenko) / t0.timoshenko;
      char e[32];
      std::snprintf(e, sizeof e, "%+.3f %%", 100.0 * err);
      table.add({shape, grid_label(beam.grid), Cell(2.0 / k, "%.3f"), m.dofs, Cell(tip, "%.5f"),
                 Cell(t0.timoshenko, "%.5f"), e, Cell(wall, "%.1f")});
      hs.push_back(2.0 / k);
      errors.push_back(std::abs(err));
      out.dofs = std::max(out.dofs, m.dofs);
    }
    const double slope = fit_power_law(hs, errors);
    out.values.push_back({"order_" + shape, slope, ""});
    out.checks.push_back(at_least_check(shape + ": fitted order of the tip error", slope, kMinimumOrder,
                                        "first order"));
    plot.series.push_back({shape + " (slope " + std::to_string(slope).substr(0, 4) + ")", hs, errors,
                           shape == "trilinear" ? "o-" : "s-"});
  }
  out.tables.push_back(table);
  out.plots.push_back(plot);
  out.notes.push_back(
      "The order check passes when the fitted slope is at least 1; the measured slopes are in the values below. "
      "Timoshenko is not the exact 3D answer (the clamped face restrains the section's warping), so on the finest "
      "grids the error can level off at that difference.");
  return out;
}

CaseResult run_newton_convergence(const CaseContext& ctx) {
  CaseResult out;
  const std::array<int, 3> grid = ctx.quick ? std::array<int, 3>{9, 2, 2} : std::array<int, 3>{13, 3, 3};
  out.description =
      "Static Newton on the figure 8 beam (" + grid_label(grid) +
      " trilinear frames, 20 load steps, tolerance 1e-10) with the symmetric geometric stiffness (the exact "
      "Hessian of the energy) and without it (off: the paper's material stiffness). Under the full weight the "
      "beam bends far (tip rotation about 60 degrees); without the geometric stiffness Newton did not get "
      "through it in minutes (measured: over 60 s at 9.81 and at 2 m/s^2 on 9 x 2 x 2 frames, against about "
      "2 s with it), so the two modes are compared at gravity 0.5 m/s^2 (tip deflection about 2 % of the "
      "length), and the symmetric mode also at the full 9.81 m/s^2. Per load step: the Newton iterations "
      "and, near the solution (residuals in units of the step's largest, r_k below 1e-2), the ratios "
      "r_{k+1} / r_k^2: bounded (order 1 or less) when Newton converges quadratically, growing like c / r_k "
      "when it converges linearly (r_{k+1} = c r_k). The residual floor (tolerance 1e-10, round-off) leaves "
      "about one quadratic iteration per step to see, so the check takes each step's smallest ratio and "
      "asks the median over the steps to be at most 10, on the full load.";
  Table summary;
  summary.caption = "Newton iterations and convergence order";
  summary.header = {"geometric stiffness", "gravity (m/s^2)", "converged", "load steps", "Newton iterations",
                    "iterations per step (median)", "smallest r_{k+1}/r_k^2 per step (median)", "steps with a pair", "wall (s)"};
  Plot plot;
  plot.file = "newton_residuals.png";
  plot.title = "Newton residuals over the load steps (figure 8 beam " + grid_label(grid) + ")";
  plot.xlabel = "Newton iteration (cumulative)";
  plot.ylabel = "residual (relative to the step's first)";
  plot.log_y = true;
  struct Mode {
    GeometricStiffness stiffness;
    double gravity;
  };
  for (const Mode& mode : {Mode{GeometricStiffness::Symmetric, -9.81}, Mode{GeometricStiffness::Symmetric, -0.5},
                           Mode{GeometricStiffness::Off, -0.5}}) {
    BeamScene beam = figure8_beam(grid[0], grid[1], grid[2], "trilinear");
    beam.geometric_stiffness = mode.stiffness;
    beam.gravity = mode.gravity;
    beam.max_iterations = mode.stiffness == GeometricStiffness::Off ? 200 : 50;
    const std::string name = to_string(mode.stiffness);
    char label[64];
    std::snprintf(label, sizeof label, "%s, g = %.2f", name.c_str(), -mode.gravity);
    const auto started = std::chrono::steady_clock::now();
    const Measured m = run_scene_allow_divergence(beam_scene(beam, "newton_" + name));
    const double wall = seconds_since(started);
    const SolveReport& rep = m.result.report;
    std::vector<double> per_step, step_ratios;
    Table steps;
    steps.caption = std::string("Geometric stiffness ") + label + ": per load step";
    steps.header = {"step", "load factor", "iterations", "residuals (relative)", "r_{k+1} / r_k^2 near the solution (units of the step's largest residual)"};
    Series s{label, {}, {}, mode.stiffness == GeometricStiffness::Symmetric ? "o-" : "x-"};
    int cumulative = 0;
    for (const StepReport& sr : rep.step_reports) {
      const double q = smallest_quadratic_ratio(sr.residuals);
      if (std::isfinite(q)) step_ratios.push_back(q);
      per_step.push_back(sr.newton_iterations);
      std::string hist, ratios;
      for (std::size_t k = 0; k < sr.residuals.size(); ++k) {
        const double rel = sr.residuals[k] / sr.residuals[0];
        char b[32];
        std::snprintf(b, sizeof b, "%s%.1e", k ? " " : "", rel);
        hist += b;
        s.x.push_back(cumulative++);
        s.y.push_back(std::max(rel, 1e-16));
        const double top = *std::max_element(sr.residuals.begin(), sr.residuals.end());
        if (k > 0 && sr.residuals[k - 1] < 1e-2 * top && sr.residuals[k - 1] < (k > 1 ? sr.residuals[k - 2] : top)) {
          const double prev = sr.residuals[k - 1] / top;
          std::snprintf(b, sizeof b, "%s%.2g", ratios.empty() ? "" : " ", sr.residuals[k] / top / (prev * prev));
          ratios += b;
        }
      }
      if (hist.size() > 160) hist = hist.substr(0, 150) + " ...";
      if (ratios.size() > 100) ratios = ratios.substr(0, 90) + " ...";
      steps.add({sr.step, Cell(sr.load_factor, "%.3f"), sr.newton_iterations, hist, ratios.empty() ? "-" : ratios});
    }
    const double med = median(step_ratios);
    out.values.push_back({std::string("median_quadratic_ratio_") + name + (mode.gravity < -1 ? "_full" : "_light"),
                          med, ""});
    summary.add({name, Cell(-mode.gravity, "%.2f"), rep.converged ? "yes" : "no: " + rep.message,
                 static_cast<int>(rep.step_reports.size()), rep.newton_iterations, Cell(median(per_step), "%.1f"),
                 Cell(med, "%.3g"), static_cast<int>(step_ratios.size()), Cell(wall, "%.1f")});
    if (mode.stiffness == GeometricStiffness::Symmetric && mode.gravity < -1) {
      out.checks.push_back(condition_check(std::string("converged, ") + label, rep.converged));
      Check c = absolute_check(std::string("median smallest r_{k+1}/r_k^2 (bounded: quadratic), ") + label, med,
                               0.0, "at most 10", kQuadraticRatioBound);
      c.pass = std::isfinite(med) && med <= kQuadraticRatioBound;
      out.checks.push_back(c);
    }
    steps.rows.resize(std::min<std::size_t>(steps.rows.size(), mode.gravity < -1 ? 20 : 5));
    if (mode.gravity > -1) steps.caption += " (first rows)";
    out.tables.push_back(steps);
    plot.series.push_back(s);
    out.dofs = std::max(out.dofs, m.dofs);
  }
  out.tables.insert(out.tables.begin(), summary);
  out.plots.push_back(plot);
  out.notes.push_back(
      "At 0.5 m/s^2 the load increments are so small that the symmetric Newton reaches the round-off floor of "
      "the internal forces straight from r_k ~ 1e-2, so its ratio measures round-off there; the comparison at "
      "that load is the iteration count (with against without the geometric stiffness). Without it the ratios "
      "grow as r_k falls: linear convergence.");
  return out;
}

CaseResult run_solver_agreement(const CaseContext& ctx) {
  CaseResult out;
  const std::array<int, 3> grid = ctx.quick ? std::array<int, 3>{13, 3, 3} : std::array<int, 3>{25, 5, 5};
  out.description = "The figures 6-7 steel cantilever on " + grid_label(grid) +
                    " frames solved with the sparse direct solver (ldlt) and with block-Jacobi preconditioned "
                    "conjugate gradients (cg, the paper's solver, to 1e-12): the same equilibrium.";
  Table t;
  t.header = {"linear solver", "tip z (m)", "Newton iterations", "linear iterations", "wall (s)"};
  double tips[2] = {0, 0};
  int i = 0;
  for (const LinearSolverKind kind : {LinearSolverKind::Ldlt, LinearSolverKind::Cg}) {
    const std::string solver = to_string(kind);
    BeamScene beam = steel_cantilever(grid[0], grid[1], grid[2]);
    beam.linear_solver = kind;
    const auto started = std::chrono::steady_clock::now();
    const Measured m = run_scene(beam_scene(beam, "solver_" + solver));
    const double wall = seconds_since(started);
    int linear = 0;
    for (const StepReport& sr : m.result.report.step_reports) linear += sr.linear_iterations;
    tips[i++] = m.probe("tip").z();
    t.add({solver, Cell(m.probe("tip").z(), "%.12f"), m.result.report.newton_iterations, linear, Cell(wall, "%.1f")});
    out.dofs = m.dofs;
  }
  out.tables.push_back(t);
  out.checks.push_back(relative_check("CG tip against the direct solver's", tips[1], tips[0], "ldlt", kSolverAgreement));
  return out;
}

}  // namespace fascia::validate
