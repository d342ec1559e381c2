#pragma once
/// @file
/// Isoparametric shape functions and quadrature of the finite elements.
///
/// Tetrahedron (natural coordinates \f$\xi \in\f$ the unit simplex): \f$N_0 = 1 - \xi - \eta - \zeta\f$,
/// \f$N_1 = \xi\f$, \f$N_2 = \eta\f$, \f$N_3 = \zeta\f$; one point at the centroid, weight 1/6.
/// Hexahedron (\f$\xi \in [-1, 1]^3\f$): \f$N_a = \tfrac18 (1 + \xi\xi_a)(1 + \eta\eta_a)(1 + \zeta\zeta_a)\f$;
/// 2 x 2 x 2 Gauss-Legendre points \f$\pm 1/\sqrt3\f$, weight 1.
/// With \f$J = \sum_a X_a (\partial N_a / \partial\xi)^T\f$ the rest gradient is
/// \f$\nabla N_a = J^{-T} \partial N_a / \partial \xi\f$ and the volume element \f$\det J\f$.

#include <array>
#include <vector>

#include "fascia/mesh/volume_mesh.hpp"

namespace fascia {

inline constexpr int kMaxElementNodes = 8;

struct NaturalPoint {
  Vec3 xi = Vec3::Zero();
  double weight = 0.0;
};

/// Quadrature rule: 1 point (tet) or 2 x 2 x 2 Gauss (hex).
std::vector<NaturalPoint> element_quadrature(ElementKind kind);

/// Natural centre: (1/4, 1/4, 1/4) or (0, 0, 0).
Vec3 element_centre(ElementKind kind);

/// Shape function values at xi (nodes_per_element entries).
std::array<double, kMaxElementNodes> shape_values(ElementKind kind, const Vec3& xi);

/// \f$\partial N_a / \partial \xi\f$ at xi.
std::array<Vec3, kMaxElementNodes> shape_natural_derivatives(ElementKind kind, const Vec3& xi);

/// Rest gradients and volume element of one element at a natural point.
struct ElementPointGeometry {
  std::array<Vec3, kMaxElementNodes> gradient{};  ///< \f$\nabla N_a\f$ in rest space
  double det_j = 0.0;                             ///< \f$\det J\f$ (> 0 for a valid element)
};

/// Throws std::invalid_argument when det J <= 0 (an inverted or flat element).
ElementPointGeometry element_point_geometry(ElementKind kind, const Vec3* nodes, const Vec3& xi);

/// Natural coordinates of a rest point (exact for tets, Newton for hexes); returns false when the
/// iteration fails. The point is inside when `inside_element` holds for the result.
bool natural_coordinates(ElementKind kind, const Vec3* nodes, const Vec3& p, Vec3& xi);

/// True when xi lies in the reference element, with a tolerance.
bool inside_element(ElementKind kind, const Vec3& xi, double tolerance = 1e-9);

}  // namespace fascia
