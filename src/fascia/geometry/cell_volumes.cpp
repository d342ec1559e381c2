#include "fascia/geometry/cell_volumes.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "fascia/shape/bucket_grid.hpp"

namespace fascia {

namespace {

/// Largest lattice (samples) the estimate builds.
constexpr double kMaxLatticeSamples = 3e7;

/// Counts, per point, the inside samples of a lattice of spacing h nearest to it (cell centres
/// (i + 1/2) h of the parameter box). Returns the number of inside samples.
long count_nearest(const SamplingDomain& domain, const BucketGrid& buckets, double h, std::vector<long>& count) {
  int n[3] = {1, 1, 1};
  double total = 1.0;
  for (int k = 0; k < domain.dimension; ++k) {
    n[k] = std::max(1, static_cast<int>(std::ceil(domain.extent[static_cast<size_t>(k)] / h)));
    total *= n[k];
  }
  if (total > kMaxLatticeSamples) {
    std::ostringstream s;
    s << "integration volumes: a lattice of " << total << " samples is too large (at most " << kMaxLatticeSamples
      << "): use a larger integration radius";
    throw std::invalid_argument(s.str());
  }
  count.assign(static_cast<size_t>(buckets.size()), 0);
  long inside = 0;
  std::vector<int> nearest;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        Vec3 u((i + 0.5) * h, (j + 0.5) * h, (k + 0.5) * h);
        for (int a = 0; a < domain.dimension; ++a) u[a] = std::min(u[a], domain.extent[static_cast<size_t>(a)]);
        const Vec3 x = domain.point(u);
        if (!domain.contains(x)) continue;
        buckets.nearest(x, 1, nearest);
        ++count[static_cast<size_t>(nearest.front())];
        ++inside;
      }
  return inside;
}

}  // namespace

std::vector<double> voronoi_cell_volumes(const SamplingDomain& domain, const std::vector<Vec3>& points, double spacing,
                                         const CellVolumeOptions& options) {
  if (points.empty()) throw std::invalid_argument("integration volumes: no point");
  if (!(spacing > 0.0) || !std::isfinite(spacing)) throw std::invalid_argument("integration volumes: the spacing must be positive");
  if (options.samples_per_spacing < 1) throw std::invalid_argument("integration volumes: samples_per_spacing must be >= 1");
  const BucketGrid buckets(points, spacing);
  double h = spacing / options.samples_per_spacing;
  std::vector<long> count;
  for (int attempt = 0;; ++attempt, h *= 0.5) {
    const long inside = count_nearest(domain, buckets, h, count);
    if (inside == 0) throw std::invalid_argument("integration volumes: the region holds no lattice sample");
    long empty = 0;
    for (long c : count) empty += c == 0;
    if (empty == 0) {
      const double lattice_measure = static_cast<double>(inside) * std::pow(h, domain.dimension);
      const double measure = domain.measure ? *domain.measure : lattice_measure;
      std::vector<double> volume(points.size());
      for (size_t s = 0; s < points.size(); ++s)
        volume[s] = measure * domain.measure_factor * static_cast<double>(count[s]) / static_cast<double>(inside);
      return volume;
    }
    if (attempt == options.refinements) {
      std::ostringstream s;
      s << "integration volumes: " << empty << " point(s) own no lattice sample at spacing " << h
        << " (points outside the region, or coincident)";
      throw std::invalid_argument(s.str());
    }
  }
}

}  // namespace fascia
