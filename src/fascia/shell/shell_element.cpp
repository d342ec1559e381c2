#include "fascia/shell/shell_element.hpp"

#include <cmath>
#include <stdexcept>

#include <Eigen/Dense>
#include <unsupported/Eigen/AutoDiff>

#include "fascia/math/rotation.hpp"
#include "fascia/shell/shell_kinematics.hpp"

namespace fascia {

namespace {

using namespace shell_kinematics;
using LocalDofs = Eigen::Matrix<double, 15, 1>;
using LocalJacobian = Eigen::Matrix<double, 15, 18>;

/// The current configuration in the element frame: the node offsets from the centroid and the
/// local rotations \f$\theta_a\f$.
struct LocalConfiguration {
  std::array<Vec3, 3> offset;
  std::array<Vec3, 3> theta;
  LocalDofs dofs;
};

LocalConfiguration local_configuration(const ShellElementRest& rest, const Mat3& Re, const std::array<Vec3, 3>& x,
                                       const std::array<Mat3, 3>& R) {
  LocalConfiguration l;
  const Vec3 c = (x[0] + x[1] + x[2]) * (1.0 / 3.0);
  const Mat3 ReT = Re.transpose();
  for (int a = 0; a < 3; ++a) {
    l.offset[a] = x[a] - c;
    const Vec3 p = ReT * l.offset[a];
    l.dofs(2 * a) = p(0) - rest.local[a].x();
    l.dofs(2 * a + 1) = p(1) - rest.local[a].y();
    l.theta[a] = rotation_vector<double>(quaternion_of<double>(Mat3(ReT * (R[a] * rest.node_to_element[a]))));
    l.dofs.segment<3>(6 + 3 * a) = l.theta[a];
  }
  return l;
}

/// J = dd/dq (shell_kinematics.hpp, "Jacobian of the local DOF").
LocalJacobian local_jacobian(const FrameAndSpin<double>& fs, const LocalConfiguration& l) {
  LocalJacobian J = LocalJacobian::Zero();
  const Mat3 ReT = fs.frame.transpose();
  const Spin<double>& W = fs.spin;
  for (int a = 0; a < 3; ++a) {
    const Eigen::Matrix<double, 2, 9> turn = ReT.topRows<2>() * skew(l.offset[a]) * W;
    const Mat3 JinvReT = inverse_left_jacobian<double>(l.theta[a]) * ReT;
    const Eigen::Matrix<double, 3, 9> spin_rows = -JinvReT * W;
    for (int b = 0; b < 3; ++b) {
      J.block<2, 3>(2 * a, 6 * b) = ReT.topRows<2>() * ((a == b ? 1.0 : 0.0) - 1.0 / 3.0) + turn.middleCols<3>(3 * b);
      J.block<3, 3>(6 + 3 * a, 6 * b) = spin_rows.middleCols<3>(3 * b);
    }
    J.block<3, 3>(6 + 3 * a, 6 * a + 3) = JinvReT;
  }
  return J;
}

/// \f$\partial (J_l^{-1}(\theta)^T f) / \partial \theta\f$, by a forward jet of three directions.
Mat3 inverse_left_jacobian_rate(const Vec3& theta, const Vec3& f) {
  using Jet3 = Eigen::AutoDiffScalar<Vec3>;
  V3<Jet3> t;
  for (int k = 0; k < 3; ++k) t(k) = Jet3(theta(k), 3, k);
  const V3<Jet3> y = inverse_left_jacobian<Jet3>(t).transpose() * f.cast<Jet3>();
  Mat3 D;
  for (int k = 0; k < 3; ++k) D.row(k) = y(k).derivatives().transpose();
  return D;
}

/// \f$\sum_k f_k \nabla^2 d_k\f$ up to an antisymmetric part: the derivative of
/// \f$g(q) = J(q)^T f\f$ at fixed f (local_force_gradient).
/// - Through the positions, by a forward jet of six directions, the edges \f$x_1 - x_0\f$ and
///   \f$x_2 - x_0\f$: g only sees differences of positions, so \f$\partial g / \partial x_0 = -(\partial g /
///   \partial x_1 + \partial g / \partial x_2)\f$.
/// - Through the local rotations \f$\theta_a\f$, which enter g only by \f$v_a = R_e J_l^{-1}(\theta_a)^T
///   f_{\theta,a}\f$: \f$\partial g / \partial \theta_a\f$ times their Jacobian, the rows of J.
ShellMatrix18 geometric_hessian(const ShellElementRest& rest, const std::array<Vec3, 3>& x, const FrameAndSpin<double>& fs,
                                const LocalConfiguration& l, const LocalJacobian& J, const LocalDofs& f,
                                const std::array<Vec3, 3>& rotation_force) {
  using Jet6 = Eigen::AutoDiffScalar<Eigen::Matrix<double, 6, 1>>;
  std::array<V3<Jet6>, 3> xj, rj;
  xj[0] = x[0].cast<Jet6>();
  for (int k = 0; k < 3; ++k) {
    xj[1](k) = Jet6(x[1](k), 6, k);
    xj[2](k) = Jet6(x[2](k), 6, 3 + k);
  }
  const FrameAndSpin<Jet6> fsj = frame_and_spin<Jet6>(rest, xj);
  const V3<Jet6> c = (xj[0] + xj[1] + xj[2]) * Jet6(1.0 / 3.0);
  for (int a = 0; a < 3; ++a) rj[a] = xj[a] - c;
  const Eigen::Matrix<Jet6, 18, 1> g = local_force_gradient<Jet6>(fsj, rj, rotation_force, f);
  Eigen::Matrix<double, 18, 6> edges;
  for (int i = 0; i < 18; ++i) edges.row(i) = g(i).derivatives().transpose();
  ShellMatrix18 H = ShellMatrix18::Zero();
  H.middleCols<3>(0) = -(edges.leftCols<3>() + edges.rightCols<3>());
  H.middleCols<3>(6) = edges.leftCols<3>();
  H.middleCols<3>(12) = edges.rightCols<3>();
  const Spin<double>& W = fs.spin;
  for (int a = 0; a < 3; ++a) {
    const Mat3 dv = fs.frame * inverse_left_jacobian_rate(l.theta[a], f.segment<3>(6 + 3 * a));
    Eigen::Matrix<double, 18, 3> by_theta = Eigen::Matrix<double, 18, 3>::Zero();
    for (int b = 0; b < 3; ++b) by_theta.middleRows<3>(6 * b) = -W.middleCols<3>(3 * b).transpose() * dv;
    by_theta.middleRows<3>(6 * a + 3) = dv;
    H.noalias() += by_theta * J.middleRows<3>(6 + 3 * a);
  }
  return H;
}

/// The local energy U(d), its gradient f = dU/dd and (on request) its Hessian.
struct LocalEnergy {
  double energy = 0.0;
  LocalDofs force = LocalDofs::Zero();
  ShellMatrix stiffness = ShellMatrix::Zero();
};

/// The Green-Lagrange membrane (shell_stiffness.hpp, ShellMembraneStrain::Green) added to e: with
/// \f$h = G d_m\f$, \f$E = (h_0 + \tfrac12(h_0^2 + h_2^2),\ h_3 + \tfrac12(h_1^2 + h_3^2),\ h_1 + h_2 + h_0 h_1 + h_2 h_3)\f$,
/// \f$S = tAC\,E\f$, \f$W_m = \tfrac12 E \cdot S\f$, \f$\partial W_m/\partial h = A^T S\f$ (A = dE/dh) and
/// \f$\partial^2 W_m/\partial h^2 = A^T\, tAC\, A + \sum_k S_k\, \partial^2 E_k/\partial h^2\f$.
void add_green_membrane(const ShellElementRest& rest, const LocalDofs& d, bool hessian, LocalEnergy& e) {
  const Eigen::Matrix<double, 4, 6>& G = rest.displacement_gradient;
  const Eigen::Vector4d h = G * d.head<6>();
  const Eigen::Vector3d E(h(0) + 0.5 * (h(0) * h(0) + h(2) * h(2)), h(3) + 0.5 * (h(1) * h(1) + h(3) * h(3)),
                          h(1) + h(2) + h(0) * h(1) + h(2) * h(3));
  const Eigen::Vector3d S = rest.membrane_modulus * E;
  Eigen::Matrix<double, 3, 4> A;
  A << 1.0 + h(0), 0.0, h(2), 0.0,  //
      0.0, h(1), 0.0, 1.0 + h(3),   //
      h(1), 1.0 + h(0), 1.0 + h(3), h(2);
  e.energy += 0.5 * E.dot(S);
  e.force.head<6>() += G.transpose() * (A.transpose() * S);
  if (!hessian) return;
  Eigen::Matrix4d Hh = A.transpose() * rest.membrane_modulus * A;
  Hh(0, 0) += S(0);
  Hh(2, 2) += S(0);
  Hh(1, 1) += S(1);
  Hh(3, 3) += S(1);
  Hh(0, 1) += S(2);
  Hh(1, 0) += S(2);
  Hh(2, 3) += S(2);
  Hh(3, 2) += S(2);
  e.stiffness.topLeftCorner<6, 6>() += G.transpose() * Hh * G;
}

LocalEnergy local_energy(const ShellElementRest& rest, const LocalDofs& d, bool hessian) {
  LocalEnergy e;
  e.force = rest.stiffness * d;
  e.energy = 0.5 * d.dot(e.force);
  if (hessian) e.stiffness = rest.stiffness;
  if (rest.membrane == ShellMembraneStrain::Green) add_green_membrane(rest, d, hessian, e);
  return e;
}

}  // namespace

Mat3 shell_element_frame(const Vec3& x0, const Vec3& x1, const Vec3& x2) { return element_frame<double>(x0, x1, x2); }

ShellElementRest make_shell_element(const std::array<int, 3>& node, const std::array<Vec3, 3>& x,
                                    const std::array<Mat3, 3>& R, const ShellMaterial& material) {
  ShellElementRest e;
  e.node = node;
  e.centroid = (x[0] + x[1] + x[2]) / 3.0;
  // The same offsets as the callers pass (shell_forces.cpp), so that d = 0 at rest exactly.
  std::array<Vec3, 3> y;
  for (int a = 0; a < 3; ++a) y[a] = (x[a] - e.centroid) + Vec3::Zero();
  try {
    e.frame = shell_element_frame(y[0], y[1], y[2]);
  } catch (const std::domain_error&) {
    throw std::invalid_argument("degenerate shell triangle (its three nodes are collinear)");
  }
  const Vec3 c = (y[0] + y[1] + y[2]) / 3.0;
  for (int a = 0; a < 3; ++a) {
    e.local[a] = (e.frame.transpose() * (y[a] - c)).head<2>();
    e.node_to_element[a] = R[a].transpose() * e.frame;
  }
  e.area = triangle_area(e.local);
  Eigen::Matrix2d edges;
  edges.col(0) = e.local[1] - e.local[0];
  edges.col(1) = e.local[2] - e.local[0];
  e.rest_edges_inverse = edges.inverse();
  e.stiffness = shell_local_stiffness(e.local, material);
  e.membrane = material.membrane;
  if (e.membrane == ShellMembraneStrain::Green) {
    e.stiffness.topLeftCorner<6, 6>() -= cst_membrane_stiffness(e.local, material);
    e.displacement_gradient = cst_displacement_gradient_matrix(e.local);
    e.membrane_modulus = material.thickness * e.area * plane_stress_matrix(material.young, material.poisson);
  }
  return e;
}

LocalDofs shell_local_dofs(const ShellElementRest& rest, const std::array<Vec3, 3>& x, const std::array<Mat3, 3>& R) {
  return local_configuration(rest, corotated_frame<double>(rest, x), x, R).dofs;
}

ShellElementEvaluation shell_element(const ShellElementRest& rest, const std::array<Vec3, 3>& x,
                                     const std::array<Mat3, 3>& R, const ShellElementRequest& request) {
  ShellElementEvaluation ev;
  if (!request.gradient && !request.hessian) {
    ev.energy = local_energy(rest, shell_local_dofs(rest, x, R), false).energy;
    return ev;
  }
  const FrameAndSpin<double> fs = frame_and_spin<double>(rest, x);
  const LocalConfiguration l = local_configuration(rest, fs.frame, x, R);
  const LocalEnergy local = local_energy(rest, l.dofs, request.hessian);
  const LocalDofs& f = local.force;
  ev.energy = local.energy;
  const std::array<Vec3, 3> rotation_force = rotation_forces(l.theta, f);
  ev.gradient = local_force_gradient<double>(fs, l.offset, rotation_force, f);
  if (request.hessian) {
    const LocalJacobian J = local_jacobian(fs, l);
    ev.hessian.noalias() = J.transpose() * local.stiffness * J;
    if (!request.material_only) ev.hessian += geometric_hessian(rest, x, fs, l, J, f, rotation_force);
    ev.hessian = (0.5 * (ev.hessian + ev.hessian.transpose())).eval();
  }
  return ev;
}

}  // namespace fascia
