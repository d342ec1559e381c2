#include <gtest/gtest.h>

#include <cstdio>
#include <numeric>
#include <stdexcept>

#include "fascia/geometry/cell_volumes.hpp"
#include "fascia/geometry/poisson_disk.hpp"

namespace fascia::test {
namespace {

struct VolumeCase {
  const char* name;
  Primitive shape;
  double radius;
};

std::vector<VolumeCase> volume_cases() {
  CylinderShape cylinder;
  cylinder.axis = 2;
  cylinder.radius = 0.3;
  cylinder.length = 0.8;
  return {{"box", BoxShape{Vec3(0, 0, 0), Vec3(1.0, 0.6, 0.5)}, 0.1},
          {"cylinder", cylinder, 0.1},
          {"sheet", SheetShape{Vec3(0, 0.2, 0), Vec3(1.2, 0.2, 0.8), 0.02}, 0.08},
          {"rod", RodShape{Vec3(0, 0, 0), Vec3(0.6, 0.8, 0.0), 3e-4}, 0.05}};
}

TEST(CellVolumes, PartitionTheRegionEveryVolumePositive) {
  for (const VolumeCase& c : volume_cases()) {
    SCOPED_TRACE(c.name);
    const SamplingDomain domain = primitive_domain(c.shape);
    const std::vector<Vec3> x = poisson_disk_sample(domain, {c.radius, 8});
    const std::vector<double> v = voronoi_cell_volumes(domain, x, c.radius);
    const double sum = std::accumulate(v.begin(), v.end(), 0.0);
    EXPECT_NEAR(sum, volume(c.shape), 1e-12 * volume(c.shape));
    for (double vs : v) EXPECT_GT(vs, 0.0);
    const double mean = sum / static_cast<double>(v.size());
    const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
    std::printf("[ volumes  ] %s: %zu points, sum / volume - 1 = %.1e, min / mean = %.3f, max / mean = %.3f\n", c.name,
                v.size(), sum / volume(c.shape) - 1.0, *lo / mean, *hi / mean);
  }
}

TEST(CellVolumes, ConvergeUnderLatticeRefinement) {
  // |v(2n) - v(n)| over the points shrinks as the lattice refines (first order in h: cells
  // are counted by whole samples along their boundary).
  for (const VolumeCase& c : volume_cases()) {
    SCOPED_TRACE(c.name);
    const SamplingDomain domain = primitive_domain(c.shape);
    const std::vector<Vec3> x = poisson_disk_sample(domain, {c.radius, 8});
    std::vector<std::vector<double>> v;
    const int levels[] = {4, 8, 16};
    for (int n : levels) {
      CellVolumeOptions o;
      o.samples_per_spacing = n;
      v.push_back(voronoi_cell_volumes(domain, x, c.radius, o));
    }
    const auto change = [&](int a) {
      double d = 0.0, total = 0.0;
      for (size_t s = 0; s < x.size(); ++s) {
        d += std::abs(v[static_cast<size_t>(a + 1)][s] - v[static_cast<size_t>(a)][s]);
        total += v[static_cast<size_t>(a)][s];
      }
      return d / total;
    };
    const double first = change(0), second = change(1);
    std::printf("[ volumes  ] %s: relative L1 change 4 -> 8: %.2e, 8 -> 16: %.2e\n", c.name, first, second);
    EXPECT_LT(second, 0.75 * first);
    EXPECT_LT(second, 0.05);
  }
}

TEST(CellVolumes, RejectsPointsOutsideOrNone) {
  const SamplingDomain domain = primitive_domain(BoxShape{});
  EXPECT_THROW(voronoi_cell_volumes(domain, {}, 0.1), std::invalid_argument);
  EXPECT_THROW(voronoi_cell_volumes(domain, {Vec3(0.5, 0.5, 0.5)}, 0.0), std::invalid_argument);
  // A point far outside owns no sample even after refinement.
  EXPECT_THROW(voronoi_cell_volumes(domain, {Vec3(0.5, 0.5, 0.5), Vec3(9, 9, 9)}, 0.25), std::invalid_argument);
}

}  // namespace
}  // namespace fascia::test
