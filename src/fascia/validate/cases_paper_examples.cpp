/// @file
/// The paper's example scenes, loaded from examples/*.yaml (the scenes `fascia run` runs):
/// Table 1 (VPCS traction), figure 3 (three beams), figure 4 (a sheet), figure 5 (a rod in
/// torsion). Each case checks what the example claims, with a physical reference.

#include <chrono>
#include <cmath>
#include <numbers>

#include "fascia/builders/build_model.hpp"
#include "fascia/solve/constraints.hpp"
#include "fascia/solve/mechanical_system.hpp"
#include "fascia/solve/static_solver.hpp"
#include "fascia/validate/beam_theory.hpp"
#include "fascia/validate/registry.hpp"
#include "fascia/validate/scenes.hpp"

namespace fascia::validate {

namespace {

/// Acceptance (issue 3): VPCS lateral displacement within 0.5 % (the paper: under 0.7 %).
constexpr double kVpcsTolerance = 0.005;
/// Static equilibrium of the supports against the loads, relative.
constexpr double kEquilibriumTolerance = 1e-6;
/// Rod: every frame's twist against the linear share k / 9 of the half turn (rad).
constexpr double kTwistTolerance = 1e-4;

double total_mass(const SceneSpec& s, const std::string& body) {
  for (const BodySpec& b : s.bodies)
    if (b.name == body && b.mass) return *b.mass;
  throw std::runtime_error("body '" + body + "' has no mass");
}

}  // namespace

CaseResult run_vpcs_traction(const CaseContext& ctx) {
  CaseResult out;
  const SceneSpec spec = load_example(ctx.source_dir, "vpcs_traction");
  out.description =
      "examples/vpcs_traction.yaml: a cylinder along x, 6 m long, radius 1 m, nu = 0.3, 13 x 7 x 7 trilinear "
      "frame grid over its box, the face x = 0 held along x, the face x = 6 pulled 3 mm along x. A uniform "
      "uniaxial stress: every point of the lateral surface moves inwards by nu * strain * radius = "
      "0.3 * 5e-4 * 1 m = 1.5e-4 m. The paper's table gives 0.015 expected and 0.0151 obtained (its unit "
      "is not stated: 0.7 % high), shown here scaled to 1.51e-4 m.";
  const Measured m = run_scene(spec);
  constexpr double kExpected = 0.3 * (0.003 / 6.0) * 1.0;
  constexpr double kPaper = kExpected * 0.0151 / 0.015;
  struct Point {
    const char* name;
    int axis;
    double sign;
  };
  Table t;
  t.caption = "Lateral displacement at mid-length (x = 3 m)";
  t.header = {"point", "component", "paper", "ours (m)", "expected (m)", "error"};
  for (const Point& p : {Point{"A", 1, -1.0}, Point{"B", 1, +1.0}, Point{"C", 2, -1.0}}) {
    const double inward = p.sign * m.probe(p.name)[p.axis];
    const Check c = relative_check(std::string("inward displacement at ") + p.name, inward, kExpected,
                                   "nu * strain * radius", kVpcsTolerance, kPaper);
    char err[32];
    std::snprintf(err, sizeof err, "%+.3f %%", 100.0 * c.error);
    t.add({p.name, p.axis == 1 ? "u_y" : "u_z", Cell(kPaper, "%.3e"), Cell(inward, "%.5e"), Cell(kExpected, "%.3e"),
           err});
    out.checks.push_back(c);
  }
  out.tables.push_back(t);
  out.dofs = m.dofs;
  return out;
}

CaseResult run_three_beams(const CaseContext& ctx) {
  CaseResult out;
  const SceneSpec spec = load_example(ctx.source_dir, "three_beams");
  out.description =
      "examples/three_beams.yaml: beams of E = 18000, 9000 and 3000 Pa (nu = 0.3, 0.3 kg, 0.8 x 0.2 x 0.2 m, "
      "9 frames and 36 integration points per section) clamped side by side and bent by their own weight, "
      "gravity in 10 load steps. The paper shows the picture only: the softer beam hangs lower. Checked: "
      "each clamp carries its beam's weight, and the order of the tips. The linear Euler-Bernoulli tip "
      "(q L^4 / 8 E I) is shown for scale: the large-deflection tips fall short of it, more so the softer "
      "the beam.";
  const Measured m = run_scene(spec);
  Table t;
  t.caption = "Tip deflections";
  t.header = {"beam", "E (Pa)", "m g L^2 / (E I)", "tip deflection (m)", "linear Euler-Bernoulli (m)",
              "clamp vertical force (N)", "weight (N)"};
  std::vector<double> tips;
  Series s{"frames (9 x 3 x 3)", {}, {}, "o-"}, eb{"linear Euler-Bernoulli", {}, {}, "s--"};
  for (std::size_t b = 0; b < spec.bodies.size(); ++b) {
    const BodySpec& body = spec.bodies[b];
    const double young = body.material.young;
    const double tip = -m.probe(spec.probes[b].name).z();
    const double weight = total_mass(spec, body.name) * 9.81;
    const CantileverTheory th = cantilever_own_weight(0.8, 0.2, 0.2, total_mass(spec, body.name), young, 0.3);
    const double inertia = 0.2 * 0.2 * 0.2 * 0.2 / 12.0;
    const double load = weight * 0.8 / (young * inertia);
    const double clamp = std::abs(m.result.reactions.at(b).force.z());
    t.add({body.name, Cell(young, "%.0f"), Cell(load, "%.2f"), Cell(tip, "%.4f"), Cell(th.euler_bernoulli, "%.4f"),
           Cell(clamp, "%.6f"), Cell(weight, "%.6f")});
    out.checks.push_back(relative_check(body.name + ": clamp force = weight", clamp, weight, "m g",
                                        kEquilibriumTolerance));
    tips.push_back(tip);
    s.x.push_back(young);
    s.y.push_back(tip);
    eb.x.push_back(young);
    eb.y.push_back(th.euler_bernoulli);
  }
  out.tables.push_back(t);
  out.checks.push_back(condition_check("the softer the beam, the lower its tip", tips.size() == 3 &&
                                                                                   tips[0] < tips[1] && tips[1] < tips[2]));
  Plot p;
  p.file = "figure3_three_beams.png";
  p.title = "Figure 3: tip deflection against Young's modulus";
  p.xlabel = "E (Pa)";
  p.ylabel = "tip deflection (m)";
  p.series = {s, eb};
  out.plots.push_back(p);
  out.dofs = m.dofs;
  return out;
}

CaseResult run_sheet(const CaseContext& ctx) {
  CaseResult out;
  const SceneSpec spec = load_example(ctx.source_dir, "sheet");
  out.description =
      "examples/sheet.yaml: a 12 x 6 m sheet, 91 frames (13 x 7) and 1152 coplanar integration points, left and "
      "right edges fixed, 300 N pushed down on the 3 x 3 centre frames, E = 25000 Pa, nu = 0.3, 20 load steps. "
      "The paper's claim is stability (moving least squares is singular on coplanar points). Checked: the solve "
      "converges, the supports carry the load, and by symmetry each edge half of it. Points on the mid-plane "
      "only: the bending stiffness is the frames' (SPEC 6, thin structures), so the sag is not a plate-theory "
      "value.";
  const Measured m = run_scene(spec);
  const double left = m.result.reactions.at(0).force.z(), right = m.result.reactions.at(1).force.z();
  Table t;
  t.caption = "Sheet under 300 N";
  t.header = {"frames", "points", "centre sag (m)", "left edge (N)", "right edge (N)", "Newton iterations",
              "negative pivots (last step)"};
  t.add({m.frames, m.points, Cell(-m.probe("centre").z(), "%.4f"), Cell(left, "%.6f"), Cell(right, "%.6f"),
         m.result.report.newton_iterations, m.result.report.step_reports.back().negative_pivots});
  out.tables.push_back(t);
  out.checks.push_back(relative_check("supports carry the load", std::abs(left + right), 300.0, "applied 300 N",
                                      kEquilibriumTolerance));
  out.checks.push_back(relative_check("left edge carries half", std::abs(left), 150.0, "symmetry", kEquilibriumTolerance));
  out.checks.push_back(relative_check("right edge carries half", std::abs(right), 150.0, "symmetry", kEquilibriumTolerance));
  out.dofs = m.dofs;
  return out;
}

CaseResult run_rod_torsion(const CaseContext& ctx) {
  CaseResult out;
  const SceneSpec spec = load_example(ctx.source_dir, "rod_torsion");
  out.description =
      "examples/rod_torsion.yaml: a 1 m rod of 10 frames and 54 collinear integration points, left frame fixed, "
      "right frame turned half a turn about the axis in 10 load steps. Figure 5 shows that every frame twists; "
      "a uniform rod twists linearly, so frame k turns by k / 9 of the half turn. The reaction torques at the two "
      "ends balance. Points on the axis only: the torsional stiffness is the frames', not the section's G J "
      "(SPEC 6, thin structures; the thin-structure cases measure G J with section points).";
  const Model model = build_model(spec);
  State state = make_rest_state(model);
  StaticSolver solver(model);
  MechanicalSystem system(model);
  Series torque_fixed{"fixed end", {}, {}, "o-"}, torque_turned{"turned end (sign flipped)", {}, {}, "s--"};
  double worst_balance = 0.0;
  const StepObserver observer = [&](const State& s, const StepReport& sr) {
    system.set_state(s);
    VecX g;
    system.gradient(sr.load_factor, g);
    const std::vector<Reaction> r = constraint_reactions(model, s, g);
    const double angle_deg = 180.0 * sr.load_factor;
    torque_fixed.x.push_back(angle_deg);
    torque_fixed.y.push_back(r.at(0).torque.x());
    torque_turned.x.push_back(angle_deg);
    torque_turned.y.push_back(-r.at(1).torque.x());
    const double scale = std::max(std::abs(r[0].torque.x()), 1e-300);
    worst_balance = std::max(worst_balance, std::abs(r[0].torque.x() + r[1].torque.x()) / scale);
  };
  const SolveReport report = solver.solve(state, observer);
  if (!report.converged) throw std::runtime_error("rod torsion did not converge: " + report.message);
  const std::vector<ProbeResult> probes = evaluate_probes(model, state);
  Table t;
  t.caption = "Frame rotation against position (half turn)";
  t.header = {"frame", "x (m)", "rotation about x (rad)", "linear share k pi / 9 (rad)", "difference (rad)"};
  Series angle{"frames", {}, {}, "o"}, linear{"k pi / 9", {}, {}, "-"};
  double worst = 0.0;
  for (std::size_t k = 0; k < probes.size(); ++k) {
    const double x = model.rest_position[model.probes[k].frame].x();
    const double turned = probes[k].rotation_vector->x();
    const double expected = std::numbers::pi * static_cast<double>(k) / 9.0;
    worst = std::max(worst, std::abs(turned - expected));
    t.add({static_cast<int>(k), Cell(x, "%.4f"), Cell(turned, "%.6f"), Cell(expected, "%.6f"), Cell(turned - expected, "%.1e")});
    angle.x.push_back(x);
    angle.y.push_back(turned);
    linear.x.push_back(x);
    linear.y.push_back(expected);
  }
  out.tables.push_back(t);
  Table tq;
  tq.caption = "Reaction torque about the axis against the prescribed angle";
  tq.header = {"angle (deg)", "fixed end (N m)", "turned end (N m)"};
  for (std::size_t i = 0; i < torque_fixed.x.size(); ++i)
    tq.add({Cell(torque_fixed.x[i], "%.0f"), Cell(torque_fixed.y[i], "%.6g"), Cell(-torque_turned.y[i], "%.6g")});
  out.tables.push_back(tq);
  out.checks.push_back(absolute_check("largest twist difference from k pi / 9", worst, 0.0, "linear twist", kTwistTolerance));
  out.checks.push_back(absolute_check("end torques balance (relative)", worst_balance, 0.0, "equilibrium",
                                      kEquilibriumTolerance));
  Plot pa;
  pa.file = "figure5_rotation.png";
  pa.title = "Figure 5: frame rotation along the rod";
  pa.xlabel = "x (m)";
  pa.ylabel = "rotation about the axis (rad)";
  pa.series = {angle, linear};
  Plot pt;
  pt.file = "figure5_torque.png";
  pt.title = "Figure 5: reaction torque against the prescribed angle";
  pt.xlabel = "angle (deg)";
  pt.ylabel = "torque about x (N m)";
  pt.series = {torque_fixed, torque_turned};
  out.plots = {pa, pt};
  out.dofs = model.dof_count();
  return out;
}

}  // namespace fascia::validate
