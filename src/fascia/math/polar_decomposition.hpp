#pragma once
/// @file
/// Polar decomposition \f$F = R S\f$ (R a proper rotation, S symmetric) and the derivative of its
/// rotation factor, for the corotational finite elements.
///
/// Derivative: with \f$dR = R [\omega]_\times\f$ and \f$A = R^T dF\f$, the symmetric part of
/// \f$R^T dF = [\omega]_\times S + dS\f$ is \f$dS\f$, and its skew part gives
/// \f$A - A^T = [\omega]_\times S + S [\omega]_\times = [(\mathrm{tr}(S) I - S)\,\omega]_\times\f$, so
/// \f$\omega = (\mathrm{tr}(S) I - S)^{-1}\, \mathrm{vee}(A - A^T)\f$. For \f$dF = a\,c^T\f$,
/// \f$\mathrm{vee}(R^T a c^T - c a^T R) = c \times (R^T a)\f$.

#include "fascia/math/types.hpp"

namespace fascia {

struct PolarDecomposition {
  Mat3 R = Mat3::Identity();  ///< proper rotation (det +1)
  Mat3 S = Mat3::Identity();  ///< \f$R^T F\f$, symmetric (symmetrised)
  /// \f$(\mathrm{tr}(S) I - S)^{-1}\f$, which maps \f$\mathrm{vee}(R^T dF - dF^T R)\f$ to \f$\omega\f$.
  Mat3 spin_inverse = Mat3::Identity();
};

/// Polar decomposition. For \f$\det F > 0\f$ and a condition number up to 1e4, by Higham's scaled
/// Newton iteration (a few 3x3 inversions: 0.20 us for the whole decomposition near a rotation,
/// against 0.74 us for Eigen's Jacobi SVD alone, measured on the 2-core dev machine); otherwise by
/// SVD, \f$R = U V^T\f$ with the sign of the smallest singular direction flipped when
/// \f$\det F < 0\f$ (so R stays a rotation; S then has a negative eigenvalue).
/// Throws std::domain_error when \f$\mathrm{tr}(S) I - S\f$ is singular (two singular values
/// summing to zero: R is not differentiable there).
PolarDecomposition polar_decomposition(const Mat3& F);

/// \f$\omega\f$ of \f$dR = R[\omega]_\times\f$ for the variation dF.
Vec3 polar_rotation_rate(const PolarDecomposition& p, const Mat3& dF);

/// \f$\mathrm{vee}(W)\f$ of a skew matrix (its axial vector), from the skew part of W.
Vec3 vee(const Mat3& W);

}  // namespace fascia
