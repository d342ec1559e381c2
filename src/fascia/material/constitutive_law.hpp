#pragma once
/// @file
/// Hyperelastic constitutive laws written in the Green-Lagrange strain \f$E\f$ (SPEC section 3):
/// energy density \f$W(E)\f$, second Piola-Kirchhoff stress \f$S = \partial W / \partial E\f$ and
/// the material tangent \f$\mathbb{C} = \partial S / \partial E\f$ as a 6x6 matrix in Voigt order
/// \f$\varepsilon = (E_{11}, E_{22}, E_{33}, 2E_{12}, 2E_{23}, 2E_{13})\f$,
/// \f$S = (S_{11}, S_{22}, S_{33}, S_{12}, S_{23}, S_{13})\f$.
/// The same law serves the integration points of frames and the quadrature points of FEM.

#include <memory>
#include <optional>
#include <string>

#include "fascia/math/types.hpp"

namespace fascia {

/// The two constants of a Saint Venant-Kirchhoff law (Pa).
struct LameParameters {
  double lambda = 0.0;
  double mu = 0.0;
};

class ConstitutiveLaw {
 public:
  virtual ~ConstitutiveLaw() = default;
  /// Strain energy density \f$W(E)\f$ (J/m^3).
  virtual double energy(const Mat3& E) const = 0;
  /// \f$S(E)\f$, symmetric (Pa).
  virtual Mat3 stress(const Mat3& E) const = 0;
  /// \f$\partial S / \partial E\f$ in Voigt order with engineering shears (Pa).
  virtual Mat6 tangent(const Mat3& E) const = 0;
  virtual std::string name() const = 0;
  /// The Lame parameters when the law is Saint Venant-Kirchhoff, the law that the flat kernels
  /// (forces/point_kernel.hpp: the threaded kernel, the CUDA backend) evaluate inline; none for other laws.
  virtual std::optional<LameParameters> stvk_parameters() const { return std::nullopt; }
};

/// The P-wave modulus \f$\lambda + 2\mu\f$ of a law at rest: its largest normal tangent entry
/// (the stiffness of a uniaxial strain; it scales penalties and force tolerances).
double p_wave_modulus(const ConstitutiveLaw& law);

/// Saint Venant-Kirchhoff (eq. 18): \f$S = \lambda\,\mathrm{tr}(E) I + 2\mu E\f$,
/// \f$W = \tfrac12 \lambda\,\mathrm{tr}(E)^2 + \mu\,E:E\f$, with
/// \f$\lambda = E\nu/((1+\nu)(1-2\nu))\f$ and \f$\mu = E/(2(1+\nu))\f$.
class SaintVenantKirchhoff final : public ConstitutiveLaw {
 public:
  /// Throws std::invalid_argument unless young > 0 and -1 < poisson < 0.5.
  SaintVenantKirchhoff(double young, double poisson);
  double energy(const Mat3& E) const override;
  Mat3 stress(const Mat3& E) const override;
  Mat6 tangent(const Mat3& E) const override;
  std::string name() const override { return "stvk"; }
  std::optional<LameParameters> stvk_parameters() const override { return LameParameters{m_lambda, m_mu}; }
  double lambda() const { return m_lambda; }
  double mu() const { return m_mu; }
  /// The Hooke matrix of appendix B (with the typo fixed: factor \f$(1+\nu)(1-2\nu)\f$).
  const Mat6& hooke() const { return m_hooke; }

 private:
  double m_lambda;
  double m_mu;
  Mat6 m_hooke;
};

/// Builds a law by its scene name ("stvk").
std::unique_ptr<ConstitutiveLaw> make_law(const std::string& name, double young, double poisson);

/// Voigt strain vector (engineering shears) of a symmetric tensor.
Vec6 strain_to_voigt(const Mat3& E);
/// Symmetric stress tensor from its Voigt vector (no factor 2 on shears).
Mat3 stress_from_voigt(const Vec6& s);
/// Von Mises equivalent of a symmetric stress tensor.
double von_mises(const Mat3& sigma);

}  // namespace fascia
