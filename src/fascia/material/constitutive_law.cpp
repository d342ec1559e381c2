#include "fascia/material/constitutive_law.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fascia {

double p_wave_modulus(const ConstitutiveLaw& law) {
  const Mat6 c = law.tangent(Mat3::Zero());
  return std::max({c(0, 0), c(1, 1), c(2, 2)});
}

SaintVenantKirchhoff::SaintVenantKirchhoff(double young, double poisson) {
  if (!(young > 0.0) || !std::isfinite(young))
    throw std::invalid_argument("Young's modulus must be positive and finite");
  if (!(poisson > -1.0 && poisson < 0.5))
    throw std::invalid_argument("Poisson ratio must lie in (-1, 0.5)");
  m_lambda = young * poisson / ((1.0 + poisson) * (1.0 - 2.0 * poisson));
  m_mu = young / (2.0 * (1.0 + poisson));
  m_hooke.setZero();
  m_hooke.topLeftCorner<3, 3>().setConstant(m_lambda);
  m_hooke.topLeftCorner<3, 3>().diagonal().array() += 2.0 * m_mu;
  m_hooke.bottomRightCorner<3, 3>().diagonal().setConstant(m_mu);
}

double SaintVenantKirchhoff::energy(const Mat3& E) const {
  const double tr = E.trace();
  return 0.5 * m_lambda * tr * tr + m_mu * E.squaredNorm();
}

Mat3 SaintVenantKirchhoff::stress(const Mat3& E) const {
  return m_lambda * E.trace() * Mat3::Identity() + 2.0 * m_mu * E;
}

Mat6 SaintVenantKirchhoff::tangent(const Mat3& /*E*/) const { return m_hooke; }

std::unique_ptr<ConstitutiveLaw> make_law(const std::string& name, double young, double poisson) {
  if (name == "stvk") return std::make_unique<SaintVenantKirchhoff>(young, poisson);
  throw std::invalid_argument("unknown constitutive law '" + name + "' (expected: stvk)");
}

Vec6 strain_to_voigt(const Mat3& E) {
  Vec6 v;
  v << E(0, 0), E(1, 1), E(2, 2), 2.0 * E(0, 1), 2.0 * E(1, 2), 2.0 * E(0, 2);
  return v;
}

Mat3 stress_from_voigt(const Vec6& s) {
  Mat3 S;
  S << s[0], s[3], s[5],
       s[3], s[1], s[4],
       s[5], s[4], s[2];
  return S;
}

double von_mises(const Mat3& s) {
  const double d01 = s(0, 0) - s(1, 1), d12 = s(1, 1) - s(2, 2), d20 = s(2, 2) - s(0, 0);
  const double shear = s(0, 1) * s(0, 1) + s(1, 2) * s(1, 2) + s(0, 2) * s(0, 2);
  return std::sqrt(0.5 * (d01 * d01 + d12 * d12 + d20 * d20) + 3.0 * shear);
}

}  // namespace fascia
