#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <stdexcept>

#include "fascia/geometry/quadrature.hpp"
#include "fascia/shape/grid_cell.hpp"
#include "util/tolerance.hpp"

namespace fascia::test {
namespace {

/// Round-off tolerance of sums of many quadrature weights (relative).
constexpr double kSumTolerance = 1e-12;
/// Smallest gap between sorted local coordinates (and to 0 and 1) of a Kuhn-rule point: its
/// distance to the simplex faces. The collapsed rules up to 4 points per axis keep above 1e-5.
constexpr double kInteriorMargin = 1e-6;

const BoxShape kBox{Vec3(-0.2, 0.1, 0.3), Vec3(0.9, 0.7, 1.8)};
const SheetShape kSheet{Vec3(0.1, -0.3, 0.4), Vec3(1.3, -0.3, 1.2), 0.02};  // normal y
const RodShape kRod{Vec3(0.2, 0.1, -0.4), Vec3(1.1, 0.8, 0.5), 3e-4};
const CylinderShape kCylinder{1, 0.4, 1.5, Vec3(0.1, -0.2, 0.3)};

struct ShapeCase {
  const char* name;
  Primitive shape;
  std::array<int, 3> count;
};

std::vector<ShapeCase> exact_cases() {
  return {{"box", kBox, {3, 4, 5}}, {"sheet", kSheet, {4, 3, 1}}, {"rod", kRod, {6, 1, 1}}};
}

TEST(Quadrature, GaussLegendreIsExactToDegree2nMinus1) {
  for (int n = 1; n <= 10; ++n) {
    std::vector<double> x, w;
    gauss_legendre_01(n, x, w);
    ASSERT_EQ(static_cast<int>(x.size()), n);
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
      sum += w[static_cast<size_t>(i)];
      EXPECT_GT(x[static_cast<size_t>(i)], 0.0);
      EXPECT_LT(x[static_cast<size_t>(i)], 1.0);
      if (i > 0) {
        EXPECT_GT(x[static_cast<size_t>(i)], x[static_cast<size_t>(i - 1)]);
      }
    }
    EXPECT_NEAR(sum, 1.0, 1e-14);
    for (int m = 0; m <= 2 * n; ++m) {
      double integral = 0.0;
      for (int i = 0; i < n; ++i) integral += w[static_cast<size_t>(i)] * std::pow(x[static_cast<size_t>(i)], m);
      if (m < 2 * n) {
        EXPECT_NEAR(integral, 1.0 / (m + 1), 1e-14) << "n = " << n << ", degree " << m;
      } else {
        EXPECT_GT(std::abs(integral - 1.0 / (m + 1)), 1e-14) << "degree 2n must not be exact, n = " << n;
      }
    }
  }
  std::vector<double> x, w;
  EXPECT_THROW(gauss_legendre_01(0, x, w), std::invalid_argument);
  EXPECT_THROW(gauss_legendre_01(11, x, w), std::invalid_argument);
}

TEST(Quadrature, VolumesSumToTheExactVolume) {
  for (const ShapeCase& c : exact_cases()) {
    const FrameGrid grid = grid_for(c.shape, c.count);
    for (CellRule rule : {CellRule::GaussLegendre, CellRule::KuhnSimplex}) {
      for (int per_cell = 1; per_cell <= 4; ++per_cell) {
        const std::vector<QuadraturePoint> points = integration_points(c.shape, grid, per_cell, rule);
        double sum = 0.0;
        for (const QuadraturePoint& q : points) {
          sum += q.volume;
          EXPECT_GT(q.volume, 0.0);
          EXPECT_TRUE(contains(c.shape, q.position));
        }
        EXPECT_NEAR(sum / volume(c.shape), 1.0, kSumTolerance) << c.name << " per_cell " << per_cell;
      }
    }
  }
}

TEST(Quadrature, CylinderPointsAreInsideAndVolumeIsClose) {
  const FrameGrid grid = grid_for(kCylinder, {6, 6, 6});
  for (int per_cell = 2; per_cell <= 4; ++per_cell) {
    const std::vector<QuadraturePoint> points = integration_points(kCylinder, grid, per_cell, CellRule::GaussLegendre);
    double sum = 0.0;
    for (const QuadraturePoint& q : points) {
      sum += q.volume;
      EXPECT_TRUE(contains(kCylinder, q.position));
    }
    const double error = sum / volume(kCylinder) - 1.0;
    std::printf("[ cylinder ] 6x6x6 frames, %d GL points per axis: %zu points, volume error %+.2f %%\n", per_cell,
                points.size(), 100.0 * error);
    EXPECT_LT(std::abs(error), 0.05);
  }
}

/// Key of the grid cell of a point (interior points are never on a cell boundary).
std::array<int, 3> cell_key(const FrameGrid& grid, const Vec3& p) { return locate_cell(grid, p).corner; }

TEST(Quadrature, KuhnPointsLieStrictlyInsideTheirSimplex) {
  for (const ShapeCase& c : exact_cases()) {
    const FrameGrid grid = grid_for(c.shape, c.count);
    for (int per_cell = 1; per_cell <= 4; ++per_cell) {
      for (const QuadraturePoint& q : integration_points(c.shape, grid, per_cell, CellRule::KuhnSimplex)) {
        const GridCell cell = locate_cell(grid, q.position);
        std::vector<double> sorted(cell.u.begin(), cell.u.begin() + cell.dimension);
        std::sort(sorted.begin(), sorted.end(), std::greater<>());
        sorted.insert(sorted.begin(), 1.0);
        sorted.push_back(0.0);
        // Gaps 1 - u_p1, u_p1 - u_p2, ..., u_pd - 0 are the barycentric coordinates.
        for (size_t k = 0; k + 1 < sorted.size(); ++k) {
          EXPECT_GT(sorted[k] - sorted[k + 1], kInteriorMargin)
              << c.name << " per_cell " << per_cell << " at " << q.position.transpose();
        }
      }
    }
  }
}

/// Integrates f over each grid cell with the given rule: map cell -> sum of f v.
std::map<std::array<int, 3>, double> cell_integrals(const Primitive& shape, const FrameGrid& grid, int per_cell,
                                                     CellRule rule, const std::function<double(const Vec3&)>& f) {
  std::map<std::array<int, 3>, double> sums;
  for (const QuadraturePoint& q : integration_points(shape, grid, per_cell, rule)) {
    sums[cell_key(grid, q.position)] += f(q.position) * q.volume;
  }
  return sums;
}

TEST(Quadrature, KuhnRuleIntegratesLinearFunctionsExactlyPerCell) {
  const auto linear = [](const Vec3& x) { return 1.7 + Vec3(0.3, -1.1, 0.6).dot(x); };
  for (const ShapeCase& c : exact_cases()) {
    const FrameGrid grid = grid_for(c.shape, c.count);
    const double cell_volume = cell_measure(grid) * measure_factor(c.shape);
    for (int per_cell = 1; per_cell <= 4; ++per_cell) {
      const auto sums = cell_integrals(c.shape, grid, per_cell, CellRule::KuhnSimplex, linear);
      int expected_cells = 1;
      for (int a = 0; a < 3; ++a) expected_cells *= std::max(1, grid.count[a] - 1);
      EXPECT_EQ(static_cast<int>(sums.size()), expected_cells);
      for (const auto& [key, sum] : sums) {
        GridCell cell = locate_cell(grid, grid.origin);
        cell.corner = key;
        const Vec3 centre = cell_point(grid, cell, {0.5, 0.5, 0.5});
        EXPECT_NEAR(sum, linear(centre) * cell_volume, kSumTolerance * std::abs(linear(centre) * cell_volume))
            << c.name << " per_cell " << per_cell;
      }
    }
  }
}

TEST(Quadrature, HigherKuhnRulesIntegrateQuadraticsExactlyPerCell) {
  const auto quadratic = [](const Vec3& x) { return 0.5 + x.x() * x.y() - 2.0 * x.z() * x.z() + x.x() * x.x(); };
  for (const ShapeCase& c : exact_cases()) {
    const FrameGrid grid = grid_for(c.shape, c.count);
    // Tensor Gauss with 3 points per axis is exact for quadratics: the reference.
    const auto reference = cell_integrals(c.shape, grid, 3, CellRule::GaussLegendre, quadratic);
    for (int per_cell = 2; per_cell <= 4; ++per_cell) {
      const auto sums = cell_integrals(c.shape, grid, per_cell, CellRule::KuhnSimplex, quadratic);
      for (const auto& [key, sum] : sums) {
        const double exact = reference.at(key);
        EXPECT_NEAR(sum, exact, kSumTolerance * (std::abs(exact) + cell_measure(grid) * measure_factor(c.shape)))
            << c.name << " per_cell " << per_cell;
      }
    }
  }
}

TEST(Quadrature, GridForSpansTheShape) {
  const FrameGrid box = grid_for(kBox, {3, 4, 5});
  EXPECT_LT((box.position(0, 0, 0) - kBox.min).norm(), 1e-15);
  EXPECT_LT((box.position(2, 3, 4) - kBox.max).norm(), 1e-14);

  const FrameGrid sheet = grid_for(kSheet, {4, 3, 7});
  EXPECT_EQ(sheet.count[2], 1);
  EXPECT_EQ(sheet.dimension(), 2);
  EXPECT_LT((sheet.axis[2].cross(Vec3::UnitY())).norm(), 1e-15);  // axis 2 is the normal
  EXPECT_LT((sheet.position(0, 0, 0) - kSheet.min).norm(), 1e-15);
  EXPECT_LT((sheet.position(3, 2, 0) - kSheet.max).norm(), 1e-14);

  const FrameGrid rod = grid_for(kRod, {6, 9, 9});
  EXPECT_EQ(rod.count[1], 1);
  EXPECT_EQ(rod.count[2], 1);
  EXPECT_LT((rod.position(0, 0, 0) - kRod.from).norm(), 1e-15);
  EXPECT_LT((rod.position(5, 0, 0) - kRod.to).norm(), 1e-14);
  Mat3 basis;
  basis << rod.axis[0], rod.axis[1], rod.axis[2];
  EXPECT_LT((basis.transpose() * basis - Mat3::Identity()).norm(), 1e-15);

  const FrameGrid cylinder = grid_for(kCylinder, {4, 5, 4});
  Vec3 lo, hi;
  bounding_box(kCylinder, lo, hi);
  EXPECT_LT((cylinder.position(3, 4, 3) - hi).norm(), 1e-14);

  EXPECT_THROW(grid_for(kBox, {1, 3, 3}), std::invalid_argument);
  EXPECT_THROW(grid_for(kRod, {1, 3, 3}), std::invalid_argument);
}

TEST(Quadrature, RejectsMismatchedGridsAndRules) {
  const FrameGrid sheet_grid = grid_for(kSheet, {4, 3, 1});
  EXPECT_THROW(integration_points(kBox, sheet_grid, 2, CellRule::GaussLegendre), std::invalid_argument);
  const FrameGrid box_grid = grid_for(kBox, {3, 3, 3});
  EXPECT_THROW(integration_points(kBox, box_grid, 0, CellRule::GaussLegendre), std::invalid_argument);
}

}  // namespace
}  // namespace fascia::test
