/// @file
/// Figure 8 against finite elements, as the paper did with SOFA's corotational tetrahedra and
/// hexahedra: the same beam (16 x 1 x 1 m, 5 kg, E = 40 kPa, nu = 0.3, own weight, 20 load steps)
/// meshed with corotational hexahedra and tetrahedra (6 per grid cell), tip deflection against
/// DOF (3 per FEM node, 6 per frame); the DOF at which each discretisation comes within 1 % of
/// the converged deflection (the paper's claim, measured); and figure 13's pair, 21 x 3 x 3
/// frames against 64 x 4 x 4 hexahedra, under 2 % apart.

#include <chrono>
#include <cmath>
#include <cstdio>

#include "fascia/validate/fem_scenes.hpp"
#include "fascia/validate/beam_theory.hpp"
#include "fascia/validate/registry.hpp"
#include "fascia/validate/scenes.hpp"

namespace fascia::validate {

namespace {

std::string percent(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%+.2f %%", 100.0 * x);
  return b;
}

/// Acceptance (issue 3): figure 13's pair within 2 %.
constexpr double kFigure13Tolerance = 0.02;
/// "Within 1 % of the converged deflection" (the paper's claim of figure 8, measured).
constexpr double kConvergedWithin = 0.01;

struct Curve {
  std::string label;
  std::vector<int> dofs;
  std::vector<double> deflection;
  std::vector<double> wall;
};

double tip_deflection(const Measured& m) { return -m.probe("tip").z(); }

/// The figure 8 beam in corotational FEM (runs once per process, see run_scene_cached).
const Measured& run_fem(const std::string& model, const std::array<int, 3>& cells) {
  FemCantileverOptions o;
  o.model = model;
  o.formulation = "corotational";
  o.grid = cells;
  return run_scene_cached("figure8_" + model + "_" + grid_label(cells), fem_cantilever_scene(o));
}

/// The figure 8 beam with frames; `enhanced`: with the Poisson modes (the default), else the paper's model.
const Measured& run_frames(const std::array<int, 3>& grid, const std::string& shape, bool enhanced = true) {
  SceneSpec spec = beam_scene(figure8_beam(grid[0], grid[1], grid[2], shape), "figure8_" + shape);
  for (BodySpec& body : spec.bodies) body.enhanced_strain = enhanced;
  return run_scene_cached("figure8_" + shape + "_" + grid_label(grid) + (enhanced ? "" : "_plain"), spec);
}

/// Smallest DOF count from which the curve stays within `within` of `reference` (0: never).
int dofs_to_converge(const Curve& c, double reference, double within) {
  int found = 0;
  for (std::size_t i = c.dofs.size(); i-- > 0;) {
    if (std::abs(c.deflection[i] - reference) > within * reference) break;
    found = c.dofs[i];
  }
  return found;
}

/// Richardson limit of the last three points of a curve, refined by h ~ DOF^(-1/3).
double curve_limit(const Curve& c) {
  const std::size_t n = c.dofs.size();
  const double h[3] = {std::cbrt(1.0 / c.dofs[n - 3]), std::cbrt(1.0 / c.dofs[n - 2]), std::cbrt(1.0 / c.dofs[n - 1])};
  const double d[3] = {c.deflection[n - 3], c.deflection[n - 2], c.deflection[n - 1]};
  return richardson_limit(h, d);
}

}  // namespace

CaseResult run_figure8_fem(const CaseContext& ctx) {
  CaseResult out;
  out.description =
      "The figure 8 beam with frames (trilinear, linear) and with corotational finite elements (hexahedra; "
      "tetrahedra, 6 per grid cell), all with the same static Newton (20 load steps, tolerance 1e-10). DOF: "
      "6 per frame, 3 per FEM node (clamped ones included). The claim is measured against the exact "
      "deflection (the heavy elastica, 6.5059 m, which CalculiX confirms to 0.005 %) and against each curve's "
      "own limit (Richardson extrapolation, h ~ DOF^(-1/3), of its three finest points). Frames have the "
      "enhanced-strain Poisson modes (default); the paper's frames had none. Wall times are of the first run of "
      "each model (the figure 8 cases share their runs).";
  using Grid = std::array<int, 3>;
  const std::vector<Grid> frame_grids = ctx.quick ? std::vector<Grid>{{9, 2, 2}, {13, 3, 3}}
                                                  : std::vector<Grid>{{9, 2, 2}, {13, 3, 3}, {21, 3, 3}, {29, 4, 4}, {41, 5, 5}};
  const std::vector<Grid> fem_cells = ctx.quick ? std::vector<Grid>{{16, 1, 1}, {32, 2, 2}}
                                                : std::vector<Grid>{{16, 1, 1}, {32, 2, 2}, {48, 3, 3}, {64, 4, 4}, {80, 5, 5}};
  std::vector<Curve> curves;
  for (const std::string shape : {"trilinear", "linear"}) {
    Curve c{"frames, " + shape, {}, {}, {}};
    for (const Grid& g : frame_grids) {
      const Measured& m = run_frames(g, shape);
      c.wall.push_back(m.wall_s);
      c.dofs.push_back(m.dofs);
      c.deflection.push_back(tip_deflection(m));
    }
    curves.push_back(c);
  }
  for (const std::string model : {"fem_hex", "fem_tet"}) {
    Curve c{model == "fem_hex" ? "corotational hexahedra" : "corotational tetrahedra", {}, {}, {}};
    for (const Grid& g : fem_cells) {
      const Measured& m = run_fem(model, g);
      c.wall.push_back(m.wall_s);
      c.dofs.push_back(m.dofs);
      c.deflection.push_back(tip_deflection(m));
    }
    curves.push_back(c);
  }
  Table t;
  t.caption = "Tip deflection against DOF";
  t.header = {"discretisation", "grid", "DOF", "tip deflection (m)", "wall (s)"};
  for (std::size_t k = 0; k < curves.size(); ++k) {
    const auto& grids = k < 2 ? frame_grids : fem_cells;
    for (std::size_t i = 0; i < curves[k].dofs.size(); ++i) {
      t.add({curves[k].label, grid_label(grids[i]) + (k < 2 ? " frames" : " cells"), curves[k].dofs[i],
             Cell(curves[k].deflection[i], "%.4f"), Cell(curves[k].wall[i], "%.1f")});
      out.dofs = std::max(out.dofs, curves[k].dofs[i]);
    }
  }
  out.tables.push_back(t);
  Plot p;
  p.file = "figure8_fem.png";
  p.title = "Figure 8: tip deflection against DOF, frames and corotational FEM";
  p.xlabel = "DOF";
  p.ylabel = "tip deflection (m)";
  p.log_x = true;
  for (const Curve& c : curves) {
    Series s{c.label, {}, c.deflection, c.label.rfind("frames", 0) == 0 ? "o-" : "s--"};
    for (int d : c.dofs) s.x.push_back(d);
    p.series.push_back(s);
  }
  if (!ctx.quick) {
    const double hex_limit = figure8_exact_deflection();
    p.lines.push_back({"exact (heavy elastica; CalculiX agrees to 0.005 %)", hex_limit});
    Table claim;
    claim.caption = "DOF to come within 1 % of the converged deflection (0: not on these meshes)";
    claim.header = {"discretisation", "own limit (m)", "DOF, vs own limit", "DOF, vs the exact deflection"};
    for (const Curve& c : curves) {
      double own = std::nan("");
      try {
        own = curve_limit(c);
      } catch (const std::exception&) {
      }
      claim.add({c.label, Cell(own, "%.4f"), std::isfinite(own) ? dofs_to_converge(c, own, kConvergedWithin) : 0,
                 dofs_to_converge(c, hex_limit, kConvergedWithin)});
      out.values.push_back({"dofs_within_1pc_" + c.label, static_cast<double>(dofs_to_converge(c, hex_limit, kConvergedWithin)), "DOF"});
    }
    out.tables.push_back(claim);
    const int frames = dofs_to_converge(curves[0], hex_limit, kConvergedWithin);
    const int hexes = dofs_to_converge(curves[2], hex_limit, kConvergedWithin);
    const int tets = dofs_to_converge(curves[3], hex_limit, kConvergedWithin);
    const bool holds = frames > 0 && (hexes == 0 || frames < hexes) && (tets == 0 || frames < tets);
    const bool undecided = frames == 0 && hexes == 0 && tets == 0;
    const std::string verdict = undecided ? "cannot be decided on these meshes: none of them comes within 1 % of the "
                                            "exact deflection"
                                : holds   ? "holds on these meshes"
                                          : "does **not** hold on these meshes";
    out.notes.push_back("The paper's claim (frames reach the converged value with fewer DOF than tetrahedra and "
                        "hexahedra) " + verdict + ": trilinear frames within 1 % from " + std::to_string(frames) +
                        " DOF, hexahedra from " + std::to_string(hexes) + ", tetrahedra from " +
                        std::to_string(tets) + " (0: not reached).");
    out.values.push_back({"paper_claim_holds", holds ? 1.0 : 0.0, ""});
  }
  out.plots.push_back(p);
  return out;
}

CaseResult run_figure13(const CaseContext&) {
  CaseResult out;
  out.description =
      "Figure 13's pair: the figure 8 beam with 21 x 3 x 3 trilinear frames and with 64 x 4 x 4 corotational "
      "hexahedra (the paper: under 2 % apart).";
  // The paper's claim is about its model: frames without the enhanced-strain modes.
  const Measured& frames = run_frames({21, 3, 3}, "trilinear", false);
  const double frames_wall = frames.wall_s;
  const Measured& enhanced = run_frames({21, 3, 3}, "trilinear", true);
  const Measured& hexes = run_fem("fem_hex", {64, 4, 4});
  const double hex_wall = hexes.wall_s;
  Table t;
  t.header = {"model", "DOF", "tip x (m)", "tip z (m)", "wall (s)"};
  t.add({"21 x 3 x 3 frames, trilinear, with the Poisson modes (default)", enhanced.dofs, Cell(enhanced.probe("tip").x(), "%.4f"),
         Cell(enhanced.probe("tip").z(), "%.4f"), Cell(enhanced.wall_s, "%.1f")});
  t.add({"21 x 3 x 3 frames, trilinear, the paper's model (enhanced_strain: false)", frames.dofs, Cell(frames.probe("tip").x(), "%.4f"),
         Cell(frames.probe("tip").z(), "%.4f"), Cell(frames_wall, "%.1f")});
  t.add({"64 x 4 x 4 corotational hexahedra", hexes.dofs, Cell(hexes.probe("tip").x(), "%.4f"),
         Cell(hexes.probe("tip").z(), "%.4f"), Cell(hex_wall, "%.1f")});
  out.tables.push_back(t);
  out.checks.push_back(relative_check("tip deflection, frames against hexahedra", tip_deflection(frames),
                                      tip_deflection(hexes), "64 x 4 x 4 hexahedra", kFigure13Tolerance));
  const double exact = figure8_exact_deflection();
  out.notes.push_back("Against the exact deflection " + std::to_string(exact) + " m (heavy elastica; CalculiX agrees to "
                      "0.005 %): the paper's frames are " + percent(tip_deflection(frames) / exact - 1.0) +
                      ", the frames with the Poisson modes " + percent(tip_deflection(enhanced) / exact - 1.0) +
                      ", the 64 x 4 x 4 hexahedra " + percent(tip_deflection(hexes) / exact - 1.0) +
                      ": with the modes, frames and hexahedra differ by more than 2 % because the frames are the "
                      "closer of the two.");
  out.dofs = std::max(frames.dofs, hexes.dofs);
  return out;
}

}  // namespace fascia::validate
