#include "fascia/shell/shell_element.hpp"

#include <cmath>
#include <stdexcept>

#include <Eigen/Dense>
#include <unsupported/Eigen/AutoDiff>

namespace fascia {

namespace {

using Jet1 = Eigen::AutoDiffScalar<Eigen::Matrix<double, 18, 1>>;  ///< value, gradient
using Jet2 = Eigen::AutoDiffScalar<Eigen::Matrix<Jet1, 18, 1>>;    ///< value, gradient, Hessian
using LocalDofs = Eigen::Matrix<double, 15, 1>;

double value_of(double x) { return x; }
template <class D>
double value_of(const Eigen::AutoDiffScalar<D>& x) {
  return value_of(x.value());
}

template <class S>
using V3 = Eigen::Matrix<S, 3, 1>;
template <class S>
using M3 = Eigen::Matrix<S, 3, 3>;

/// \f$R_e = [e_1\, e_2\, n]\f$ of the header.
template <class S>
M3<S> element_frame(const V3<S>& x0, const V3<S>& x1, const V3<S>& x2) {
  using std::sqrt;
  const V3<S> a = x1 - x0;
  V3<S> n = a.cross(x2 - x0);
  const S nn = n.dot(n);
  const S aa = a.dot(a);
  if (!(value_of(nn) > 1e-24 * value_of(aa) * value_of(aa)))
    throw std::domain_error("shell triangle collapsed to a line: its frame is undefined");
  n /= sqrt(nn);
  const V3<S> e1 = a / sqrt(aa);
  M3<S> R;
  R.col(0) = e1;
  R.col(1) = n.cross(e1);
  R.col(2) = n;
  return R;
}

/// The corotated frame of the header: the provisional frame turned by the polar rotation of F_2.
template <class S>
M3<S> corotated_frame(const ShellElementRest& rest, const std::array<V3<S>, 3>& x) {
  using std::sqrt;
  const M3<S> P = element_frame<S>(x[0], x[1], x[2]);
  const V3<S> a = x[1] - x[0], b = x[2] - x[0];
  Eigen::Matrix<S, 2, 2> Y;
  Y << P.col(0).dot(a), P.col(0).dot(b), P.col(1).dot(a), P.col(1).dot(b);
  const Eigen::Matrix<S, 2, 2> F = Y * rest.rest_edges_inverse.cast<S>();
  const S cs = F(0, 0) + F(1, 1), sn = F(1, 0) - F(0, 1);
  const S r = sqrt(cs * cs + sn * sn);
  if (!(value_of(r) > 0.0)) throw std::domain_error("shell triangle with an undefined in-plane rotation");
  const S c = cs / r, s = sn / r;
  M3<S> R;
  R.col(0) = P.col(0) * c + P.col(1) * s;
  R.col(1) = P.col(1) * c - P.col(0) * s;
  R.col(2) = P.col(2);
  return R;
}

/// Unit quaternion (w, x, y, z) of a rotation matrix: the trace formula near the identity, else
/// Shepperd's choice of the largest diagonal entry (all branches are smooth where they are used).
template <class S>
Eigen::Matrix<S, 4, 1> quaternion_of(const M3<S>& M) {
  using std::sqrt;
  Eigen::Matrix<S, 4, 1> q;
  const S tr = M(0, 0) + M(1, 1) + M(2, 2);
  const double d0 = value_of(M(0, 0)), d1 = value_of(M(1, 1)), d2 = value_of(M(2, 2));
  if (value_of(tr) > -0.5) {
    const S w = 0.5 * sqrt(1.0 + tr);
    const S k = 0.25 / w;
    q << w, (M(2, 1) - M(1, 2)) * k, (M(0, 2) - M(2, 0)) * k, (M(1, 0) - M(0, 1)) * k;
  } else if (d0 >= d1 && d0 >= d2) {
    const S x = 0.5 * sqrt(1.0 + M(0, 0) - M(1, 1) - M(2, 2));
    const S k = 0.25 / x;
    q << (M(2, 1) - M(1, 2)) * k, x, (M(0, 1) + M(1, 0)) * k, (M(0, 2) + M(2, 0)) * k;
  } else if (d1 >= d2) {
    const S y = 0.5 * sqrt(1.0 - M(0, 0) + M(1, 1) - M(2, 2));
    const S k = 0.25 / y;
    q << (M(0, 2) - M(2, 0)) * k, (M(0, 1) + M(1, 0)) * k, y, (M(1, 2) + M(2, 1)) * k;
  } else {
    const S z = 0.5 * sqrt(1.0 - M(0, 0) - M(1, 1) + M(2, 2));
    const S k = 0.25 / z;
    q << (M(1, 0) - M(0, 1)) * k, (M(0, 2) + M(2, 0)) * k, (M(1, 2) + M(2, 1)) * k, z;
  }
  return q;
}

/// Rotation vector of a quaternion: \f$2\,\mathrm{atan2}(|v|, w)\, v/|v|\f$; for
/// \f$r = |v|^2/w^2 < 10^{-4}\f$ the series \f$\tfrac{2}{w}(1 - r/3 + r^2/5 - r^3/7 + r^4/9)\, v\f$
/// (truncation below \f$10^{-20}\f$), smooth at zero where |v| is not.
template <class S>
V3<S> rotation_vector(Eigen::Matrix<S, 4, 1> q) {
  using std::atan2;
  using std::sqrt;
  if (value_of(q(0)) < 0.0) q = q * S(-1.0);
  const V3<S> v = q.template tail<3>();
  const S t = v.dot(v);
  const S w2 = q(0) * q(0);
  if (value_of(t) < 1e-4 * value_of(w2)) {
    const S r = t / w2;
    const S f = (1.0 + r * (-1.0 / 3.0 + r * (1.0 / 5.0 + r * (-1.0 / 7.0 + r * (1.0 / 9.0))))) / q(0);
    return v * (S(2.0) * f);
  }
  const S s = sqrt(t);
  return v * (S(2.0) * atan2(s, q(0)) / s);
}

template <class S>
M3<S> skew_of(const V3<S>& t) {
  M3<S> K;
  K << S(0.0), -t(2), t(1), t(2), S(0.0), -t(0), -t(1), t(0), S(0.0);
  return K;
}

/// The 15 local DOF at \f$x_a + \delta x_a\f$, \f$(I + [\delta\theta_a] + \tfrac12[\delta\theta_a]^2) R_a\f$.
template <class S>
Eigen::Matrix<S, 15, 1> local_dofs(const ShellElementRest& rest, const std::array<Vec3, 3>& x,
                                   const std::array<Mat3, 3>& R, const Eigen::Matrix<S, 18, 1>& dq) {
  std::array<V3<S>, 3> xs;
  for (int a = 0; a < 3; ++a) xs[a] = x[a].cast<S>() + dq.template segment<3>(6 * a);
  const M3<S> Re = corotated_frame<S>(rest, xs);
  const V3<S> c = (xs[0] + xs[1] + xs[2]) * S(1.0 / 3.0);
  const M3<S> ReT = Re.transpose();
  Eigen::Matrix<S, 15, 1> d;
  for (int a = 0; a < 3; ++a) {
    const V3<S> p = ReT * (xs[a] - c);
    d(2 * a) = p(0) - rest.local[a].x();
    d(2 * a + 1) = p(1) - rest.local[a].y();
    const M3<S> K = skew_of<S>(dq.template segment<3>(6 * a + 3));
    const M3<S> E = M3<S>::Identity() + K + (K * K) * S(0.5);
    const M3<S> Rl = ReT * (E * (R[a] * rest.node_to_element[a]).cast<S>());
    d.template segment<3>(6 + 3 * a) = rotation_vector<S>(quaternion_of<S>(Rl));
  }
  return d;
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
  return e;
}

LocalDofs shell_local_dofs(const ShellElementRest& rest, const std::array<Vec3, 3>& x, const std::array<Mat3, 3>& R) {
  return local_dofs<double>(rest, x, R, Eigen::Matrix<double, 18, 1>::Zero());
}

ShellElementEvaluation shell_element(const ShellElementRest& rest, const std::array<Vec3, 3>& x,
                                     const std::array<Mat3, 3>& R, const ShellElementRequest& request) {
  ShellElementEvaluation ev;
  LocalDofs d;
  Eigen::Matrix<double, 15, 18> J;
  std::array<ShellMatrix18, 15> H;
  if (request.hessian) {
    Eigen::Matrix<Jet2, 18, 1> dq;
    for (int i = 0; i < 18; ++i) {
      dq(i).value() = Jet1(0.0, 18, i);
      for (int j = 0; j < 18; ++j) dq(i).derivatives()(j) = Jet1(i == j ? 1.0 : 0.0);
    }
    const Eigen::Matrix<Jet2, 15, 1> dj = local_dofs<Jet2>(rest, x, R, dq);
    for (int k = 0; k < 15; ++k) {
      d(k) = dj(k).value().value();
      J.row(k) = dj(k).value().derivatives().transpose();
      for (int i = 0; i < 18; ++i) H[k].row(i) = dj(k).derivatives()(i).derivatives().transpose();
    }
  } else if (request.gradient) {
    Eigen::Matrix<Jet1, 18, 1> dq;
    for (int i = 0; i < 18; ++i) dq(i) = Jet1(0.0, 18, i);
    const Eigen::Matrix<Jet1, 15, 1> dj = local_dofs<Jet1>(rest, x, R, dq);
    for (int k = 0; k < 15; ++k) {
      d(k) = dj(k).value();
      J.row(k) = dj(k).derivatives().transpose();
    }
  } else {
    d = shell_local_dofs(rest, x, R);
  }
  const LocalDofs f = rest.stiffness * d;
  ev.energy = 0.5 * d.dot(f);
  if (request.gradient || request.hessian) ev.gradient = J.transpose() * f;
  if (request.hessian) {
    ev.hessian = J.transpose() * rest.stiffness * J;
    if (!request.material_only)
      for (int k = 0; k < 15; ++k) ev.hessian += f(k) * H[k];
    ev.hessian = (0.5 * (ev.hessian + ev.hessian.transpose())).eval();
  }
  return ev;
}

}  // namespace fascia
