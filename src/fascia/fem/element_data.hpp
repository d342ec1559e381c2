#pragma once
/// @file
/// What a finite element keeps from its rest shape: volume, lumped node volumes, the rest
/// gradients its formulation needs, and (corotational) the linear stiffness matrix.

#include <array>
#include <vector>

#include "fascia/mesh/element_shape.hpp"
#include "fascia/material/constitutive_law.hpp"

namespace fascia {

enum class FemFormulation { Corotational, StVK };

/// "corotational" or "stvk".
std::string formulation_name(FemFormulation f);

/// Vectors and matrices of one element's nodal DOF (3 per node, at most 24).
using ElementVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 3 * kMaxElementNodes, 1>;
using ElementMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 3 * kMaxElementNodes, 3 * kMaxElementNodes>;

struct ElementQuadraturePoint {
  double weight = 0.0;                         ///< Gauss weight times det J (m^3)
  std::array<Vec3, kMaxElementNodes> gradient{};  ///< rest gradients \f$\nabla N_a\f$
};

struct FemElementData {
  int nodes = 4;
  double volume = 0.0;
  std::array<double, kMaxElementNodes> lumped_volume{};  ///< \f$\int N_a\,dV\f$ (row-sum lumping)
  std::vector<ElementQuadraturePoint> points;           ///< all formulations (StVK integrates on them)
  std::array<Vec3, kMaxElementNodes> centre_gradient{};  ///< \f$\nabla N_a\f$ at the natural centre
  /// Linear stiffness \f$K_e = \sum_q w_q B_q^T \mathbb{C}_0 B_q\f$ (corotational only), with
  /// \f$\mathbb{C}_0\f$ the law's tangent at zero strain. On the heap (MatX): a fixed-capacity
  /// 24 x 24 here would spread the elements' other data 4.6 KB apart.
  MatX linear_stiffness;
  /// A corotational linear tetrahedron of an isotropic law (\f$\mathbb{C}_0\f$ of Lamé form) takes the
  /// closed-form kernel (corotational_element.hpp), with these Lamé moduli times the volume (J).
  bool isotropic_tetrahedron = false;
  double lambda_volume = 0.0;
  double mu_volume = 0.0;
};

/// Strain-displacement matrix B (6 x 3n, Voigt with engineering shears) of rest gradients.
Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 3 * kMaxElementNodes> strain_displacement(
    const std::array<Vec3, kMaxElementNodes>& gradient, int nodes);

/// Throws std::invalid_argument for an inverted or flat element.
FemElementData prepare_element(ElementKind kind, FemFormulation formulation, const Vec3* nodes,
                               const ConstitutiveLaw& law);

}  // namespace fascia
