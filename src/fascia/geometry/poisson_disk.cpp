#include "fascia/geometry/poisson_disk.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace fascia {

namespace {

/// Bridson's background grid over the parameter box: cells of side r / sqrt(d), each holding
/// at most one sample, so the samples within r of u lie in the cells within ceil(sqrt(d)).
class SampleGrid {
 public:
  SampleGrid(const SamplingDomain& domain, double radius) : d_(domain.dimension), r_(radius) {
    cell_ = radius / std::sqrt(static_cast<double>(d_));
    reach_ = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(d_))));
    for (int k = 0; k < 3; ++k)
      count_[k] = k < d_ ? std::max(1, static_cast<int>(std::ceil(domain.extent[static_cast<size_t>(k)] / cell_))) : 1;
    cells_.assign(static_cast<size_t>(count_[0]) * count_[1] * count_[2], -1);
  }

  /// True if no sample lies closer than r to u.
  bool far_enough(const Vec3& u) const {
    int c[3];
    cell_of(u, c);
    int lo[3], hi[3];
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::max(0, c[k] - reach_);
      hi[k] = std::min(count_[k] - 1, c[k] + reach_);
    }
    for (int k = lo[2]; k <= hi[2]; ++k)
      for (int j = lo[1]; j <= hi[1]; ++j)
        for (int i = lo[0]; i <= hi[0]; ++i) {
          const int s = cells_[index(i, j, k)];
          if (s >= 0 && (samples_[static_cast<size_t>(s)] - u).squaredNorm() < r_ * r_) return false;
        }
    return true;
  }

  /// Stores u (far_enough(u) must hold) and returns its index.
  int add(const Vec3& u) {
    int c[3];
    cell_of(u, c);
    const int s = static_cast<int>(samples_.size());
    samples_.push_back(u);
    cells_[index(c[0], c[1], c[2])] = s;
    return s;
  }

  const Vec3& sample(int s) const { return samples_[static_cast<size_t>(s)]; }
  const std::vector<Vec3>& samples() const { return samples_; }

 private:
  void cell_of(const Vec3& u, int c[3]) const {
    for (int k = 0; k < 3; ++k)
      c[k] = k < d_ ? std::clamp(static_cast<int>(std::floor(u[k] / cell_)), 0, count_[k] - 1) : 0;
  }
  size_t index(int i, int j, int k) const {
    return static_cast<size_t>(i) + static_cast<size_t>(count_[0]) * (static_cast<size_t>(j) + static_cast<size_t>(count_[1]) * k);
  }

  int d_;
  double r_;
  double cell_ = 1.0;
  int reach_ = 1;
  int count_[3] = {1, 1, 1};
  std::vector<int> cells_;
  std::vector<Vec3> samples_;
};

class Sampler {
 public:
  Sampler(const SamplingDomain& domain, const PoissonDiskOptions& options)
      : domain_(domain), options_(options), grid_(domain, options.radius), rng_(options.seed) {}

  std::vector<Vec3> run() {
    seed_from_random_darts();
    fill_from_lattice();
    std::vector<Vec3> out;
    out.reserve(grid_.samples().size());
    for (const Vec3& u : grid_.samples()) out.push_back(domain_.point(u));
    return out;
  }

 private:
  bool in_box(const Vec3& u) const {
    for (int k = 0; k < domain_.dimension; ++k)
      if (u[k] < 0.0 || u[k] > domain_.extent[static_cast<size_t>(k)]) return false;
    return true;
  }
  bool acceptable(const Vec3& u) const { return in_box(u) && domain_.contains(domain_.point(u)) && grid_.far_enough(u); }

  /// A direction uniform on the unit sphere of the parameter space (rejection in the ball).
  Vec3 random_direction() {
    for (;;) {
      Vec3 v = Vec3::Zero();
      for (int k = 0; k < domain_.dimension; ++k) v[k] = 2.0 * uniform_unit(rng_) - 1.0;
      const double n2 = v.squaredNorm();
      if (n2 > 1e-12 && n2 <= 1.0) return v / std::sqrt(n2);
    }
  }

  /// Bridson's loop from the active samples: k candidates in the annulus [r, 2r) of a random
  /// active sample; one that is acceptable is added, else the sample retires.
  void grow() {
    const double r = options_.radius;
    while (!active_.empty()) {
      const size_t pick = static_cast<size_t>(uniform_unit(rng_) * static_cast<double>(active_.size()));
      const Vec3 centre = grid_.sample(active_[pick]);
      bool found = false;
      for (int c = 0; c < options_.candidates && !found; ++c) {
        const Vec3 u = centre + r * (1.0 + uniform_unit(rng_)) * random_direction();
        if (acceptable(u)) {
          active_.push_back(grid_.add(u));
          found = true;
        }
      }
      if (!found) {
        active_[pick] = active_.back();
        active_.pop_back();
      }
    }
  }

  /// The first sample: random points of the parameter box until one is inside.
  void seed_from_random_darts() {
    constexpr int kDarts = 10000;
    for (int t = 0; t < kDarts; ++t) {
      Vec3 u = Vec3::Zero();
      for (int k = 0; k < domain_.dimension; ++k) u[k] = uniform_unit(rng_) * domain_.extent[static_cast<size_t>(k)];
      if (acceptable(u)) {
        active_.push_back(grid_.add(u));
        grow();
        return;
      }
    }
  }

  /// Maximality: every inside point of a lattice of spacing r/2 farther than r from all samples
  /// becomes a sample (and grows a front). Afterwards each inside lattice point is within r of a
  /// sample, so each region point near an inside lattice point is within r + sqrt(d) r/4 < 2r.
  void fill_from_lattice() {
    const double h = 0.5 * options_.radius;
    int n[3] = {1, 1, 1};
    for (int k = 0; k < domain_.dimension; ++k)
      n[k] = static_cast<int>(std::floor(domain_.extent[static_cast<size_t>(k)] / h)) + 1;
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i) {
          const Vec3 u(i * h, j * h, k * h);
          if (!acceptable(u)) continue;
          active_.push_back(grid_.add(u));
          grow();
        }
    if (grid_.samples().empty()) throw std::invalid_argument("poisson disk: no point of the region was found (is it empty?)");
  }

  const SamplingDomain& domain_;
  PoissonDiskOptions options_;
  SampleGrid grid_;
  std::mt19937_64 rng_;
  std::vector<int> active_;
};

void check_options(const SamplingDomain& domain, const PoissonDiskOptions& options) {
  if (!(options.radius > 0.0) || !std::isfinite(options.radius))
    throw std::invalid_argument("poisson disk: the radius must be positive and finite");
  if (domain.dimension < 1 || domain.dimension > 3) throw std::invalid_argument("poisson disk: dimension must be 1, 2 or 3");
  if (options.candidates < 1) throw std::invalid_argument("poisson disk: candidates must be >= 1");
  double cells = 1.0;
  for (int k = 0; k < domain.dimension; ++k) {
    const double l = domain.extent[static_cast<size_t>(k)];
    if (!(l > 0.0) || !std::isfinite(l)) throw std::invalid_argument("poisson disk: the region has no extent along one of its axes");
    cells *= l / options.radius + 1.0;
  }
  if (cells > kMaxPoissonSamples) {
    std::ostringstream s;
    s << "poisson disk: radius " << options.radius << " is too small for the region (about " << cells
      << " samples, at most " << kMaxPoissonSamples << ")";
    throw std::invalid_argument(s.str());
  }
}

}  // namespace

std::vector<Vec3> poisson_disk_sample(const SamplingDomain& domain, const PoissonDiskOptions& options) {
  check_options(domain, options);
  return Sampler(domain, options).run();
}

}  // namespace fascia
