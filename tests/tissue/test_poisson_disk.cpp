#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>

#include "fascia/geometry/poisson_disk.hpp"
#include "fascia/shape/bucket_grid.hpp"

namespace fascia::test {
namespace {

struct DomainCase {
  const char* name;
  Primitive shape;
  double radius;
};

std::vector<DomainCase> domain_cases() {
  CylinderShape cylinder;
  cylinder.axis = 1;
  cylinder.radius = 0.4;
  cylinder.length = 1.2;
  cylinder.origin = Vec3(0.1, -0.3, 0.2);
  return {{"box", BoxShape{Vec3(-0.2, 0.1, 0.3), Vec3(0.9, 0.8, 1.0)}, 0.1},
          {"cylinder", cylinder, 0.1},
          {"sheet", SheetShape{Vec3(0, 0, 0.5), Vec3(1.5, 1.0, 0.5), 0.01}, 0.07},
          {"rod", RodShape{Vec3(0.1, 0.2, 0.3), Vec3(1.1, 0.9, 1.5), 1e-4}, 0.05}};
}

/// Smallest distance between two samples.
double min_distance(const std::vector<Vec3>& x) {
  const BucketGrid grid(x, 0.1);
  double best = INFINITY;
  std::vector<int> n;
  for (size_t i = 0; i < x.size(); ++i) {
    grid.nearest(x[i], 2, n);
    for (int j : n)
      if (j != static_cast<int>(i)) best = std::min(best, (x[i] - x[static_cast<size_t>(j)]).norm());
  }
  return best;
}

TEST(PoissonDisk, SamplesAreAtLeastRApartAndInside) {
  for (const DomainCase& c : domain_cases()) {
    SCOPED_TRACE(c.name);
    const SamplingDomain domain = primitive_domain(c.shape);
    const std::vector<Vec3> x = poisson_disk_sample(domain, {c.radius, 7});
    std::printf("[ poisson  ] %s: %zu samples at r = %.3f, min distance / r = %.6f\n", c.name, x.size(), c.radius,
                min_distance(x) / c.radius);
    ASSERT_GT(x.size(), 10u);
    EXPECT_GE(min_distance(x), c.radius * (1.0 - 1e-12));
    for (const Vec3& p : x) EXPECT_TRUE(contains(c.shape, p)) << p.transpose();
  }
}

TEST(PoissonDisk, IsMaximalNoEmptyBallOfRadius2R) {
  // Random points of the region: each is within 2r of a sample (Bridson's front plus the
  // lattice fill pass leave no hole that could take another sample of a ball of radius r).
  std::mt19937_64 rng(3);
  for (const DomainCase& c : domain_cases()) {
    SCOPED_TRACE(c.name);
    const SamplingDomain domain = primitive_domain(c.shape);
    const std::vector<Vec3> x = poisson_disk_sample(domain, {c.radius, 11});
    const BucketGrid grid(x, c.radius);
    double worst = 0.0;
    std::vector<int> n;
    for (int t = 0; t < 20000; ++t) {
      Vec3 u = Vec3::Zero();
      for (int k = 0; k < domain.dimension; ++k) u[k] = uniform_unit(rng) * domain.extent[static_cast<size_t>(k)];
      const Vec3 p = domain.point(u);
      if (!domain.contains(p)) continue;
      grid.nearest(p, 1, n);
      worst = std::max(worst, (p - x[static_cast<size_t>(n.front())]).norm());
    }
    std::printf("[ poisson  ] %s: largest distance to the nearest sample / r = %.3f\n", c.name, worst / c.radius);
    EXPECT_LT(worst, 2.0 * c.radius);
    EXPECT_GT(worst, 0.5 * c.radius);  // not a lattice finer than r: the test can fail
  }
}

TEST(PoissonDisk, SameSeedSamePointsBitForBitOtherSeedOtherPoints) {
  for (const DomainCase& c : domain_cases()) {
    SCOPED_TRACE(c.name);
    const SamplingDomain domain = primitive_domain(c.shape);
    const std::vector<Vec3> a = poisson_disk_sample(domain, {c.radius, 42});
    const std::vector<Vec3> b = poisson_disk_sample(domain, {c.radius, 42});
    const std::vector<Vec3> other = poisson_disk_sample(domain, {c.radius, 43});
    ASSERT_EQ(a.size(), b.size());
    for (size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(a[i] == b[i]) << i;
    EXPECT_FALSE(a.size() == other.size() && a.front() == other.front());
  }
}

TEST(PoissonDisk, FirstValuesOfTheGeneratorAreFixed) {
  // std::mt19937_64's 10000th output is fixed by the standard; our conversion is 53 bits.
  std::mt19937_64 rng;
  rng.discard(9999);
  EXPECT_EQ(rng(), 9981545732273789042ull);
  std::mt19937_64 r2(5);
  const double u = uniform_unit(r2);
  EXPECT_GE(u, 0.0);
  EXPECT_LT(u, 1.0);
  EXPECT_EQ(std::ldexp(u, 53), std::floor(std::ldexp(u, 53)));
}

TEST(PoissonDisk, FillsDisconnectedRegions) {
  // Two boxes 1 apart: a single Bridson front cannot cross the gap; the fill pass seeds both.
  class TwoBoxes final : public Region {
   public:
    bool contains(const Vec3& p) const override { return p.x() <= 1.0 || p.x() >= 2.0; }
  };
  SamplingDomain domain;
  domain.extent = {3.0, 1.0, 1.0};
  domain.region = std::make_shared<TwoBoxes>();
  const std::vector<Vec3> x = poisson_disk_sample(domain, {0.2, 1});
  int left = 0, right = 0;
  for (const Vec3& p : x) {
    EXPECT_TRUE(p.x() <= 1.0 || p.x() >= 2.0);
    left += p.x() <= 1.0;
    right += p.x() >= 2.0;
  }
  EXPECT_GT(left, 20);
  EXPECT_GT(right, 20);
}

TEST(PoissonDisk, RejectsBadInput) {
  const SamplingDomain domain = primitive_domain(BoxShape{});
  EXPECT_THROW(poisson_disk_sample(domain, {0.0, 1}), std::invalid_argument);
  EXPECT_THROW(poisson_disk_sample(domain, {-1.0, 1}), std::invalid_argument);
  EXPECT_THROW(poisson_disk_sample(domain, {NAN, 1}), std::invalid_argument);
  EXPECT_THROW(poisson_disk_sample(domain, {1e-5, 1}), std::invalid_argument);  // too many samples
  class Nothing final : public Region {
   public:
    bool contains(const Vec3&) const override { return false; }
  };
  SamplingDomain empty = domain;
  empty.region = std::make_shared<Nothing>();
  EXPECT_THROW(poisson_disk_sample(empty, {0.1, 1}), std::invalid_argument);
}

}  // namespace
}  // namespace fascia::test
