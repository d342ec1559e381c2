// Thin structures (SPEC section 6, "Thin structures, a warning and a fix"): points through a
// sheet's thickness and over a rod's section, with the condensed laws, against plate and beam
// theory (acceptance of issue 3: within 2 %), and the same cases with points on the mid-surface
// or the axis only, which miss the thickness (asserted far off, so the contrast is kept).
// Convergence with frame refinement is printed ("[ thin ]" lines).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include "fascia/geometry/thickness_points.hpp"
#include "fascia/scene/scene_loader.hpp"
#include "fascia/builders/build_model.hpp"
#include "fascia/validate/thin_structure_cases.hpp"

namespace fascia {
namespace {

/// Issue 3's acceptance: thin sheet bending, rod bending and rod torsion within 2 % of theory.
constexpr double kTheoryTolerance = 0.02;
/// Quadrature moments are exact: only round-off remains.
constexpr double kMomentTolerance = 1e-12;

void print(const char* what, int frames, const ThinCaseResult& r) {
  std::cout << "[ thin ] " << what << ", " << frames << " frames per side/axis: measured " << r.measured << ", theory "
            << r.theory << ", error " << 100.0 * r.relative_error() << " % (" << r.frames << " frames, " << r.points
            << " points" << (r.converged ? "" : ", NOT converged: " + r.message) << ")\n";
}

// --- the quadrature --------------------------------------------------------------------------

TEST(ThicknessPoints, SectionRuleIntegratesAreaAndSecondMomentsExactly) {
  RodShape rod;
  rod.from = Vec3(1, 2, 3);
  rod.to = Vec3(2, 4, 5);
  rod.area = 0.02;
  const double rho = section_radius(rod), A = rod.area;
  const Vec3 e = (rod.to - rod.from).normalized();
  for (const SectionRule rule : {SectionRule{1, 3}, SectionRule{1, 4}, SectionRule{2, 6}}) {
    SCOPED_TRACE(std::to_string(rule.rings) + " rings x " + std::to_string(rule.angles) + " angles");
    const OffsetPoints p = expand_over_section(rod, {{rod.from, A}}, rule);
    ASSERT_EQ(p.points.size(), static_cast<std::size_t>(rule.rings * rule.angles));
    double area = 0.0, polar = 0.0;
    Vec3 first = Vec3::Zero();
    Mat3 second = Mat3::Zero();
    for (std::size_t k = 0; k < p.points.size(); ++k) {
      const Vec3 d = p.offsets[k];
      EXPECT_LT(std::abs(d.dot(e)), kMomentTolerance);  // in the section plane
      EXPECT_LT((p.points[k].position - rod.from - d).norm(), kMomentTolerance);
      area += p.points[k].volume;
      first += p.points[k].volume * d;
      second += p.points[k].volume * d * d.transpose();
      polar += p.points[k].volume * d.squaredNorm();
    }
    const double I = std::numbers::pi * std::pow(rho, 4) / 4.0;
    // The axis point carries volume A (a unit length): the sums are the section's moments.
    EXPECT_NEAR(area, A, kMomentTolerance * A);
    EXPECT_LT(first.norm(), kMomentTolerance * A * rho);
    EXPECT_NEAR(polar, 2.0 * I, kMomentTolerance * I);                  // J = pi r^4 / 2
    const Mat3 expected = I * (Mat3::Identity() - e * e.transpose());  // I_u = I_v, I_uv = 0
    EXPECT_LT((second - expected).cwiseAbs().maxCoeff(), kMomentTolerance * I);
  }
}

TEST(ThicknessPoints, ThicknessRuleIntegratesTheBendingMomentExactly) {
  SheetShape sheet;
  sheet.min = Vec3(0, 0, 0.5);
  sheet.max = Vec3(2, 1, 0.5);
  sheet.thickness = 0.03;
  QuadraturePoint q;
  q.position = Vec3(1, 0.5, 0.5);
  q.volume = 0.7;
  const OffsetPoints p = expand_through_thickness(sheet, {q}, 2);
  ASSERT_EQ(p.points.size(), 2u);
  double v = 0.0, z1 = 0.0, z2 = 0.0;
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(p.offsets[k].head<2>().norm(), 0.0);  // along the normal z
    v += p.points[k].volume;
    z1 += p.points[k].volume * p.offsets[k].z();
    z2 += p.points[k].volume * p.offsets[k].z() * p.offsets[k].z();
  }
  const double h = sheet.thickness;
  EXPECT_NEAR(v, q.volume, kMomentTolerance);
  EXPECT_NEAR(z1, 0.0, kMomentTolerance);
  EXPECT_NEAR(z2, q.volume * h * h / 12.0, kMomentTolerance * q.volume * h * h);  // int z^2 dz / h
  EXPECT_THROW(expand_through_thickness(sheet, {q}, 0), std::invalid_argument);
  EXPECT_THROW(expand_over_section(RodShape{}, {q}, {1, 2}), std::invalid_argument);
}

// --- plates -----------------------------------------------------------------------------------

TEST(ThinPlate, ClampedSquarePlateMatchesKirchhoff) {
  PlateCase c;  // a = 1 m, h = 0.01 m, steel, own weight: w / h ~ 5e-3, linear
  for (int n : {11, 21}) {
    c.frames = n;
    print("clamped plate (convergence)", n, run_plate(c));
  }
  c.frames = 31;
  const ThinCaseResult r = run_plate(c);
  print("clamped plate", c.frames, r);
  ASSERT_TRUE(r.converged) << r.message;
  EXPECT_LT(std::abs(r.relative_error()), kTheoryTolerance);
}

TEST(ThinPlate, SimplySupportedSquarePlateMatchesKirchhoff) {
  PlateCase c;
  c.clamped = false;
  c.frames = 21;
  const ThinCaseResult r = run_plate(c);
  print("simply supported plate", c.frames, r);
  ASSERT_TRUE(r.converged) << r.message;
  EXPECT_LT(std::abs(r.relative_error()), kTheoryTolerance);
}

TEST(ThinPlate, TwoInPlanePointsPerCellLockInTransverseShear) {
  // 2 x 2 points sample the transverse shear away from the cell centre, where a bent bilinear
  // cell has a spurious one of order curvature x spacing; at spacing / thickness = 10 that
  // energy dominates (as in fully integrated Mindlin elements): per_cell 1 is the rule to use.
  PlateCase c;
  c.frames = 11;
  c.per_cell = 2;
  const ThinCaseResult r = run_plate(c);
  print("clamped plate, per_cell 2 (locks)", c.frames, r);
  ASSERT_TRUE(r.converged) << r.message;
  EXPECT_LT(r.relative_error(), -0.5);
}

TEST(ThinPlate, MidSurfaceOnlyMissesTheBendingStiffness) {
  PlateCase c;
  c.frames = 11;
  c.through_thickness = 0;
  const ThinCaseResult r = run_plate(c);
  print("clamped plate, mid-surface points only", c.frames, r);
  // Measured: 28 times the Kirchhoff deflection at 11 x 11 frames (the bending stiffness left
  // comes from the frame spacing); at 21 x 21 Newton finds no equilibrium from rest.
  EXPECT_TRUE(!r.converged || r.relative_error() > 1.0);
}

// --- rods -------------------------------------------------------------------------------------

TEST(ThinRod, CantileverMatchesEulerBernoulli) {
  RodCase c;  // L = 1 m, r = 0.01 m: shear deflection 2e-4 of the bending one
  for (int n : {6, 11}) {
    c.frames = n;
    print("rod cantilever (convergence)", n, run_rod_cantilever(c));
  }
  c.frames = 21;
  const ThinCaseResult r = run_rod_cantilever(c);
  print("rod cantilever", c.frames, r);
  ASSERT_TRUE(r.converged) << r.message;
  EXPECT_LT(std::abs(r.relative_error()), kTheoryTolerance);
  c.section_rings = 2;  // a finer section rule changes nothing: one ring is already exact
  c.section_angles = 6;
  const ThinCaseResult fine = run_rod_cantilever(c);
  EXPECT_NEAR(fine.measured, r.measured, 1e-6 * r.measured);
}

TEST(ThinRod, TorsionMatchesSaintVenant) {
  RodCase c;
  for (int n : {6, 21}) {
    c.frames = n;
    const ThinCaseResult r = run_rod_torsion(c);
    print("rod torsion", n, r);
    ASSERT_TRUE(r.converged) << r.message;
    EXPECT_LT(std::abs(r.relative_error()), kTheoryTolerance);
  }
}

TEST(ThinRod, TwoPointsPerCellLockInShear) {
  RodCase c;
  c.per_cell = 2;
  const ThinCaseResult r = run_rod_cantilever(c);
  print("rod cantilever, per_cell 2 (locks)", c.frames, r);
  ASSERT_TRUE(r.converged) << r.message;
  EXPECT_LT(r.relative_error(), -0.5);
}

TEST(ThinRod, AxisOnlyMissesBendingAndTorsion) {
  RodCase c;
  c.section_rings = 0;
  const ThinCaseResult bend = run_rod_cantilever(c);
  print("rod cantilever, axis points only", c.frames, bend);
  // Measured: no equilibrium from rest (the bending stiffness at rest is singular).
  EXPECT_TRUE(!bend.converged || std::abs(bend.relative_error()) > 0.5);
  const ThinCaseResult twist = run_rod_torsion(c);
  print("rod torsion, axis points only", c.frames, twist);
  EXPECT_LT(std::abs(twist.measured), 0.01 * twist.theory);  // measured: 4e-8 of G J phi / L
}

// --- any orientation ---------------------------------------------------------------------------

TEST(ThinOrientation, PlateNormalToXAndRodsAlongZAndADiagonalGiveTheSameResults) {
  // The plane-stress basis, the section rule and the uniaxial basis follow the structure: the
  // same plate normal to x, and the same rod along z and along (1, 2, 2) / 3, give the values
  // of the axis-aligned cases to round-off of the solve.
  constexpr double kSameResult = 1e-6;
  PlateCase p;
  p.frames = 11;
  const ThinCaseResult pz = run_plate(p);
  p.normal_axis = 0;
  const ThinCaseResult px = run_plate(p);
  ASSERT_TRUE(px.converged) << px.message;
  EXPECT_NEAR(px.measured, pz.measured, kSameResult * pz.measured);
  RodCase r;
  r.frames = 11;
  const ThinCaseResult bend = run_rod_cantilever(r), twist = run_rod_torsion(r);
  for (const Vec3& d : {Vec3(Vec3::UnitZ()), Vec3(1.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0)}) {
    SCOPED_TRACE(d.transpose());
    r.direction = d;
    const ThinCaseResult b = run_rod_cantilever(r), t = run_rod_torsion(r);
    ASSERT_TRUE(b.converged && t.converged) << b.message << t.message;
    EXPECT_NEAR(b.measured, bend.measured, kSameResult * bend.measured);
    EXPECT_NEAR(t.measured, twist.measured, kSameResult * twist.measured);
  }
}

// --- scene keys -------------------------------------------------------------------------------

std::string body_yaml(const std::string& geometry, const std::string& integration) {
  return "bodies:\n"
         "  - name: b\n"
         "    geometry: " + geometry + "\n"
         "    frames: {grid: [3, 3, 3]}\n"
         "    integration: " + integration + "\n"
         "    material: {young: 1.0e4, poisson: 0.3}\n"
         "    density: 1\n";
}

std::string error_of(const std::string& yaml) {
  try {
    load_scene_from_string(yaml, "thin.yaml");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

TEST(ThinScene, WrongUseNamesFileLineAndKey) {
  const std::string box = "{box: {min: [0, 0, 0], max: [1, 1, 1]}}";
  const std::string e1 = error_of(body_yaml(box, "{per_cell: 2, through_thickness: 2}"));
  EXPECT_NE(e1.find("thin.yaml:5: bodies[0].integration.through_thickness: only a sheet has a thickness"),
            std::string::npos) << e1;
  const std::string e2 = error_of(body_yaml(box, "{section_rings: 1}"));
  EXPECT_NE(e2.find("bodies[0].integration.section_rings: only a rod"), std::string::npos) << e2;
  std::string rod = body_yaml("{rod: {from: [0, 0, 0], to: [1, 0, 0], area: 0.01}}", "{section_angles: 6}");
  rod.replace(rod.find("[3, 3, 3]"), 9, "[3]");
  const std::string e3 = error_of(rod);
  EXPECT_NE(e3.find("section_angles: needs section_rings"), std::string::npos) << e3;
  std::string sheet = body_yaml("{sheet: {min: [0, 0, 0], max: [1, 1, 0], thickness: 0.1}}", "{through_thickness: 11}");
  sheet.replace(sheet.find("[3, 3, 3]"), 9, "[3, 3]");
  const std::string e4 = error_of(sheet);
  EXPECT_NE(e4.find("through_thickness: must be at most 10"), std::string::npos) << e4;
}

TEST(ThinScene, PointsAndLawFollowTheKeys) {
  std::string sheet = body_yaml("{sheet: {min: [0, 0, 0], max: [1, 1, 0], thickness: 0.1}}", "{per_cell: 1, through_thickness: 3}");
  sheet.replace(sheet.find("[3, 3, 3]"), 9, "[3, 3]");
  const Model m = build_model(load_scene_from_string(sheet, "thin.yaml"));
  EXPECT_EQ(m.bodies[0].points.size(), 4 * 3);
  EXPECT_EQ(m.bodies[0].law->name(), "stvk_plane_stress");
  double v = 0.0;
  for (double x : m.bodies[0].points.volume) v += x;
  EXPECT_NEAR(v, 0.1, 1e-12);
  // Off the mid-surface, the weights are those of the foot point: l-bar carries the offset.
  const IntegrationTable& t = m.bodies[0].points;
  for (int s = 0; s < t.size(); ++s)
    for (int e = t.begin(s); e < t.end(s); ++e)
      EXPECT_NEAR((m.rest_position[t.frame[e]] + t.local[e] - t.rest_position[s]).norm(), 0.0, 1e-12);
  std::string plain = body_yaml("{sheet: {min: [0, 0, 0], max: [1, 1, 0], thickness: 0.1}}", "{per_cell: 1}");
  plain.replace(plain.find("[3, 3, 3]"), 9, "[3, 3]");
  EXPECT_EQ(build_model(load_scene_from_string(plain, "thin.yaml")).bodies[0].law->name(), "stvk");
}

}  // namespace
}  // namespace fascia
