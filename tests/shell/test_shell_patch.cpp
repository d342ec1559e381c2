/// @file
/// Patch tests on an irregular mesh of the flat element's two parts: the CST membrane under a
/// uniform strain and the DKT plate under a constant curvature (Batoz, Bathe & Ho 1980: DKT
/// passes it). The boundary nodes get the exact field, the interior nodes are solved for and must
/// come out exact. Also: the DKT curvature matrix reproduces constant curvatures pointwise, and the
/// full corotational model keeps a uniform in-plane stretch exact.

#include <gtest/gtest.h>

#include <random>

#include <Eigen/Dense>

#include "fascia/builders/shell_builder.hpp"
#include "fascia/forces/shell_forces.hpp"
#include "fascia/sim/simulation.hpp"
#include "util/tolerance.hpp"

namespace fascia {
namespace {

using Vec2 = Eigen::Vector2d;

/// Required agreement with the exact field (the linear solve's round-off).
constexpr double kPatchTolerance = 1e-9;

/// A 4 x 4 sheet triangulation with interior nodes moved randomly by up to 30 % of a cell.
ShellMesh irregular_mesh(std::vector<char>& boundary) {
  SheetShape sheet;
  sheet.min = Vec3::Zero();
  sheet.max = Vec3(2.0, 1.5, 0.0);
  ShellMesh m = sheet_mesh(sheet, 4, 4);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  boundary.assign(m.nodes.size(), 0);
  for (std::size_t a = 0; a < m.nodes.size(); ++a) {
    const int i = static_cast<int>(a) % 5, j = static_cast<int>(a) / 5;
    if (i == 0 || i == 4 || j == 0 || j == 4) {
      boundary[a] = 1;
    } else {
      m.nodes[a].x() += u(rng) * 0.5;
      m.nodes[a].y() += u(rng) * 0.375;
    }
  }
  return m;
}

std::array<Vec2, 3> corners(const ShellMesh& m, const std::array<int, 3>& t) {
  return {m.nodes[t[0]].head<2>(), m.nodes[t[1]].head<2>(), m.nodes[t[2]].head<2>()};
}

ShellMaterial material() {
  ShellMaterial m;
  m.young = 2.0e5;
  m.poisson = 0.3;
  m.thickness = 0.05;
  return m;
}

/// Solves K u = 0 for the free DOF with the prescribed ones given; returns the whole vector.
Eigen::VectorXd solve_interior(const Eigen::MatrixXd& K, const Eigen::VectorXd& exact, const std::vector<char>& prescribed) {
  std::vector<int> free;
  for (int i = 0; i < K.rows(); ++i)
    if (!prescribed[i]) free.push_back(i);
  Eigen::MatrixXd Kff(free.size(), free.size());
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(free.size()));
  for (std::size_t a = 0; a < free.size(); ++a) {
    for (std::size_t b = 0; b < free.size(); ++b) Kff(a, b) = K(free[a], free[b]);
    for (int j = 0; j < K.cols(); ++j)
      if (prescribed[j]) rhs[a] -= K(free[a], j) * exact[j];
  }
  const Eigen::VectorXd uf = Kff.ldlt().solve(rhs);
  Eigen::VectorXd u = exact;
  for (std::size_t a = 0; a < free.size(); ++a) u[free[a]] = uf[a];
  return u;
}

TEST(ShellPatch, MembraneUniformStrainIsExactOnAnIrregularMesh) {
  std::vector<char> boundary;
  const ShellMesh m = irregular_mesh(boundary);
  const int n = static_cast<int>(m.nodes.size());
  const ShellMaterial mat = material();
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  for (const auto& t : m.triangles) {
    const auto p = corners(m, t);
    const Eigen::Matrix<double, 3, 6> B = cst_strain_matrix(p);
    const Eigen::Matrix<double, 6, 6> Ke = mat.thickness * triangle_area(p) * B.transpose() * plane_stress_matrix(mat.young, mat.poisson) * B;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) K.block<2, 2>(2 * t[a], 2 * t[b]) += Ke.block<2, 2>(2 * a, 2 * b);
  }
  Eigen::Matrix2d G;
  G << 1e-3, 4e-4, -2e-4, -5e-4;  // uniform displacement gradient (strain and rotation)
  const Vec2 c(3e-4, -1e-4);
  Eigen::VectorXd exact(2 * n);
  std::vector<char> prescribed(2 * n, 0);
  for (int a = 0; a < n; ++a) {
    exact.segment<2>(2 * a) = c + G * m.nodes[a].head<2>();
    prescribed[2 * a] = prescribed[2 * a + 1] = boundary[a];
  }
  const Eigen::VectorXd u = solve_interior(K, exact, prescribed);
  EXPECT_LT((u - exact).norm(), kPatchTolerance * exact.norm());
}

/// Constant curvature field \f$w = w_0 + a x + b y + \tfrac12 (k_1 x^2 + 2 k_3 x y + k_2 y^2)\f$,
/// nodal DOF \f$(w, \theta_x = w_{,y}, \theta_y = -w_{,x})\f$.
struct CurvatureField {
  double w0 = 1e-3, a = 2e-3, b = -1e-3, k1 = 0.02, k2 = -0.01, k3 = 0.015;
  Eigen::Vector3d dofs(const Vec2& p) const {
    const double x = p.x(), y = p.y();
    const double w = w0 + a * x + b * y + 0.5 * (k1 * x * x + 2 * k3 * x * y + k2 * y * y);
    return {w, b + k3 * x + k2 * y, -(a + k1 * x + k3 * y)};
  }
  /// \f$\kappa = (\beta_{x,x}, \beta_{y,y}, \beta_{x,y} + \beta_{y,x})\f$ with \f$\beta = -\nabla w\f$.
  Eigen::Vector3d curvature() const { return {-k1, -k2, -2 * k3}; }
};

TEST(ShellPatch, DktCurvatureMatrixReproducesConstantCurvature) {
  std::vector<char> boundary;
  const ShellMesh m = irregular_mesh(boundary);
  const CurvatureField field;
  for (const auto& t : m.triangles) {
    const auto p = corners(m, t);
    Eigen::Matrix<double, 9, 1> d;
    for (int a = 0; a < 3; ++a) d.segment<3>(3 * a) = field.dofs(p[a]);
    for (const Vec2& s : {Vec2(1.0 / 3, 1.0 / 3), Vec2(0.1, 0.7), Vec2(0.0, 0.0), Vec2(0.5, 0.5)})
      EXPECT_LT((dkt_curvature_matrix(p, s.x(), s.y()) * d - field.curvature()).norm(), 1e-12 * field.curvature().norm());
  }
}

TEST(ShellPatch, DktConstantCurvatureIsExactOnAnIrregularMesh) {
  std::vector<char> boundary;
  const ShellMesh m = irregular_mesh(boundary);
  const int n = static_cast<int>(m.nodes.size());
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(3 * n, 3 * n);
  for (const auto& t : m.triangles) {
    const Eigen::Matrix<double, 9, 9> Ke = dkt_bending_matrix(corners(m, t), material());
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) K.block<3, 3>(3 * t[a], 3 * t[b]) += Ke.block<3, 3>(3 * a, 3 * b);
  }
  const CurvatureField field;
  Eigen::VectorXd exact(3 * n);
  std::vector<char> prescribed(3 * n, 0);
  for (int a = 0; a < n; ++a) {
    exact.segment<3>(3 * a) = field.dofs(m.nodes[a].head<2>());
    for (int k = 0; k < 3; ++k) prescribed[3 * a + k] = boundary[a];
  }
  const Eigen::VectorXd u = solve_interior(K, exact, prescribed);
  EXPECT_LT((u - exact).norm(), kPatchTolerance * exact.norm());
}

TEST(ShellPatch, CorotationalModelKeepsAUniformStretchExact) {
  // Boundary nodes translated by a uniform stretch (rotations free), interior solved by the
  // static Newton solver of the full nonlinear model: the CST strain is the exact uniform one,
  // the drilling and bending parts stay at zero, so the interior nodes follow the stretch.
  std::vector<char> boundary;
  ShellMesh mesh = irregular_mesh(boundary);
  const std::vector<Vec3> nodes = mesh.nodes;
  Model model;
  const int body = add_shell_body(model, "sheet", SheetShape{}, make_shell_body(std::move(mesh), material(), 1000.0));
  const Mat3 G = Vec3(0.02, -0.01, 0.0).asDiagonal();
  for (std::size_t a = 0; a < nodes.size(); ++a) {
    if (!boundary[a]) continue;
    Constraint c;
    c.kind = ConstraintKind::Translate;
    c.body = body;
    c.frames = {static_cast<int>(a)};
    c.dofs = {true, true, true, false, false, false};
    c.translation = G * nodes[a];
    model.constraints.push_back(c);
  }
  model.solver.tolerance = 1e-12;
  const RunResult run = run_simulation(model);
  ASSERT_TRUE(run.report.converged) << run.report.message;
  double worst = 0.0;
  for (std::size_t a = 0; a < nodes.size(); ++a) worst = std::max(worst, (run.state.displacement[a] - G * nodes[a]).norm());
  EXPECT_LT(worst, 1e-8 * (G * Vec3(2.0, 1.5, 0.0)).norm());
}

}  // namespace
}  // namespace fascia
