#pragma once
/// @file
/// The corotational shell triangle's kinematics, templated on the scalar type: the element
/// frame, its spin (the frame's angular velocity as a linear map of the node velocities), the 15
/// local DOF, and the gradient of \f$f \cdot d\f$ for given local forces f. shell_element.cpp
/// evaluates them in double (energy, gradient, the material Hessian \f$J^T K J\f$) and once in a
/// first-order forward jet (the geometric Hessian); tests evaluate local_dofs in nested jets as an
/// independent reference.
///
/// Notation (shell_element.hpp): node positions \f$x_a\f$ relative to the rest centroid, node
/// rotations \f$R_a\f$, increments \f$x_a + \delta x_a\f$ and \f$R_a \to \exp([\delta\theta_a]_\times) R_a\f$.
///
/// **Spin.** With the provisional frame \f$P = [e_1, e_2, n]\f$ (\f$a = x_1 - x_0\f$, \f$b = x_2 - x_0\f$,
/// \f$N = a \times b\f$) a variation turns P by \f$\omega_P = e_1 \alpha_1 + e_2 \alpha_2 + n \alpha_3\f$ with
/// \f$\alpha_3 = e_2 \cdot \delta a / |a|\f$, \f$\alpha_1 = -e_2 \cdot \delta N / |N|\f$, \f$\alpha_2 = e_1 \cdot \delta N / |N|\f$
/// (\f$e \cdot \delta N = \delta a \cdot (b \times e) + \delta b \cdot (e \times a)\f$). The corotated frame
/// \f$R_e = P R_z(\psi)\f$ turns by \f$\omega = \omega_P + n\, \delta\psi\f$, where
/// \f$\delta\psi = (c\, \delta s - s\, \delta c) / (c^2 + s^2)\f$ from \f$\delta F = \delta Y\, \bar Y^{-1}\f$ and
/// \f$\delta Y_{ij} = \omega_P \cdot (e_i \times v_j) + e_i \cdot \delta v_j\f$ (\f$v_0 = a\f$, \f$v_1 = b\f$).
/// spin() returns the 3 x 9 matrix W with \f$\omega = W (\delta x_0, \delta x_1, \delta x_2)\f$.
///
/// **Jacobian of the local DOF.** With \f$r_a = x_a - c\f$:
/// - in-plane: \f$\delta p_a = R_e^T(\delta x_a - \delta c + [r_a]_\times \omega)\f$, rows 0 and 1;
/// - rotations: \f$R_l = R_e^T R_a \bar R_a^T \bar R_e\f$ is turned on the left by
///   \f$\eta = R_e^T(\delta\theta_a - \omega)\f$, so \f$\delta\theta_a = J_l^{-1}(\theta_a)\, \eta\f$ with the inverse
///   left Jacobian of SO(3), \f$J_l^{-1}(\theta) = I - \tfrac12[\theta]_\times + \gamma(|\theta|)[\theta]_\times^2\f$,
///   \f$\gamma(\phi) = (1 - \tfrac{\phi}{2}\cot\tfrac{\phi}{2}) / \phi^2\f$ (series near 0).
///
/// **Gradient of \f$f \cdot d\f$** (local_force_gradient): with \f$u_a = R_e (f_{u,a}, f_{v,a}, 0)\f$,
/// \f$v_a = R_e J_l^{-1}(\theta_a)^T f_{\theta,a}\f$ and the moment \f$m = \sum_a (u_a \times r_a - v_a)\f$:
/// \f$g_{x_b} = u_b - \tfrac13 \sum_a u_a + W_b^T m\f$, \f$g_{\theta_a} = v_a\f$.

#include <array>
#include <cmath>
#include <stdexcept>

#include <Eigen/Core>

#include "fascia/shell/shell_element.hpp"

namespace fascia::shell_kinematics {

inline double value_of(double x) { return x; }
template <class S>
double value_of(const S& x) {
  return value_of(x.value());
}

template <class S>
using V3 = Eigen::Matrix<S, 3, 1>;
template <class S>
using M3 = Eigen::Matrix<S, 3, 3>;
template <class S>
using Spin = Eigen::Matrix<S, 3, 9>;
template <class S>
using Row9 = Eigen::Matrix<S, 1, 9>;

/// \f$R_e = [e_1\, e_2\, n]\f$, the provisional frame of shell_element.hpp.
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

/// Cosine and sine (unnormalised) of the polar angle \f$\psi\f$ of \f$F_2\f$ in the provisional frame P.
template <class S>
Eigen::Matrix<S, 2, 2> in_plane_gradient(const ShellElementRest& rest, const M3<S>& P, const V3<S>& a, const V3<S>& b) {
  Eigen::Matrix<S, 2, 2> Y;
  Y << P.col(0).dot(a), P.col(0).dot(b), P.col(1).dot(a), P.col(1).dot(b);
  return Y * rest.rest_edges_inverse.cast<S>();
}

/// P turned about n by \f$\psi = \mathrm{atan2}(s, c)\f$.
template <class S>
M3<S> turned_frame(const M3<S>& P, const S& cs, const S& sn) {
  using std::sqrt;
  const S r = sqrt(cs * cs + sn * sn);
  if (!(value_of(r) > 0.0)) throw std::domain_error("shell triangle with an undefined in-plane rotation");
  const S c = cs / r, s = sn / r;
  M3<S> R;
  R.col(0) = P.col(0) * c + P.col(1) * s;
  R.col(1) = P.col(1) * c - P.col(0) * s;
  R.col(2) = P.col(2);
  return R;
}

/// The corotated frame of shell_element.hpp: the provisional frame turned by the polar rotation of F_2.
template <class S>
M3<S> corotated_frame(const ShellElementRest& rest, const std::array<V3<S>, 3>& x) {
  const M3<S> P = element_frame<S>(x[0], x[1], x[2]);
  const Eigen::Matrix<S, 2, 2> F = in_plane_gradient<S>(rest, P, x[1] - x[0], x[2] - x[0]);
  return turned_frame<S>(P, F(0, 0) + F(1, 1), F(1, 0) - F(0, 1));
}

/// Row of \f$e \cdot \delta a\f$ (\f$\delta a = \delta x_1 - \delta x_0\f$) or \f$e \cdot \delta b\f$ (\f$\delta x_2 - \delta x_0\f$).
template <class S>
Row9<S> edge_rate(const V3<S>& e, int node) {
  Row9<S> r = Row9<S>::Zero();
  r.template segment<3>(0) = -e.transpose();
  r.template segment<3>(3 * node) = e.transpose();
  return r;
}

/// The corotated frame and its spin W (see the header).
template <class S>
struct FrameAndSpin {
  M3<S> frame;
  Spin<S> spin;
};

template <class S>
FrameAndSpin<S> frame_and_spin(const ShellElementRest& rest, const std::array<V3<S>, 3>& x) {
  using std::sqrt;
  const V3<S> a = x[1] - x[0], b = x[2] - x[0];
  const M3<S> P = element_frame<S>(x[0], x[1], x[2]);
  const V3<S> e1 = P.col(0), e2 = P.col(1), n = P.col(2);
  const S length_a = sqrt(a.dot(a));
  const V3<S> N = a.cross(b);
  const S length_n = sqrt(N.dot(N));
  // e . dN / |N| for an in-plane unit vector e.
  const auto normal_rate = [&](const V3<S>& e) -> Row9<S> {
    return (edge_rate<S>(b.cross(e), 1) + edge_rate<S>(e.cross(a), 2)) / length_n;
  };
  const Row9<S> alpha1 = -normal_rate(e2);
  const Row9<S> alpha2 = normal_rate(e1);
  const Row9<S> alpha3 = edge_rate<S>(e2, 1) / length_a;
  const Spin<S> spin_p = e1 * alpha1 + e2 * alpha2 + n * alpha3;
  // dY_ij = omega_P . (e_i x v_j) + e_i . dv_j, then dF = dY Ybar^-1.
  const std::array<V3<S>, 2> v = {a, b};
  std::array<std::array<Row9<S>, 2>, 2> dY;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      dY[i][j] = P.col(i).cross(v[j]).transpose() * spin_p + edge_rate<S>(P.col(i), j + 1);
  const Eigen::Matrix2d& G = rest.rest_edges_inverse;
  const auto dF = [&](int i, int k) -> Row9<S> { return dY[i][0] * S(G(0, k)) + dY[i][1] * S(G(1, k)); };
  const Eigen::Matrix<S, 2, 2> F = in_plane_gradient<S>(rest, P, a, b);
  const S cs = F(0, 0) + F(1, 1), sn = F(1, 0) - F(0, 1);
  const Row9<S> dcs = dF(0, 0) + dF(1, 1), dsn = dF(1, 0) - dF(0, 1);
  const Row9<S> dpsi = (dsn * cs - dcs * sn) / (cs * cs + sn * sn);
  return {turned_frame<S>(P, cs, sn), spin_p + n * dpsi};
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

/// \f$J_l^{-1}(\theta)\f$ of the header. For \f$\phi^2 < 10^{-2}\f$ the series
/// \f$\gamma = \tfrac1{12} + \tfrac{\phi^2}{720} + \tfrac{\phi^4}{30240} + \tfrac{\phi^6}{1209600}\f$ (next term
/// below \f$2 \cdot 10^{-16}\f$), smooth at zero.
template <class S>
M3<S> inverse_left_jacobian(const V3<S>& theta) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const S t = theta.dot(theta);
  S gamma;
  if (value_of(t) < 1e-2) {
    gamma = S(1.0 / 12.0) + t * (S(1.0 / 720.0) + t * (S(1.0 / 30240.0) + t * S(1.0 / 1209600.0)));
  } else {
    const S phi = sqrt(t);
    const S half = S(0.5) * phi;
    gamma = (S(1.0) - half * cos(half) / sin(half)) / t;
  }
  const M3<S> K = skew_of<S>(theta);
  return M3<S>::Identity() - K * S(0.5) + (K * K) * gamma;
}

/// The 15 local DOF at \f$x_a + \delta x_a\f$, \f$(I + [\delta\theta_a] + \tfrac12[\delta\theta_a]^2) R_a\f$ (the
/// exponential's second-order Taylor polynomial: its first and second derivatives at 0 are exact).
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

/// \f$J_l^{-1}(\theta_a)^T f_{\theta,a}\f$ for the three nodes: the local rotation forces as
/// forces on the left increments \f$\eta\f$ of the header.
inline std::array<Vec3, 3> rotation_forces(const std::array<Vec3, 3>& theta, const Eigen::Matrix<double, 15, 1>& f) {
  std::array<Vec3, 3> out;
  for (int a = 0; a < 3; ++a) out[a] = inverse_left_jacobian<double>(theta[a]).transpose() * f.segment<3>(6 + 3 * a);
  return out;
}

/// \f$\nabla_q (f \cdot d)\f$ for fixed local forces f, from the frame, its spin, the node offsets
/// \f$r_a = x_a - c\f$ and the rotation forces (rotation_forces at the local rotations
/// \f$\theta_a\f$; see the header).
template <class S>
Eigen::Matrix<S, 18, 1> local_force_gradient(const FrameAndSpin<S>& fs, const std::array<V3<S>, 3>& r,
                                             const std::array<Vec3, 3>& rotation_force,
                                             const Eigen::Matrix<double, 15, 1>& f) {
  std::array<V3<S>, 3> u, v;
  V3<S> mean = V3<S>::Zero(), moment = V3<S>::Zero();
  for (int a = 0; a < 3; ++a) {
    u[a] = fs.frame.col(0) * S(f(2 * a)) + fs.frame.col(1) * S(f(2 * a + 1));
    v[a] = fs.frame * rotation_force[a].cast<S>();
    mean += u[a] * S(1.0 / 3.0);
    moment += u[a].cross(r[a]) - v[a];
  }
  Eigen::Matrix<S, 18, 1> g;
  for (int b = 0; b < 3; ++b) {
    g.template segment<3>(6 * b) = u[b] - mean + fs.spin.template middleCols<3>(3 * b).transpose() * moment;
    g.template segment<3>(6 * b + 3) = v[b];
  }
  return g;
}

}  // namespace fascia::shell_kinematics
