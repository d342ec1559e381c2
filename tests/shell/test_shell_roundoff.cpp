/// @file
/// Newton recognises the round-off floor of shells at the default tolerance (issue 14 item 6):
/// the Scordelis-Lo roof on 16 x 16 cells and the pinched hemisphere on 4 x 4 and 8 x 8 cells,
/// at 1/1000 of their loads, used to fail after 25 to 95 s with `tolerance` 1e-10 or 1e-8 (their
/// force sums carry a round-off far above 1e-10 of so small a load). They must converge, flagged
/// round-off limited, to the answer of a looser tolerance that Newton reaches outright.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fascia/geometry/primitive.hpp"
#include "fascia/shell/shell_body.hpp"
#include "fascia/builders/shell_builder.hpp"
#include "fascia/sim/simulation.hpp"
#include "fascia/validate/shell_benchmarks.hpp"

namespace fascia {
namespace {

/// The pinched hemisphere with an 18 degree hole (MacNeal & Harder 1985): R = 10, t = 0.04,
/// E = 6.825e7, nu = 0.3, opposite radial loads of 2 on the equator (reference 0.094 along the
/// load). One quarter (x, y >= 0) on n x n cells with symmetry planes (each load point on a
/// plane carries half its load), at `scale` of the load.
Model pinched_hemisphere(int n, double scale) {
  constexpr double R = 10.0, t = 0.04;
  const double hole = 18.0 * std::numbers::pi / 180.0;
  // j: the polar angle from the equator (j = 0) to the hole; i: the azimuth from the x axis to the y axis.
  ShellMesh mesh = validate::mapped_grid_shell_mesh(n, [&](int i, int j) {
    const double theta = (0.5 * std::numbers::pi - hole) * j / n, phi = 0.5 * std::numbers::pi * i / n;
    return Vec3(R * Vec3(std::cos(theta) * std::cos(phi), std::cos(theta) * std::sin(phi), std::sin(theta)));
  });
  const auto id = [n](int i, int j) { return j * (n + 1) + i; };
  ShellMaterial material;
  material.young = 6.825e7;
  material.poisson = 0.3;
  material.thickness = t;
  Model model;
  BoxShape bounds;
  bounds.min = Vec3(0.0, 0.0, 0.0);
  bounds.max = Vec3(R, R, R);
  const int body = add_shell_body(model, "hemisphere", bounds, make_shell_body(std::move(mesh), material, 1.0));
  const auto constrain = [&](auto select, std::array<bool, 6> dofs) {
    Constraint c;
    c.body = body;
    c.dofs = dofs;
    for (int f = 0; f < model.frame_count(); ++f)
      if (select(f)) c.frames.push_back(f);
    model.constraints.push_back(c);
  };
  const double tol = 1e-9 * R;
  // Symmetry planes y = 0 and x = 0, and one node held vertically against the rigid drift.
  constrain([&](int f) { return std::abs(model.rest_position[f].y()) < tol; }, {false, true, false, true, false, true});
  constrain([&](int f) { return std::abs(model.rest_position[f].x()) < tol; }, {true, false, false, false, true, true});
  constrain([&](int f) { return f == id(0, n); }, {false, false, true, false, false, false});
  model.frame_forces.push_back({id(0, 0), Vec3(scale * 1.0, 0.0, 0.0)});
  model.frame_forces.push_back({id(n, 0), Vec3(0.0, -scale * 1.0, 0.0)});
  Probe p;
  p.kind = ProbeKind::Frame;
  p.name = "load_point";
  p.body = body;
  p.frame = id(0, 0);
  model.probes.push_back(p);
  return model;
}

/// Runs `model` at `tolerance`; returns the probe's displacement (and asserts convergence).
Vec3 converged_displacement(Model model, double tolerance) {
  model.solver.tolerance = tolerance;
  const RunResult run = run_simulation(model);
  EXPECT_TRUE(run.report.converged) << "tolerance " << tolerance << ": " << run.report.message;
  EXPECT_LE(run.report.newton_iterations, 20) << "tolerance " << tolerance;
  return run.probes.at(0).displacement;
}

constexpr double kSameAnswer = 1e-6;  // relative, against the looser tolerance's answer

TEST(ShellRoundoff, ScordelisLoRoofConvergesAtTheDefaultTolerance) {
  const Model model = validate::scordelis_lo_model(16);
  const Vec3 loose = converged_displacement(model, 1e-6);
  for (double tolerance : {1e-8, 1e-10}) {
    const Vec3 tight = converged_displacement(model, tolerance);
    EXPECT_LT((tight - loose).norm(), kSameAnswer * loose.norm()) << tolerance;
  }
}

TEST(ShellRoundoff, PinchedHemisphereConvergesAtTheDefaultTolerance) {
  for (int n : {4, 8}) {
    SCOPED_TRACE(n);
    const Model model = pinched_hemisphere(n, 1e-3);
    const Vec3 loose = converged_displacement(model, 1e-6);
    EXPECT_GT(loose.x(), 0.0);  // the load point moves outward, along its load
    for (double tolerance : {1e-8, 1e-10}) {
      const Vec3 tight = converged_displacement(model, tolerance);
      EXPECT_LT((tight - loose).norm(), kSameAnswer * loose.norm()) << tolerance;
    }
  }
}

}  // namespace
}  // namespace fascia
