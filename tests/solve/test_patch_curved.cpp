// Affine patch tests of a frame body with a curved surface, through the scene path: a cylinder
// whose frame grid covers its bounding box, so that the surface cuts cells and some frames barely
// meet the body (SPEC 6b item 5). Two exact homogeneous states:
// - a dead pressure p on the whole closed surface: the nominal stress is -p I, so F = l I with
//   l (3 K / 2) (l^2 - 1) = -p for Saint Venant-Kirchhoff (K the bulk modulus), about the fixed
//   centre frame: u = (l - 1) (x - c) at every point;
// - the end faces pulled apart along the axis with free lateral surface: uniaxial stress, the
//   lateral stretch sqrt(1 - 2 nu E_aa) (E_aa = (l_a^2 - 1) / 2).
// Probes on the surface (random angles and heights) and inside, to 1e-8 of the displacement.
// Before the cut-cell rules (geometry/cut_cells.hpp) the pressure case was off by up to 38 times
// its displacement at a surface point at 45 degrees (9 x 5 x 5 frames).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>
#include <string>

#include "solve/solve_test_support.hpp"

namespace fascia {
namespace {

using test::model_from_yaml;

constexpr double kYoung = 1.0e4, kPoisson = 0.3;
constexpr double kRadius = 0.5, kLength = 4.0;
/// Relative error allowed at a probe: Newton's residual and round-off set the floor (measured: at
/// most 2.1e-11 with trilinear frames, 1.3e-9 with linear ones, whose tetrahedra cut into slivers
/// condition the system worse; Newton ends at 2.4e-13 of the reference residual in both).
constexpr double kTolerance = 1e-8;

struct CurvedCase {
  const char* name;
  int axis;  ///< 0, 1, 2: the cylinder's axis
  const char* grid;
  int per_cell;
  const char* shape = "trilinear";
};

const char* axis_name(int axis) { return axis == 0 ? "x" : axis == 1 ? "y" : "z"; }

Vec3 origin() { return Vec3(0.1, -0.2, 0.3); }

/// Surface probes at random angles and heights, one inside.
std::vector<Vec3> probe_points(int axis) {
  const Vec3 e = Vec3::Unit(axis), u = Vec3::Unit((axis + 1) % 3), v = Vec3::Unit((axis + 2) % 3);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * M_PI), height(0.2, kLength - 0.2);
  std::vector<Vec3> points;
  for (int k = 0; k < 8; ++k) {
    const double t = angle(random);
    points.push_back(origin() + height(random) * e + kRadius * (std::cos(t) * u + std::sin(t) * v));
  }
  points.push_back(origin() + 0.7 * e + 0.3 * kRadius * (u - v));
  return points;
}

std::string cylinder_yaml(const CurvedCase& c, const std::string& constraints, const std::string& loads) {
  std::ostringstream s;
  s.precision(17);
  const Vec3 o = origin();
  s << "bodies:\n  - name: c\n    geometry: {cylinder: {axis: " << axis_name(c.axis) << ", radius: " << kRadius
    << ", length: " << kLength << ", origin: [" << o.x() << ", " << o.y() << ", " << o.z() << "]}}\n"
    << "    frames: {grid: " << c.grid << "}\n    integration: {per_cell: " << c.per_cell << "}\n"
    << "    shape_function: " << c.shape << "\n    material: {law: stvk, young: " << kYoung << ", poisson: " << kPoisson
    << "}\n    density: 1000\nconstraints:\n" << constraints << loads
    << "solver: {kind: static, load_steps: 1, tolerance: 1.0e-10}\nprobes:\n";
  int k = 0;
  for (const Vec3& p : probe_points(c.axis))
    s << "  - {name: p" << k++ << ", body: c, point: [" << p.x() << ", " << p.y() << ", " << p.z() << "]}\n";
  return s.str();
}

void expect_field(const RunResult& r, const std::function<Vec3(const Vec3&)>& exact) {
  ASSERT_EQ(r.status, RunStatus::Converged);
  double worst = 0.0;
  for (const ProbeResult& p : r.probes) {
    const Vec3 rest = p.position - p.displacement;
    const Vec3 u = exact(rest);
    EXPECT_LT((p.displacement - u).norm(), kTolerance * u.norm())
        << p.name << " at (" << rest.transpose() << "): " << p.displacement.transpose() << " against " << u.transpose();
    worst = std::max(worst, (p.displacement - u).norm() / u.norm());
  }
  std::printf("[ curved ] worst relative probe error %.2e, %d Newton iterations\n", worst, r.report.newton_iterations);
}

class CurvedPatch : public ::testing::TestWithParam<CurvedCase> {};

TEST_P(CurvedPatch, PressureOnTheWholeSurfaceGivesTheHydrostaticState) {
  const CurvedCase& c = GetParam();
  const Vec3 centre = origin() + 0.5 * kLength * Vec3::Unit(c.axis);
  std::ostringstream fix;
  fix.precision(17);
  fix << "  - {body: c, region: {sphere: {center: [" << centre.x() << ", " << centre.y() << ", " << centre.z()
      << "], radius: 1.0e-6}}, fix: all}\n";
  const double p = 1.0;
  const RunResult r = run_simulation(model_from_yaml(cylinder_yaml(c, fix.str(), "loads:\n  - {body: c, pressure: 1.0}\n")));
  const double bulk = kYoung / (3.0 * (1.0 - 2.0 * kPoisson));
  double l = 1.0;
  for (int it = 0; it < 50; ++it) l -= (1.5 * bulk * l * (l * l - 1.0) + p) / (1.5 * bulk * (3.0 * l * l - 1.0));
  expect_field(r, [&](const Vec3& x) { return Vec3((l - 1.0) * (x - centre)); });
}

TEST_P(CurvedPatch, PulledEndsWithAFreeSurfaceGiveUniaxialStress) {
  const CurvedCase& c = GetParam();
  const int a = c.axis;
  const Vec3 o = origin();
  const double pull = 2e-3;
  std::ostringstream s;
  s.precision(17);
  const auto face = [&](double t) {
    Vec3 lo = o - Vec3::Constant(1.0), hi = o + Vec3::Constant(kLength + 1.0);
    lo[a] = o[a] + t - 1e-3;
    hi[a] = o[a] + t + 1e-3;
    std::ostringstream f;
    f.precision(17);
    f << "{box: {min: [" << lo.x() << ", " << lo.y() << ", " << lo.z() << "], max: [" << hi.x() << ", " << hi.y()
      << ", " << hi.z() << "]}}";
    return f.str();
  };
  const char* along = axis_name(a);
  // The axis frame at the fixed end holds the translations across, and the frame beside it the
  // rotation about the axis (the grids here have a frame on the axis).
  const int u = (a + 1) % 3;
  const char* across_u = axis_name(u);
  const char* across_v = axis_name((a + 2) % 3);
  Vec3 side = o;
  side[u] += kRadius;  // the grid line at the edge of the bounding box
  Vec3 pulled = Vec3::Zero();
  pulled[a] = pull;
  s << "  - {body: c, region: " << face(0.0) << ", fix: [" << along << "]}\n"
    << "  - {body: c, region: {sphere: {center: [" << o.x() << ", " << o.y() << ", " << o.z() << "], radius: 1.0e-6}}, fix: ["
    << across_u << ", " << across_v << "]}\n"
    << "  - {body: c, region: {sphere: {center: [" << side.x() << ", " << side.y() << ", " << side.z()
    << "], radius: 1.0e-6}}, fix: [" << across_v << "]}\n"
    << "  - {body: c, region: " << face(kLength) << ", translate: [" << pulled.x() << ", " << pulled.y() << ", "
    << pulled.z() << "], dofs: [" << along << "]}\n";
  const RunResult r = run_simulation(model_from_yaml(cylinder_yaml(c, s.str(), "")));
  const double la = 1.0 + pull / kLength;
  const double lt = std::sqrt(1.0 - 2.0 * kPoisson * (la * la - 1.0) / 2.0);
  expect_field(r, [&](const Vec3& x) {
    Vec3 d = (lt - 1.0) * (x - o);
    d[a] = (la - 1.0) * (x[a] - o[a]);
    return d;
  });
}

INSTANTIATE_TEST_SUITE_P(Cases, CurvedPatch,
                         ::testing::Values(CurvedCase{"x_9x5x5_per_cell_2", 0, "[9, 5, 5]", 2},
                                           CurvedCase{"x_9x5x5_per_cell_3", 0, "[9, 5, 5]", 3},
                                           CurvedCase{"x_9x5x5_per_cell_4", 0, "[9, 5, 5]", 4},
                                           CurvedCase{"y_7x9x7_per_cell_2", 1, "[7, 9, 7]", 2},
                                           CurvedCase{"z_5x5x9_per_cell_2", 2, "[5, 5, 9]", 2},
                                           CurvedCase{"x_13x7x7_per_cell_2", 0, "[13, 7, 7]", 2},
                                           CurvedCase{"linear_x_9x5x5_per_cell_1", 0, "[9, 5, 5]", 1, "linear"},
                                           CurvedCase{"linear_x_9x5x5_per_cell_2", 0, "[9, 5, 5]", 2, "linear"},
                                           CurvedCase{"linear_x_9x5x5_per_cell_3", 0, "[9, 5, 5]", 3, "linear"},
                                           CurvedCase{"linear_y_7x9x7_per_cell_2", 1, "[7, 9, 7]", 2, "linear"},
                                           CurvedCase{"linear_z_5x5x9_per_cell_2", 2, "[5, 5, 9]", 2, "linear"}),
                         [](const ::testing::TestParamInfo<CurvedCase>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace fascia
