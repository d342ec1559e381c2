#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "fascia/geometry/gap_region.hpp"

namespace fascia::test {
namespace {

TEST(GapRegion, SignedDistancesOfThePrimitives) {
  const BoxShape box{Vec3(0, 0, 0), Vec3(2, 1, 1)};
  EXPECT_NEAR(signed_distance(box, Vec3(1, 0.5, 0.5)), -0.5, 1e-15);  // centre: nearest faces at 0.5
  EXPECT_NEAR(signed_distance(box, Vec3(3, 0.5, 0.5)), 1.0, 1e-15);
  EXPECT_NEAR(signed_distance(box, Vec3(3, 2, 0.5)), std::sqrt(2.0), 1e-15);  // off an edge
  CylinderShape c;
  c.axis = 2;
  c.radius = 1.0;
  c.length = 2.0;
  EXPECT_NEAR(signed_distance(c, Vec3(0, 0, 1)), -1.0, 1e-15);
  EXPECT_NEAR(signed_distance(c, Vec3(3, 0, 1)), 2.0, 1e-15);
  EXPECT_NEAR(signed_distance(c, Vec3(0, 0.5, -0.5)), 0.5, 1e-15);
  EXPECT_NEAR(signed_distance(c, Vec3(4, 0, 6)), 5.0, 1e-15);  // off the rim: (3, 4)
  const SheetShape sheet{Vec3(0, 0, 0), Vec3(1, 1, 0), 0.01};
  EXPECT_NEAR(signed_distance(sheet, Vec3(0.5, 0.5, -0.3)), 0.3, 1e-15);
  const RodShape rod{Vec3(0, 0, 0), Vec3(1, 0, 0), 1e-4};
  EXPECT_NEAR(signed_distance(rod, Vec3(2, 0, 0)), 1.0, 1e-15);
  EXPECT_NEAR(signed_distance(rod, Vec3(0.5, 0.3, 0.4)), 0.5, 1e-15);
}

TEST(GapRegion, PointsOutsideBothWithinTheDistanceOfBoth) {
  const BoxShape lower{Vec3(0, 0, 0), Vec3(1, 1, 0.5)}, upper{Vec3(0, 0, 1), Vec3(1, 1, 1.5)};
  const SamplingDomain d = gap_domain(lower, upper, 0.5);
  EXPECT_TRUE(d.contains(Vec3(0.5, 0.5, 0.75)));
  EXPECT_TRUE(d.contains(Vec3(0.5, 0.5, 0.5)));   // on the lower surface
  EXPECT_FALSE(d.contains(Vec3(0.5, 0.5, 0.4)));  // inside the lower block
  EXPECT_FALSE(d.contains(Vec3(0.5, 0.5, 1.1)));  // inside the upper block
  EXPECT_TRUE(d.contains(Vec3(-0.2, 0.5, 0.75)));  // beside the gap, 0.32 from both
  EXPECT_FALSE(d.contains(Vec3(-0.45, 0.5, 0.75)));  // 0.51 from both
  EXPECT_NEAR(d.origin.z(), 0.5, 1e-15);
  EXPECT_NEAR(d.extent[2], 0.5, 1e-15);
  EXPECT_FALSE(d.measure.has_value());
  EXPECT_THROW(gap_domain(lower, upper, 0.2), std::invalid_argument);  // 0.5 apart: grown boxes do not meet
  EXPECT_THROW(gap_domain(lower, upper, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace fascia::test
