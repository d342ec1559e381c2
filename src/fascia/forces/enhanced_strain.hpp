#pragma once
/// @file
/// Enhanced assumed strain against the Poisson stiffening of coarse sections (SPEC 6b item 3).
///
/// A bent beam's fibres contract sideways by \f$-\nu\f$ times their stretch, which varies linearly
/// across each cell; the blended rigid frames cannot contract a cell non-uniformly, so the lateral
/// strain is held and the beam is too stiff (1.3 % on a 25 x 5 x 5 steel beam, 3.4 % on 25 x 3 x 3).
/// Each integration cell (model/strain_cells.hpp) gets three incompatible modes
/// \f$\alpha \in \mathbb{R}^3\f$ acting in the cell's rest axes:
/// \f[ \tilde F_s = F_s M_s, \qquad M_s = I + \mathrm{diag}(\alpha \circ d_s), \f]
/// i.e. the stretch along rest axis j varies linearly along that axis inside the cell (the
/// derivative of the bubble \f$1 - \xi_j^2\f$ of Wilson's incompatible modes, normal
/// components only). The cell energy \f$\sum_s v_s W(\tilde E_s)\f$ is minimised over \f$\alpha\f$
/// (static condensation, a 3x3 Newton solve per cell), so the body's energy stays a function of
/// the frames alone and all the usual derivatives hold:
/// - gradient: \f$\partial U / \partial q = \sum_s v_s B_s^T \mathrm{vec}(\tilde P_s M_s)\f$
///   (\f$\partial U / \partial \alpha = 0\f$ at the minimum);
/// - Hessian: \f$K_{qq} - K_{q\alpha} K_{\alpha\alpha}^{-1} K_{\alpha q}\f$ with, per point,
///   \f$A_{qq} = \mathcal{M} \tilde{\mathbb{A}} \mathcal{M}\f$,
///   \f$A_{q\alpha} = \mathcal{M} \tilde{\mathbb{A}} \mathcal{F} + \mathcal{P}\f$ and
///   \f$A_{\alpha\alpha} = \mathcal{F}^T \tilde{\mathbb{A}} \mathcal{F}\f$, where \f$\mathcal{M}\f$ scales
///   column j of vec(dF) by \f$M_{jj}\f$, column j of \f$\mathcal{F}\f$ is \f$d_j F e_j\f$ and of
///   \f$\mathcal{P}\f$ is \f$d_j \tilde P e_j\f$ (each in the rows of column j of vec).
/// Since \f$\sum_s v_s d_s = 0\f$, a uniform strain leaves \f$\alpha = 0\f$: the affine patch test and
/// rigid motions are unchanged. The modes fade with refinement (their strain is O(h) times the
/// strain gradient), so the converged solution is the plain one.

#include <vector>

#include "fascia/forces/frame_elasticity.hpp"
#include "fascia/material/constitutive_law.hpp"

namespace fascia {

using Mat93 = Eigen::Matrix<double, 9, 3>;

/// What the frames see of one integration point: the stress conjugate to F and the 9x9 tangent
/// in vec(dF) (for a plain point \f$P = F S\f$ and \f$\mathbb{A}\f$; for an enhanced one
/// \f$\tilde P M\f$ and \f$A_{qq}\f$).
struct PointTerms {
  PointStress stress;   ///< of the (enhanced) deformation gradient
  Mat3 P = Mat3::Zero();
  Mat9 A = Mat9::Zero();
  Mat93 A_q_alpha = Mat93::Zero();  ///< enhanced points only
};

/// The condensed modes of one cell.
struct CellModes {
  Vec3 alpha = Vec3::Zero();
  Mat3 K_alpha_alpha = Mat3::Identity();  ///< \f$\sum_s v_s A_{\alpha\alpha,s}\f$ (regularised where a mode is absent)
  std::vector<PointTerms> points;  ///< in the cell's point order
  int iterations = 0;
  // Work storage of solve_cell_modes, kept with its result so that cell after cell reuses it.
  std::vector<PointStress> stresses;
  std::vector<Mat9> symmetric_tangents;
};

/// One point of a cell: displacement gradient H = F - I, mode vector d and volume.
struct CellPointInput {
  Mat3 H;
  Vec3 d;
  double volume;
};

/// Minimises the cell energy over \f$\alpha\f$ (Newton from 0, to a relative 1e-13 of the mode
/// forces, at most kMaxModeIterations) and returns the per-point terms; with `tangents`, also A,
/// A_q_alpha and K_alpha_alpha for the given stiffness mode (Off: material parts only). A cell
/// that does not converge (far outside the physical range, e.g. a trial step of a line search)
/// keeps its last iterate: its energy is still that of an admissible field, and the solver's
/// residual check rejects the state if it matters. `cell` is overwritten; its `points` keep
/// their capacity, so a caller that reuses one CellModes allocates nothing once warm.
inline constexpr int kMaxModeIterations = 30;

void solve_cell_modes(const ConstitutiveLaw& law, const std::vector<CellPointInput>& points, GeometricStiffness mode,
                      bool tangents, CellModes& cell);

/// The terms of a plain (not enhanced) point.
PointTerms plain_point_terms(const ConstitutiveLaw& law, const Mat3& H, GeometricStiffness mode, bool tangents);

/// The 9x9 tangent \f$\mathbb{A} = L^T \mathbb{C} L\, (+ S \otimes I)\f$ in vec(dF) of a point stress.
Mat9 point_tangent(const ConstitutiveLaw& law, const PointStress& ps, GeometricStiffness mode);

/// Stress, strain and energy of a deformation gradient I + H.
PointStress point_stress(const ConstitutiveLaw& law, const Mat3& H);

}  // namespace fascia
