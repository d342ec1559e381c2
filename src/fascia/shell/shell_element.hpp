#pragma once
/// @file
/// Corotational flat triangular shell element on three 6-DOF node frames, written as a true
/// energy of its 18 nodal DOF (per node: translation, then world rotation-vector increment).
///
/// Element frame from the current node positions \f$x_a\f$: a provisional frame
/// \f$e_1 = (x_1 - x_0)/|x_1 - x_0|\f$, \f$n = (x_1 - x_0) \times (x_2 - x_0) / |\cdot|\f$, \f$e_2 = n \times e_1\f$,
/// then turned about n by the rotation of the polar decomposition of the in-plane deformation
/// gradient \f$F_2 = [y_1 - y_0,\, y_2 - y_0]\,[\bar y_1 - \bar y_0,\, \bar y_2 - \bar y_0]^{-1}\f$ (y: the
/// nodes in the provisional frame): angle \f$\psi = \mathrm{atan2}(F_{21} - F_{12}, F_{11} + F_{22})\f$,
/// \f$R_e = [\cos\psi\, e_1 + \sin\psi\, e_2,\; -\sin\psi\, e_1 + \cos\psi\, e_2,\; n]\f$ (\f$\bar R_e\f$: the
/// provisional frame at rest, where \f$F_2 = I\f$). In that frame the in-plane displacement gradient
/// is symmetric: a uniform stretch gives the uniform CST strain exactly (patch test of the
/// nonlinear model) and the CST's in-plane rotation vanishes, so the drilling penalty ties each
/// node's rotation about the normal to the material's polar rotation. An edge-aligned frame
/// alone errs by O(strain^2) under an anisotropic stretch (measured: 5e-4 at 2 %). With the centroids \f$c, \bar c\f$ the local DOF are
/// - in-plane displacements: the first two components of \f$R_e^T (x_a - c) - \bar R_e^T (\bar x_a - \bar c)\f$
///   (the normal component is zero: the frame follows the three nodes);
/// - rotations: \f$\theta_a = \log(R_e^T R_a \bar R_a^T \bar R_e)\f$ (rotation vector, from the
///   quaternion: \f$\theta = 2\,\mathrm{atan2}(|v|, w)\, v / |v|\f$, series near zero),
/// and \f$U = \tfrac12 d^T K d\f$ with K from shell_stiffness.hpp (ShellMembraneStrain::Small), or with the
/// membrane block of K replaced by the Green-Lagrange membrane energy \f$W_m(d_m)\f$
/// (ShellMembraneStrain::Green). Below, f = dU/dd and K = d^2U/dd^2 at the current d. U is invariant under rigid motions
/// (\f$x \to Qx + t,\ R_a \to Q R_a\f$ leave \f$R_e^T x\f$-differences and \f$R_e^T R_a\f$ unchanged).
///
/// Derivatives (exact, at the current configuration, increments \f$x_a + \delta x_a\f$,
/// \f$R_a \to \exp([\delta\theta_a]_\times) R_a\f$), written out in shell_kinematics.hpp: the Jacobian J of
/// d from the frame's spin and the inverse left Jacobian of SO(3), \f$\nabla U = J^T K d\f$ in closed form,
/// and \f$\nabla^2 U = J^T K J + \sum_k (K d)_k \nabla^2 d_k\f$, the exact symmetric Hessian in
/// exponential-map coordinates (GeometricStiffness::Symmetric). Its second term is the derivative of
/// the hand-written gradient \f$J(q)^T f\f$ at fixed f, symmetrised: by a forward jet over the two
/// edge vectors (6 directions) and the chain rule through the local rotations. Tests check it against
/// central differences and against nested automatic differentiation of d(q) (the implementation
/// before, 0.45 ms a triangle), to 1e-12.
/// Cost per triangle, one thread (bench_shell_element, 2-core build machine): energy 0.27 us,
/// energy and gradient 0.50 us, energy, gradient and Hessian 8.0 us (material Hessian only: 1.9 us).

#include <array>

#include "fascia/math/types.hpp"
#include "fascia/shell/shell_stiffness.hpp"

namespace fascia {

using ShellVector18 = Eigen::Matrix<double, 18, 1>;
using ShellMatrix18 = Eigen::Matrix<double, 18, 18>;

/// Rest data of one triangle.
struct ShellElementRest {
  std::array<int, 3> node = {0, 0, 0};     ///< body-local node numbers
  std::array<Eigen::Vector2d, 3> local{};  ///< rest corners in the element frame, centroid at 0
  Mat3 frame = Mat3::Identity();           ///< \f$\bar R_e\f$
  Eigen::Matrix2d rest_edges_inverse = Eigen::Matrix2d::Identity();  ///< \f$[\bar y_1 - \bar y_0,\, \bar y_2 - \bar y_0]^{-1}\f$
  std::array<Mat3, 3> node_to_element{};   ///< \f$\bar R_a^T \bar R_e\f$
  /// K of shell_stiffness.hpp; for a Green membrane without its membrane block K_m, whose
  /// energy is then the nonlinear \f$W_m\f$ below.
  ShellMatrix stiffness = ShellMatrix::Zero();
  ShellMembraneStrain membrane = ShellMembraneStrain::Small;
  /// Green membrane: \f$h = G d_m\f$ (cst_displacement_gradient_matrix) and \f$t A C\f$.
  Eigen::Matrix<double, 4, 6> displacement_gradient = Eigen::Matrix<double, 4, 6>::Zero();
  Eigen::Matrix3d membrane_modulus = Eigen::Matrix3d::Zero();
  double area = 0.0;                        ///< m^2
  /// Rest centroid \f$\bar c\f$. Callers pass node positions relative to it,
  /// \f$(\bar x_a - \bar c) + u_a\f$: the element only sees differences of positions, and offsets of
  /// the element's size keep the round-off of small motions at 1e-16 of the element size rather
  /// than of the distance to the origin (measured: a 25 m roof's residual floor fell from 1e-6 to
  /// the solver's tolerance).
  Vec3 centroid = Vec3::Zero();
};

/// Provisional (edge-aligned) frame of three points (throws std::domain_error when they are
/// collinear): the rest frame \f$\bar R_e\f$.
Mat3 shell_element_frame(const Vec3& x0, const Vec3& x1, const Vec3& x2);

/// Rest data from the rest positions (absolute) and orientations of the nodes.
ShellElementRest make_shell_element(const std::array<int, 3>& node, const std::array<Vec3, 3>& x,
                                    const std::array<Mat3, 3>& R, const ShellMaterial& material);

struct ShellElementRequest {
  bool gradient = false;
  bool hessian = false;
  /// Hessian without the \f$\sum_k (K d)_k H_k\f$ term (GeometricStiffness::Off).
  bool material_only = false;
};

struct ShellElementEvaluation {
  double energy = 0.0;
  ShellVector18 gradient = ShellVector18::Zero();
  ShellMatrix18 hessian = ShellMatrix18::Zero();
};

/// Energy and (on request) gradient and Hessian at current node positions x and rotations R.
/// Throws std::domain_error when the triangle has collapsed to a line.
ShellElementEvaluation shell_element(const ShellElementRest& rest, const std::array<Vec3, 3>& x,
                                     const std::array<Mat3, 3>& R, const ShellElementRequest& request);

/// The 15 local DOF (u, v per node, then theta per node) at x, R (for output and tests).
Eigen::Matrix<double, 15, 1> shell_local_dofs(const ShellElementRest& rest, const std::array<Vec3, 3>& x,
                                              const std::array<Mat3, 3>& R);

}  // namespace fascia
