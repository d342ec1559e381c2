#pragma once
/// @file
/// Kinematics of the frame-based model (SPEC section 2, eqs. 3, 8, 9), on the model's skinning
/// tables; the per-entry arithmetic is forces/point_kernel.hpp's.
///
/// A material point \f$s\f$ with neighbour frames \f$i\f$ moves as
/// \f$p_s = \sum_i w_{is} (x_i + R_i \bar l_{is})\f$ and its deformation gradient is
/// \f$F_s = \sum_i \left[(x_i + R_i \bar l_{is})\, g_{is}^T + w_{is} R_i \bar R_i^T\right]\f$.
/// With \f$a_{is} = R_i \bar l_{is}\f$ and \f$C_i = R_i \bar R_i^T\f$ (columns \f$c_{ij}\f$), a
/// variation \f$\delta q_i = (\delta x_i, \delta\theta_i)\f$ gives
/// \f$\delta F_s = \sum_i (\delta x_i + \delta\theta_i \times a_{is})\, g_{is}^T
///   + w_{is} [\delta\theta_i]_\times C_i\f$, i.e. \f$\mathrm{vec}(\delta F_s) = \sum_i B_{is}\,\delta q_i\f$
/// with vec() stacking columns.

#include <vector>

#include "fascia/forces/point_kernel.hpp"
#include "fascia/material/green_strain.hpp"
#include "fascia/math/types.hpp"
#include "fascia/shape/skinning_table.hpp"

namespace fascia {

struct Model;
struct State;

/// Per-frame quantities of a state: \f$R_i\f$, \f$\bar R_i\f$, \f$C_i = R_i \bar R_i^T\f$ and the
/// displacement \f$u_i = x_i - \bar x_i\f$.
struct FrameRotations {
  std::vector<Mat3> rotation;
  std::vector<Mat3> rest_rotation;
  std::vector<Mat3> relative;
  std::vector<Mat3> relative_minus_identity;  ///< \f$D_i = C_i - I\f$, accurate for small rotations
  std::vector<Vec3> displacement;
  /// The frames' rotations for this state; a frame whose orientation and rest orientation are
  /// those of the last update keeps its matrices (FEM nodes never turn).
  void update(const Model& model, const State& state);

 private:
  std::vector<Quat> m_orientation;       ///< of the last update
  std::vector<Quat> m_rest_orientation;  ///< of the last update
};

/// The frames' u, C and D as forces/point_kernel.hpp reads them (Vec3 and Mat3 arrays are
/// contiguous doubles).
inline kernel::FrameStates frame_states(const FrameRotations& r) {
  return {r.displacement.data()->data(), r.relative.data()->data(), r.relative_minus_identity.data()->data()};
}

/// \f$a_{is} = R_i \bar l_{is}\f$ of table entry e.
inline Vec3 lever_arm(const SkinningTable& t, int e, const FrameRotations& r) {
  return r.rotation[t.frame[e]] * t.local[e];
}

/// Displacement \f$p_s - (\sum_i w_{is}) \bar p_s = \sum_i w_{is} (u_i + (R_i - \bar R_i) \bar l_{is})\f$.
Vec3 skinned_displacement(const SkinningTable& t, int s, const FrameRotations& r);

/// Deformed position \f$p_s\f$ (eq. 3).
Vec3 skinned_position(const SkinningTable& t, int s, const State& state, const FrameRotations& r);

/// Displacement gradient \f$H_s = F_s - I = \sum_i [(u_i + D_i \bar R_i \bar l_{is}) g_{is}^T + w_{is} D_i]\f$.
/// This is eq. 8 rearranged for a partition of unity (\f$\sum_i w_{is} = 1\f$, \f$\sum_i g_{is} = 0\f$,
/// \f$\bar x_i + \bar R_i \bar l_{is} = \bar p_s\f$) so that no large number cancels: strains keep their
/// relative precision however stiff the body or far from the origin (with \f$F^T F - I\f$ from
/// absolute positions, a steel beam loses six digits of its strain). Its variation is eq. 9 for
/// any table.
Mat3 displacement_gradient(const SkinningTable& t, int s, const FrameRotations& r);

/// Deformation gradient \f$F_s = I + H_s\f$ (eq. 8).
Mat3 deformation_gradient(const SkinningTable& t, int s, const State& state, const FrameRotations& r);

/// \f$B_{is}\f$ (9x6): vec(dF) per unit dq of one neighbour, from \f$a\f$, \f$g\f$, \f$w\f$ and \f$C\f$.
Mat96 deformation_gradient_jacobian(const Vec3& a, const Vec3& g, double w, const Mat3& C);

/// \f$B^T\f$ applied to a 3x3 matrix Q (as vec): returns
/// \f$(Q g,\; a \times Q g + w \sum_j c_j \times q_j)\f$, the generalised force of a stress-like Q.
Vec6 deformation_gradient_jacobian_transpose(const Vec3& a, const Vec3& g, double w, const Mat3& C,
                                             const Mat3& Q);

/// Point Jacobian \f$J_{is} = w_{is} [I, -[a_{is}]_\times]\f$ (3x6).
Eigen::Matrix<double, 3, 6> point_jacobian(const Vec3& a, double w);

}  // namespace fascia
