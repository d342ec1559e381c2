#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "fascia/geometry/primitive.hpp"

namespace fascia::test {
namespace {

const BoxShape kBox{Vec3(-0.2, 0.1, 0.3), Vec3(0.9, 0.7, 1.8)};
const CylinderShape kCylinder{2, 0.4, 1.5, Vec3(0.1, -0.2, 0.3)};
const SheetShape kSheet{Vec3(0.1, 0.4, -0.3), Vec3(1.3, 1.2, -0.3), 0.02};  // normal z
const RodShape kRod{Vec3(0.2, 0.1, -0.4), Vec3(1.1, 0.8, 0.5), 3e-4};

/// A step clearly beyond the contains tolerance (1e-9 of the size) but tiny for the body.
constexpr double kOutsideStep = 1e-6;
/// A step well inside the contains tolerance: round-off on the boundary.
constexpr double kRoundoffStep = 1e-13;

TEST(Primitive, NamesDimensionsAndMeasureFactors) {
  EXPECT_EQ(primitive_name(kBox), "box");
  EXPECT_EQ(primitive_name(kCylinder), "cylinder");
  EXPECT_EQ(primitive_name(kSheet), "sheet");
  EXPECT_EQ(primitive_name(kRod), "rod");
  EXPECT_EQ(dimension(kBox), 3);
  EXPECT_EQ(dimension(kCylinder), 3);
  EXPECT_EQ(dimension(kSheet), 2);
  EXPECT_EQ(dimension(kRod), 1);
  EXPECT_EQ(measure_factor(kBox), 1.0);
  EXPECT_EQ(measure_factor(kSheet), 0.02);
  EXPECT_EQ(measure_factor(kRod), 3e-4);
}

TEST(Primitive, Volumes) {
  EXPECT_NEAR(volume(kBox), 1.1 * 0.6 * 1.5, 1e-15);
  EXPECT_NEAR(volume(kCylinder), std::numbers::pi * 0.16 * 1.5, 1e-15);
  EXPECT_NEAR(volume(kSheet), 1.2 * 0.8 * 0.02, 1e-15);
  EXPECT_NEAR(volume(kRod), std::sqrt(0.81 + 0.49 + 0.81) * 3e-4, 1e-15);
}

TEST(Primitive, BoundingBoxes) {
  Vec3 lo, hi;
  bounding_box(kCylinder, lo, hi);
  EXPECT_LT((lo - Vec3(-0.3, -0.6, 0.3)).norm(), 1e-15);
  EXPECT_LT((hi - Vec3(0.5, 0.2, 1.8)).norm(), 1e-15);
  bounding_box(kRod, lo, hi);
  EXPECT_LT((lo - kRod.from).norm(), 1e-15);
  EXPECT_LT((hi - kRod.to).norm(), 1e-15);
  bounding_box(kSheet, lo, hi);
  EXPECT_EQ(lo, kSheet.min);
  EXPECT_EQ(hi, kSheet.max);
}

TEST(Primitive, ContainsCountsTheBoundaryAsInside) {
  // Box: corners and faces in, just beyond them out.
  EXPECT_TRUE(contains(kBox, kBox.min));
  EXPECT_TRUE(contains(kBox, kBox.max + Vec3::Constant(kRoundoffStep)));
  EXPECT_FALSE(contains(kBox, kBox.max + Vec3(kOutsideStep, 0, 0)));
  EXPECT_FALSE(contains(kBox, kBox.min - Vec3(0, 0, kOutsideStep)));
  // Cylinder: the rim of both end faces in, beyond the lateral surface out, the bounding-box
  // corner out.
  const Vec3 rim = kCylinder.origin + Vec3(kCylinder.radius * std::cos(0.3), kCylinder.radius * std::sin(0.3), 0.0);
  EXPECT_TRUE(contains(kCylinder, rim));
  EXPECT_TRUE(contains(kCylinder, rim + Vec3(0, 0, kCylinder.length)));
  EXPECT_FALSE(contains(kCylinder, rim * 1.0 + (rim - kCylinder.origin).normalized() * kOutsideStep));
  EXPECT_FALSE(contains(kCylinder, rim - Vec3(0, 0, kOutsideStep)));
  EXPECT_FALSE(contains(kCylinder, kCylinder.origin + Vec3(0.39, 0.39, 0.5)));
  // Sheet: on the mid-surface only.
  EXPECT_TRUE(contains(kSheet, Vec3(0.7, 0.8, -0.3)));
  EXPECT_TRUE(contains(kSheet, kSheet.max));
  EXPECT_FALSE(contains(kSheet, Vec3(0.7, 0.8, -0.3 + kOutsideStep)));
  EXPECT_FALSE(contains(kSheet, Vec3(1.3 + kOutsideStep, 0.8, -0.3)));
  // Rod: on the axis between its ends.
  EXPECT_TRUE(contains(kRod, kRod.from));
  EXPECT_TRUE(contains(kRod, 0.5 * (kRod.from + kRod.to)));
  EXPECT_TRUE(contains(kRod, kRod.to));
  EXPECT_FALSE(contains(kRod, kRod.to + kOutsideStep * (kRod.to - kRod.from).normalized()));
  EXPECT_FALSE(contains(kRod, 0.5 * (kRod.from + kRod.to) + Vec3(0, 0, kOutsideStep)));
}

TEST(Primitive, ValidationAndBases) {
  EXPECT_NO_THROW(validate_primitive(kBox));
  EXPECT_THROW(validate_primitive(BoxShape{Vec3::Zero(), Vec3(1, 0, 1)}), std::invalid_argument);
  EXPECT_THROW(validate_primitive(CylinderShape{3, 1.0, 1.0, Vec3::Zero()}), std::invalid_argument);
  EXPECT_THROW(validate_primitive(CylinderShape{0, 0.0, 1.0, Vec3::Zero()}), std::invalid_argument);
  EXPECT_THROW(validate_primitive(SheetShape{Vec3::Zero(), Vec3(1, 1, 1), 0.1}), std::invalid_argument);
  EXPECT_THROW(validate_primitive(SheetShape{Vec3::Zero(), Vec3(1, 0, 0), 0.1}), std::invalid_argument);
  EXPECT_THROW(validate_primitive(SheetShape{Vec3::Zero(), Vec3(1, 1, 0), 0.0}), std::invalid_argument);
  EXPECT_THROW(validate_primitive(RodShape{Vec3::Zero(), Vec3::Zero(), 1.0}), std::invalid_argument);
  EXPECT_EQ(sheet_normal_axis(kSheet), 2);
  Vec3 e, u, v;
  rod_basis(kRod, e, u, v);
  EXPECT_LT((u.cross(v) - e).norm(), 1e-15);
  EXPECT_NEAR(e.dot(u), 0.0, 1e-15);
  cylinder_basis(kCylinder, e, u, v);
  EXPECT_EQ(e, Vec3::UnitZ());
  EXPECT_LT((u.cross(v) - e).norm(), 1e-15);
}

}  // namespace
}  // namespace fascia::test
