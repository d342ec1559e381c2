#pragma once
/// @file
/// Named tolerances and comparison helpers shared by the tests.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "fascia/math/types.hpp"

namespace fascia::test {

/// Relative agreement required between an analytic derivative and its central finite difference.
inline constexpr double kFiniteDifferenceTolerance = 1e-6;
/// Round-off level for quantities that are exactly zero in exact arithmetic (relative to scale).
inline constexpr double kRoundoffTolerance = 1e-10;

/// Relative difference |a - b| / max(|a|, |b|, floor).
inline double relative_difference(const MatX& a, const MatX& b, double floor = 1e-300) {
  const double scale = std::max({a.norm(), b.norm(), floor});
  return (a - b).norm() / scale;
}

}  // namespace fascia::test
