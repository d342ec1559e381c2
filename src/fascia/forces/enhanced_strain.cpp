#include "fascia/forces/enhanced_strain.hpp"

#include <cmath>
#include <optional>

#include "fascia/forces/frame_kinematics.hpp"

namespace fascia {

namespace {

/// The 9x9 matrix of \f$\delta F : (\Delta F S)\f$ on column-stacked vec(F): block (j, m) is S_jm I.
Mat9 stress_term(const Mat3& S) {
  Mat9 A = Mat9::Zero();
  for (int j = 0; j < 3; ++j)
    for (int m = 0; m < 3; ++m)
      for (int d = 0; d < 3; ++d) A(3 * j + d, 3 * m + d) = S(j, m);
  return A;
}

/// Column j of a 3x3 matrix times d_j, placed in the vec rows of column j (9x3).
Mat93 column_modes(const Mat3& X, const Vec3& d) {
  Mat93 out = Mat93::Zero();
  for (int j = 0; j < 3; ++j) out.block<3, 1>(3 * j, j) = d[j] * X.col(j);
  return out;
}

/// vec-row scaling of \f$\mathcal{M}\f$: entry 3 j + k is M_jj.
Vec9 column_scaling(const Vec3& m) {
  Vec9 out;
  for (int j = 0; j < 3; ++j) out.segment<3>(3 * j).setConstant(m[j]);
  return out;
}

/// Enhanced displacement gradient \f$\tilde H = (I + H) M - I = H + (I + H)\,\mathrm{diag}(\alpha \circ d)\f$.
Mat3 enhanced_displacement_gradient(const Mat3& H, const Vec3& stretch) {
  return H + (Mat3::Identity() + H) * stretch.asDiagonal();
}

struct ModeSystem {
  Vec3 gradient = Vec3::Zero();
  Mat3 hessian = Mat3::Zero();
  double scale = 0.0;
};

/// \f$\partial U/\partial\alpha\f$ and \f$\partial^2 U/\partial\alpha^2\f$ of the cell at alpha.
ModeSystem mode_system(const ConstitutiveLaw& law, const std::vector<CellPointInput>& points, const Vec3& alpha,
                       std::vector<PointStress>& stresses, std::vector<Mat9>& tangents) {
  ModeSystem m;
  stresses.resize(points.size());
  tangents.resize(points.size());
  for (std::size_t k = 0; k < points.size(); ++k) {
    const CellPointInput& p = points[k];
    stresses[k] = point_stress(law, enhanced_displacement_gradient(p.H, alpha.cwiseProduct(p.d)));
    const Mat3 F = Mat3::Identity() + p.H;
    const Mat3 P = stresses[k].F * stresses[k].S;
    const Mat93 modes = column_modes(F, p.d);
    const Vec9 P_vec = Eigen::Map<const Vec9>(P.data());
    m.gradient += p.volume * modes.transpose() * P_vec;
    tangents[k] = point_tangent(law, stresses[k], GeometricStiffness::Symmetric);
    // Coefficient-based products: at 3 x 9 x 9 Eigen's GEMM would spend more on packing (it was
    // an eighth of Table 3's beam).
    m.hessian += p.volume * modes.transpose().lazyProduct(tangents[k]).lazyProduct(modes);
    m.scale += p.volume * p.d.cwiseAbs().sum() * P.norm() * F.norm();
  }
  return m;
}

/// A mode no point of the cell excites (d_j = 0 everywhere) has no stiffness: pin it.
void pin_absent_modes(Mat3& K) {
  for (int j = 0; j < 3; ++j)
    if (K(j, j) == 0.0) {
      K.row(j).setZero();
      K.col(j).setZero();
      K(j, j) = 1.0;
    }
}

}  // namespace

PointStress point_stress(const ConstitutiveLaw& law, const Mat3& H) {
  PointStress p;
  p.F = Mat3::Identity() + H;
  p.E = green_strain(H);
  p.S = law.stress(p.E);
  p.energy_density = law.energy(p.E);
  return p;
}

Mat9 point_tangent(const ConstitutiveLaw& law, const PointStress& ps, GeometricStiffness mode) {
  if (const std::optional<LameParameters> lame = law.stvk_parameters()) {
    // Saint Venant-Kirchhoff in closed form (forces/point_kernel.hpp), as the threaded and CUDA
    // kernels evaluate it: no 9 x 6 x 6 x 9 product.
    Mat9 A;
    kernel::stvk_tangent(lame->lambda, lame->mu, ps.F.data(), ps.S.data(), mode == GeometricStiffness::Off, A.data());
    return A;
  }
  const Mat69 L = strain_variation_map(ps.F);
  Mat9 A = L.transpose().lazyProduct(law.tangent(ps.E)).lazyProduct(L);
  if (mode != GeometricStiffness::Off) A += stress_term(ps.S);
  return A;
}

PointTerms plain_point_terms(const ConstitutiveLaw& law, const Mat3& H, GeometricStiffness mode, bool tangents) {
  PointTerms t;
  t.stress = point_stress(law, H);
  t.P = t.stress.F * t.stress.S;
  if (tangents) t.A = point_tangent(law, t.stress, mode);
  return t;
}

void solve_cell_modes(const ConstitutiveLaw& law, const std::vector<CellPointInput>& points, GeometricStiffness mode,
                      bool tangents, CellModes& cell) {
  cell.alpha.setZero();
  cell.K_alpha_alpha.setIdentity();
  // The last iteration's point tangents (with the stress term) serve the cell's tangents too.
  std::vector<PointStress>& stresses = cell.stresses;
  std::vector<Mat9>& symmetric_tangents = cell.symmetric_tangents;
  for (cell.iterations = 0;; ++cell.iterations) {
    ModeSystem m = mode_system(law, points, cell.alpha, stresses, symmetric_tangents);
    if (m.gradient.cwiseAbs().maxCoeff() <= 1e-13 * m.scale || cell.iterations == kMaxModeIterations) break;
    pin_absent_modes(m.hessian);
    const Vec3 step = m.hessian.ldlt().solve(m.gradient);
    if (!step.allFinite()) break;
    cell.alpha -= step;
  }
  cell.points.resize(points.size());
  cell.K_alpha_alpha.setZero();
  for (std::size_t k = 0; k < points.size(); ++k) {
    const CellPointInput& p = points[k];
    PointTerms& t = cell.points[k];
    t.stress = stresses[k];
    const Vec3 stretch = Vec3::Ones() + cell.alpha.cwiseProduct(p.d);
    const Mat3 P_tilde = t.stress.F * t.stress.S;
    t.P = P_tilde * stretch.asDiagonal();
    if (!tangents) continue;
    const Mat9 A_tilde = mode == GeometricStiffness::Off ? point_tangent(law, t.stress, mode) : symmetric_tangents[k];
    const Vec9 scaling = column_scaling(stretch);
    const Mat93 modes = column_modes(Mat3::Identity() + p.H, p.d);
    t.A = scaling.asDiagonal() * A_tilde * scaling.asDiagonal();
    const Mat93 A_modes = A_tilde.lazyProduct(modes);
    t.A_q_alpha = scaling.asDiagonal() * A_modes;
    if (mode != GeometricStiffness::Off) t.A_q_alpha += column_modes(P_tilde, p.d);
    cell.K_alpha_alpha += p.volume * modes.transpose().lazyProduct(A_modes);
  }
  if (tangents) pin_absent_modes(cell.K_alpha_alpha);
}

}  // namespace fascia
