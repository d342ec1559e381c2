#pragma once
/// @file
/// Linear stiffness of a flat triangle in its own plane (local x, y; normal z): CST membrane,
/// a drilling penalty and DKT bending (Batoz, Bathe & Ho 1980). The corotational shell element
/// (shell_element.hpp) evaluates \f$U = \tfrac12 d^T K d\f$ with it.
///
/// Local DOF order (15): \f$(u_0, v_0, u_1, v_1, u_2, v_2)\f$ in-plane displacements, then
/// \f$(\theta_{x,a}, \theta_{y,a}, \theta_{z,a})\f$ for a = 0, 1, 2 (rotation vectors about the
/// local axes). The out-of-plane displacement is zero in the element frame (the frame follows the
/// three nodes), so the DKT's w DOF are not part of d; dkt_bending_matrix keeps them for the patch
/// test.
///
/// Plane-stress Hooke matrix \f$C = \frac{E}{1-\nu^2}\begin{pmatrix}1&\nu&0\\\nu&1&0\\0&0&\frac{1-\nu}2\end{pmatrix}\f$.
/// - Membrane (CST): \f$\varepsilon = (u_{,x}, v_{,y}, u_{,y} + v_{,x}) = B_m d_m\f$, \f$K_m = t A B_m^T C B_m\f$.
/// - Bending (DKT): curvature \f$\kappa = (\beta_{x,x}, \beta_{y,y}, \beta_{x,y} + \beta_{y,x})\f$ of the
///   normal's rotation \f$\beta = (\theta_y, -\theta_x)\f$ (a fibre at height z moves by \f$z\beta\f$),
///   \f$K_b = \frac{t^3}{12} \int_A B_b^T C B_b\f$ (3-point rule, exact: \f$B_b\f$ is linear).
/// - Drilling: \f$U_d = \tfrac12 k_d \sum_a (\theta_{z,a} - \omega)^2\f$, \f$\omega = \tfrac12 (v_{,x} - u_{,y})\f$
///   the CST's in-plane rotation, \f$k_d = \alpha E t A\f$: it makes the rotation about the normal
///   non-singular and vanishes for rigid in-plane rotations.

#include <array>

#include <Eigen/Core>

namespace fascia {

using ShellMatrix = Eigen::Matrix<double, 15, 15>;
using DktCurvatureMatrix = Eigen::Matrix<double, 3, 9>;

/// The membrane strain of a shell in its corotated frame.
/// - Small: \f$\varepsilon = \mathrm{sym}(\nabla u)\f$, linear elasticity in the corotated frame (large
///   rotations, small strains: the energy is \f$\tfrac12 d^T K d\f$).
/// - Green: the Green-Lagrange strain \f$E = \tfrac12(\nabla u + \nabla u^T + \nabla u^T \nabla u)\f$ of the
///   in-plane displacement gradient in the corotated frame (exact there: the frame follows the
///   triangle), with the Saint Venant-Kirchhoff law in plane stress, \f$W_m = \tfrac12 t A\, E^T C E\f$
///   (engineering shear): the membrane of a 3D StVK body at moderate stretch. Bending and drilling
///   stay linear in the local rotations.
enum class ShellMembraneStrain { Small, Green };

/// Elastic constants of a shell body.
struct ShellMaterial {
  double young = 0.0;      ///< Pa
  double poisson = 0.0;    ///< in (-1, 0.5)
  double thickness = 0.0;  ///< m
  /// \f$\alpha\f$ of the drilling penalty \f$k_d = \alpha E t A\f$.
  double drilling = 1e-4;
  ShellMembraneStrain membrane = ShellMembraneStrain::Green;  ///< scenes: `formulation`, default stvk
};

/// Plane-stress Hooke matrix (engineering shear).
Eigen::Matrix3d plane_stress_matrix(double young, double poisson);

/// DKT curvature matrix at area coordinates (L1, L2) = (xi, eta) (L0 = 1 - xi - eta) of the
/// triangle with local corners `p`: \f$\kappa = B\,(w_a, \theta_{x,a}, \theta_{y,a})_{a=0..2}\f$.
/// Built from the quadratic 6-node interpolation of \f$\beta\f$ with the Kirchhoff constraints: at
/// the corners \f$\beta\f$ is given; at the mid-side k of edge (i, j), length l, tangent s,
/// normal n: \f$\beta_s = -\tfrac{3}{2l}(w_j - w_i) - \tfrac14(\beta_{s,i} + \beta_{s,j})\f$ (w cubic
/// along the edge, \f$\beta_s = -\partial w/\partial s\f$) and \f$\beta_n = \tfrac12 (\beta_{n,i} + \beta_{n,j})\f$.
DktCurvatureMatrix dkt_curvature_matrix(const std::array<Eigen::Vector2d, 3>& p, double xi, double eta);

/// \f$\frac{t^3}{12}\int_A B^T C B\f$ on (w, theta_x, theta_y) per node (9 x 9).
Eigen::Matrix<double, 9, 9> dkt_bending_matrix(const std::array<Eigen::Vector2d, 3>& p, const ShellMaterial& m);

/// CST displacement gradient \f$h = (u_{,x}, u_{,y}, v_{,x}, v_{,y}) = G\, d_m\f$ (4 x 6).
Eigen::Matrix<double, 4, 6> cst_displacement_gradient_matrix(const std::array<Eigen::Vector2d, 3>& p);

/// CST strain matrix \f$B_m\f$ (3 x 6) and the in-plane rotation row \f$\omega = r\, d_m\f$.
Eigen::Matrix<double, 3, 6> cst_strain_matrix(const std::array<Eigen::Vector2d, 3>& p);
Eigen::Matrix<double, 1, 6> cst_rotation_row(const std::array<Eigen::Vector2d, 3>& p);

/// The membrane part of shell_local_stiffness, \f$K_m = t A B_m^T C B_m\f$ (6 x 6, on d_m).
Eigen::Matrix<double, 6, 6> cst_membrane_stiffness(const std::array<Eigen::Vector2d, 3>& p, const ShellMaterial& m);

/// The 15 x 15 local stiffness (membrane + drilling + bending). Throws std::invalid_argument for a
/// degenerate triangle (area below 1e-12 of its squared longest edge).
ShellMatrix shell_local_stiffness(const std::array<Eigen::Vector2d, 3>& p, const ShellMaterial& m);

/// Signed area of the local triangle.
double triangle_area(const std::array<Eigen::Vector2d, 3>& p);

}  // namespace fascia
