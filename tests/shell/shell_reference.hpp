#pragma once
/// @file
/// Test and benchmark fixture: the shell triangle evaluated by nested forward automatic
/// differentiation of its local DOF d(q), the implementation until its derivatives were written out
/// (shell_kinematics.hpp): \f$\nabla U = J^T K d\f$, \f$\nabla^2 U = J^T K J + \sum_k (K d)_k \nabla^2 d_k\f$,
/// symmetric. An independent reference for the hand-written gradient and Hessian.

#include <array>

#include <unsupported/Eigen/AutoDiff>

#include "fascia/shell/shell_element.hpp"
#include "fascia/shell/shell_kinematics.hpp"

namespace fascia::test {

inline ShellElementEvaluation shell_element_by_nested_automatic_differentiation(const ShellElementRest& rest,
                                                                                const std::array<Vec3, 3>& x,
                                                                                const std::array<Mat3, 3>& R) {
  using Jet1 = Eigen::AutoDiffScalar<Eigen::Matrix<double, 18, 1>>;
  using Jet2 = Eigen::AutoDiffScalar<Eigen::Matrix<Jet1, 18, 1>>;
  Eigen::Matrix<Jet2, 18, 1> dq;
  for (int i = 0; i < 18; ++i) {
    dq(i).value() = Jet1(0.0, 18, i);
    for (int j = 0; j < 18; ++j) dq(i).derivatives()(j) = Jet1(i == j ? 1.0 : 0.0);
  }
  const Eigen::Matrix<Jet2, 15, 1> dj = shell_kinematics::local_dofs<Jet2>(rest, x, R, dq);
  Eigen::Matrix<double, 15, 1> d;
  Eigen::Matrix<double, 15, 18> J;
  for (int k = 0; k < 15; ++k) {
    d(k) = dj(k).value().value();
    J.row(k) = dj(k).value().derivatives().transpose();
  }
  const Eigen::Matrix<double, 15, 1> f = rest.stiffness * d;
  ShellElementEvaluation ev;
  ev.energy = 0.5 * d.dot(f);
  ev.gradient = J.transpose() * f;
  ev.hessian = J.transpose() * rest.stiffness * J;
  for (int k = 0; k < 15; ++k)
    for (int i = 0; i < 18; ++i) ev.hessian.row(i) += f(k) * dj(k).derivatives()(i).derivatives().transpose();
  ev.hessian = (0.5 * (ev.hessian + ev.hessian.transpose())).eval();
  return ev;
}

}  // namespace fascia::test
