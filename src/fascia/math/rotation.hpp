#pragma once
/// @file
/// Rotation helpers: the skew matrix \f$[v]_\times\f$, the exponential map of a rotation vector
/// and its inverse. Rotation increments are world-frame rotation vectors applied on the left:
/// \f$R \leftarrow \exp([\delta\theta]_\times) R\f$ (SPEC section 2).

#include "fascia/math/types.hpp"

namespace fascia {

/// \f$[v]_\times\f$, so that \f$[v]_\times u = v \times u\f$.
Mat3 skew(const Vec3& v);

/// Unit quaternion of \f$\exp([\theta]_\times)\f$, accurate for small and large angles.
Quat quat_from_rotation_vector(const Vec3& theta);

/// Rotation vector \f$\theta\f$ with \f$|\theta| \le \pi\f$ such that
/// \f$\exp([\theta]_\times) = R(q)\f$.
Vec3 rotation_vector_from_quat(const Quat& q);

/// Applies the increment: returns the normalised quaternion of \f$\exp([\delta\theta]_\times) R(q)\f$.
Quat apply_rotation_increment(const Quat& q, const Vec3& delta_theta);

/// \f$\mathrm{sym}(E_a E_b)\f$ contracted: returns the 3x3 matrix
/// \f$H_{ab} = \tfrac12 (T_{ab} + T_{ba}) - \delta_{ab}\,\mathrm{tr}\,T\f$, the second derivative
/// \f$\partial^2 / \partial\theta_a \partial\theta_b\f$ of \f$\mathrm{tr}(\exp([\theta]_\times) T)\f$ at
/// \f$\theta = 0\f$.
Mat3 rotation_hessian_of_trace(const Mat3& T);

}  // namespace fascia
