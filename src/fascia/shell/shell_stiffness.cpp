#include "fascia/shell/shell_stiffness.hpp"

#include <stdexcept>

#include <Eigen/Dense>

namespace fascia {

namespace {

using Vec2 = Eigen::Vector2d;
using Row9 = Eigen::Matrix<double, 1, 9>;
using Beta = Eigen::Matrix<double, 2, 9>;  ///< beta (x, y) at a node as a map of the 9 DKT DOF

/// \f$\nabla L_i = (y_j - y_k, x_k - x_j) / 2A\f$, (i, j, k) cyclic.
std::array<Vec2, 3> area_coordinate_gradients(const std::array<Vec2, 3>& p) {
  const double two_a = 2.0 * triangle_area(p);
  std::array<Vec2, 3> g;
  for (int i = 0; i < 3; ++i) {
    const Vec2& pj = p[(i + 1) % 3];
    const Vec2& pk = p[(i + 2) % 3];
    g[i] = Vec2(pj.y() - pk.y(), pk.x() - pj.x()) / two_a;
  }
  return g;
}

/// Corner a: \f$\beta = (\theta_y, -\theta_x)\f$.
Beta corner_beta(int a) {
  Beta b = Beta::Zero();
  b(0, 3 * a + 2) = 1.0;
  b(1, 3 * a + 1) = -1.0;
  return b;
}

/// Mid-side of edge (i, j) under the discrete Kirchhoff constraints (see the header).
Beta midside_beta(const std::array<Vec2, 3>& p, int i, int j) {
  const Vec2 e = p[j] - p[i];
  const double l = e.norm();
  const Vec2 s = e / l;
  const Vec2 n(-s.y(), s.x());
  const Beta bi = corner_beta(i), bj = corner_beta(j);
  Row9 beta_s = -0.25 * s.transpose() * (bi + bj);
  beta_s(3 * j) -= 1.5 / l;
  beta_s(3 * i) += 1.5 / l;
  const Row9 beta_n = 0.5 * n.transpose() * (bi + bj);
  return s * beta_s + n * beta_n;
}

}  // namespace

double triangle_area(const std::array<Vec2, 3>& p) {
  const Vec2 a = p[1] - p[0], b = p[2] - p[0];
  return 0.5 * (a.x() * b.y() - a.y() * b.x());
}

Eigen::Matrix3d plane_stress_matrix(double young, double poisson) {
  Eigen::Matrix3d C;
  C << 1.0, poisson, 0.0, poisson, 1.0, 0.0, 0.0, 0.0, 0.5 * (1.0 - poisson);
  return young / (1.0 - poisson * poisson) * C;
}

DktCurvatureMatrix dkt_curvature_matrix(const std::array<Vec2, 3>& p, double xi, double eta) {
  const std::array<double, 3> L = {1.0 - xi - eta, xi, eta};
  const std::array<Vec2, 3> gL = area_coordinate_gradients(p);
  // Six quadratic nodes: corners 0, 1, 2, then mid-sides of edges (0,1), (1,2), (2,0).
  std::array<Vec2, 6> gN;
  std::array<Beta, 6> beta;
  for (int a = 0; a < 3; ++a) {
    gN[a] = (4.0 * L[a] - 1.0) * gL[a];
    beta[a] = corner_beta(a);
    const int b = (a + 1) % 3;
    gN[3 + a] = 4.0 * (L[a] * gL[b] + L[b] * gL[a]);
    beta[3 + a] = midside_beta(p, a, b);
  }
  DktCurvatureMatrix B = DktCurvatureMatrix::Zero();
  for (int m = 0; m < 6; ++m) {
    B.row(0) += gN[m].x() * beta[m].row(0);
    B.row(1) += gN[m].y() * beta[m].row(1);
    B.row(2) += gN[m].y() * beta[m].row(0) + gN[m].x() * beta[m].row(1);
  }
  return B;
}

Eigen::Matrix<double, 9, 9> dkt_bending_matrix(const std::array<Vec2, 3>& p, const ShellMaterial& m) {
  const Eigen::Matrix3d D = m.thickness * m.thickness * m.thickness / 12.0 * plane_stress_matrix(m.young, m.poisson);
  const double area = triangle_area(p);
  // Interior 3-point rule, degree 2: exact for B^T D B with B linear.
  const double gauss[3][2] = {{1.0 / 6.0, 1.0 / 6.0}, {2.0 / 3.0, 1.0 / 6.0}, {1.0 / 6.0, 2.0 / 3.0}};
  Eigen::Matrix<double, 9, 9> K = Eigen::Matrix<double, 9, 9>::Zero();
  for (const auto& g : gauss) {
    const DktCurvatureMatrix B = dkt_curvature_matrix(p, g[0], g[1]);
    K.noalias() += (area / 3.0) * B.transpose() * D * B;
  }
  return K;
}

Eigen::Matrix<double, 4, 6> cst_displacement_gradient_matrix(const std::array<Vec2, 3>& p) {
  const std::array<Vec2, 3> g = area_coordinate_gradients(p);
  Eigen::Matrix<double, 4, 6> G = Eigen::Matrix<double, 4, 6>::Zero();
  for (int a = 0; a < 3; ++a) {
    G(0, 2 * a) = g[a].x();
    G(1, 2 * a) = g[a].y();
    G(2, 2 * a + 1) = g[a].x();
    G(3, 2 * a + 1) = g[a].y();
  }
  return G;
}

Eigen::Matrix<double, 6, 6> cst_membrane_stiffness(const std::array<Vec2, 3>& p, const ShellMaterial& m) {
  const Eigen::Matrix<double, 3, 6> Bm = cst_strain_matrix(p);
  return m.thickness * triangle_area(p) * Bm.transpose() * plane_stress_matrix(m.young, m.poisson) * Bm;
}

Eigen::Matrix<double, 3, 6> cst_strain_matrix(const std::array<Vec2, 3>& p) {
  const std::array<Vec2, 3> g = area_coordinate_gradients(p);
  Eigen::Matrix<double, 3, 6> B = Eigen::Matrix<double, 3, 6>::Zero();
  for (int a = 0; a < 3; ++a) {
    B(0, 2 * a) = g[a].x();
    B(1, 2 * a + 1) = g[a].y();
    B(2, 2 * a) = g[a].y();
    B(2, 2 * a + 1) = g[a].x();
  }
  return B;
}

Eigen::Matrix<double, 1, 6> cst_rotation_row(const std::array<Vec2, 3>& p) {
  const std::array<Vec2, 3> g = area_coordinate_gradients(p);
  Eigen::Matrix<double, 1, 6> r;
  for (int a = 0; a < 3; ++a) {
    r(2 * a) = -0.5 * g[a].y();
    r(2 * a + 1) = 0.5 * g[a].x();
  }
  return r;
}

ShellMatrix shell_local_stiffness(const std::array<Vec2, 3>& p, const ShellMaterial& m) {
  double longest = 0.0;
  for (int a = 0; a < 3; ++a) longest = std::max(longest, (p[(a + 1) % 3] - p[a]).squaredNorm());
  const double area = triangle_area(p);
  if (!(area > 1e-12 * longest)) throw std::invalid_argument("degenerate or inverted shell triangle");
  ShellMatrix K = ShellMatrix::Zero();
  K.topLeftCorner<6, 6>() = cst_membrane_stiffness(p, m);
  const Eigen::Matrix<double, 9, 9> Kb = dkt_bending_matrix(p, m);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      K.block<2, 2>(6 + 3 * a, 6 + 3 * b) += Kb.block<2, 2>(3 * a + 1, 3 * b + 1);
  const double kd = m.drilling * m.young * m.thickness * area;
  const Eigen::Matrix<double, 1, 6> r = cst_rotation_row(p);
  for (int a = 0; a < 3; ++a) {
    Eigen::Matrix<double, 1, 15> g = Eigen::Matrix<double, 1, 15>::Zero();
    g(6 + 3 * a + 2) = 1.0;
    g.head<6>() = -r;
    K.noalias() += kd * g.transpose() * g;
  }
  return K;
}

}  // namespace fascia
