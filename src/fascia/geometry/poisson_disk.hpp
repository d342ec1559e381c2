#pragma once
/// @file
/// Poisson-disk sampling (Bridson, "Fast Poisson disk sampling in arbitrary dimensions", 2007)
/// of a SamplingDomain: samples at least r apart, and maximal: every point of the region is
/// within 2r of a sample (a final pass over a lattice of spacing r/2 adds whatever Bridson's
/// front missed, e.g. other connected components or corners). Frames and integration points of
/// connective tissue are drawn this way (SPEC section 5.3).
///
/// Reproducible bit for bit from a seed on every platform: std::mt19937_64 (its output is fixed
/// by the standard) with our own conversion to double (53 high bits times 2^-53), candidate
/// directions by rejection in the unit ball (arithmetic and sqrt only, both exactly rounded).

#include <cstdint>
#include <random>
#include <vector>

#include "fascia/geometry/sampling_domain.hpp"

namespace fascia {

struct PoissonDiskOptions {
  double radius = 0.0;     ///< minimum distance r between samples (m), > 0
  std::uint64_t seed = 0;  ///< seed of std::mt19937_64
  int candidates = 30;     ///< Bridson's k: candidates tried around an active sample
};

/// Upper bound on the expected number of samples (measure / r^d): beyond it sampling throws.
inline constexpr double kMaxPoissonSamples = 2e6;

/// A double uniform in [0, 1): the 53 high bits of the generator's output times 2^-53.
inline double uniform_unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

/// The samples (world positions), in the order they were accepted. Throws std::invalid_argument
/// if r is not positive and finite, an extent along a used axis is not positive, the expected
/// count exceeds kMaxPoissonSamples, or no point of the region is found (an empty region).
std::vector<Vec3> poisson_disk_sample(const SamplingDomain& domain, const PoissonDiskOptions& options);

}  // namespace fascia
