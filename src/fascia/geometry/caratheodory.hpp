#pragma once
/// @file
/// Carathéodory compression of a positive quadrature rule: the same moments from fewer points.

#include <vector>

#include "fascia/math/types.hpp"

namespace fascia {

/// Given the values `basis(k, j)` of M functions at N points and positive weights w (one per
/// point), returns weights with at most M non-zero entries, all non-negative, that give the same
/// moments \f$\sum_j w_j \, \mathrm{basis}(k, j)\f$ to round-off (Carathéodory's theorem, made
/// constructive: move the weights along a null vector of M + 1 columns until one vanishes).
/// The moments are checked at the end; if round-off moved any of them by more than 1e-12 of the
/// largest, the input weights are returned unchanged.
std::vector<double> caratheodory_compress(const MatX& basis, const std::vector<double>& weights);

}  // namespace fascia
