#pragma once
/// @file
/// Checks shared by the Shepard and Wendland tests: the common properties on regular and
/// jittered clouds in volume, sheet and rod configurations, and the measured patch-test error.

#include <cstdio>
#include <functional>
#include <memory>

#include "fascia/shape/shape_factory.hpp"
#include "shape/shape_test_support.hpp"

namespace fascia::test {

/// Jitter of the irregular clouds, in spacings (a Poisson-disk-like perturbed grid).
inline constexpr double kJitter = 0.3;

using RadialMaker = std::function<std::unique_ptr<ShapeFunction>(const std::vector<Vec3>&, double spacing)>;

/// A radial configuration: frames (regular or jittered grid), its grid and spacing.
struct CloudCase {
  std::string name;
  FrameGrid grid;
  std::vector<Vec3> frames;
};

inline std::vector<CloudCase> cloud_cases() {
  std::vector<CloudCase> cases;
  unsigned seed = 100;
  for (const GridCase& c : grid_cases()) {
    cases.push_back({c.name + " regular", c.grid, grid_frames(c.grid)});
    cases.push_back({c.name + " jittered", c.grid, jittered_frames(c.grid, kJitter, seed++)});
  }
  return cases;
}

/// Partition of unity, finite differences and gradients in the hull for every configuration.
inline void check_radial_properties(const RadialMaker& make, int points_per_case) {
  unsigned seed = 200;
  for (const CloudCase& c : cloud_cases()) {
    SCOPED_TRACE(c.name);
    const double h = grid_spacing(c.grid);
    const auto shape = make(c.frames, h);
    const int n = static_cast<int>(c.frames.size());
    for (const Vec3& p : random_points(c.grid, points_per_case, seed++, 0.0, 0.3)) {
      expect_partition_of_unity(*shape, p, h);
      expect_gradients_match_fd(*shape, p, n, h);
      expect_gradients_in_subspace(*shape, p, grid_projector(c.grid));
    }
  }
}

/// Error of the linear patch moment \f$E = \sum_i x_i \nabla w_i^T - P\f$ at interior points of
/// the jittered clouds: prints the median over points of max |E_jk| and of the mean |E_jk| over
/// the hull's entries; returns the smallest of the medians over the configurations.
inline double report_patch_error(const char* label, const RadialMaker& make, int points_per_case) {
  double smallest = 1e300;
  unsigned seed = 300;
  for (const CloudCase& c : cloud_cases()) {
    if (c.name.find("jittered") == std::string::npos) continue;
    const double h = grid_spacing(c.grid);
    const auto shape = make(c.frames, h);
    const Mat3 projector = grid_projector(c.grid);
    const int d = c.grid.dimension();
    std::vector<double> max_entry, mean_entry;
    for (const Vec3& p : random_points(c.grid, points_per_case, seed++, 1.0)) {
      const Mat3 e = gradient_moment(*shape, p, c.frames) - projector;
      // Entries in the hull's own basis: B^T E B, d x d.
      MatX b(3, d);
      for (int a = 0, k = 0; a < 3; ++a) {
        if (c.grid.count[a] > 1) b.col(k++) = c.grid.axis[a];
      }
      const MatX local = b.transpose() * e * b;
      max_entry.push_back(local.cwiseAbs().maxCoeff());
      mean_entry.push_back(local.cwiseAbs().mean());
    }
    const double median_max = median(max_entry), median_mean = median(mean_entry);
    std::printf("[ patch    ] %s %s: median max|E| = %.3f, median mean|E| = %.3f (%d points)\n", label,
                c.name.c_str(), median_max, median_mean, points_per_case);
    smallest = std::min(smallest, median_max);
  }
  return smallest;
}

}  // namespace fascia::test
