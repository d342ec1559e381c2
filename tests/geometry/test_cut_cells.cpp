// The rules of the grid cells a cylinder's surface cuts (geometry/cut_cells.hpp): positive,
// inside the region, exact for the polynomial moments they promise, and together exact for the
// disk's and the cylinder's closed-form moments.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "fascia/geometry/caratheodory.hpp"
#include "fascia/geometry/cut_cells.hpp"

namespace fascia {
namespace {

constexpr double kPi = std::numbers::pi;

/// \f$\int_{rect \cap disk} a^i b^j\f$ by brute force: 4000 panels of 5 Gauss points along b of
/// the chord integral (b^j (right^{i+1} - left^{i+1}) / (i + 1)); the square-root ends converge
/// as h^1.5, to about 4e-8 of the area on the whole disk (the closed-form tests below check the
/// rules to round-off).
double brute_force_moment(const SectionRectangle& r, double radius, int i, int j) {
  const double lo = std::max(r.b0, -radius), hi = std::min(r.b1, radius);
  if (!(hi > lo)) return 0.0;
  std::vector<double> x, w;
  gauss_legendre_01(5, x, w);
  const int panels = 4000;
  double sum = 0.0;
  for (int p = 0; p < panels; ++p)
    for (std::size_t q = 0; q < x.size(); ++q) {
      const double h = (hi - lo) / panels, b = lo + h * (p + x[q]);
      const double c = std::sqrt(std::max(0.0, radius * radius - b * b));
      const double left = std::max(r.a0, -c), right = std::min(r.a1, c);
      if (right > left)
        sum += h * w[q] * std::pow(b, j) * (std::pow(right, i + 1) - std::pow(left, i + 1)) / (i + 1);
    }
  return sum;
}

double rule_moment(const std::vector<SectionPoint>& rule, int i, int j) {
  double sum = 0.0;
  for (const SectionPoint& p : rule) sum += p.weight * std::pow(p.a, i) * std::pow(p.b, j);
  return sum;
}

/// Rectangles of a section of radius 1: cut near the top, at a corner, a sliver, across the
/// whole disk, and cut on two sides.
const std::vector<SectionRectangle> kCutRectangles = {
    {0.25, 0.5, 0.75, 1.0}, {0.5, 1.0, 0.5, 1.0}, {0.69, 0.75, 0.69, 0.75}, {-1.0, 1.0, -1.0, 1.0}, {-0.2, 0.3, 0.8, 1.1}};

TEST(CutCells, DiskRectangleRuleIsPositiveInsideAndExactToItsDegree) {
  const double radius = 1.0;
  for (const SectionRectangle& r : kCutRectangles) {
    ASSERT_EQ(classify_section(r, radius), SectionCut::Cut);
    for (int degree = 2; degree <= 4; ++degree) {
      const std::vector<SectionPoint> rule = disk_rectangle_rule(r, radius, degree);
      ASSERT_FALSE(rule.empty());
      EXPECT_LE(rule.size(), static_cast<std::size_t>((degree + 1) * (degree + 1)));
      for (const SectionPoint& p : rule) {
        EXPECT_GT(p.weight, 0.0);
        EXPECT_LE(p.a * p.a + p.b * p.b, radius * radius * (1.0 + 1e-12));
        EXPECT_TRUE(p.a >= r.a0 - 1e-14 && p.a <= r.a1 + 1e-14 && p.b >= r.b0 - 1e-14 && p.b <= r.b1 + 1e-14);
      }
      const double area = brute_force_moment(r, radius, 0, 0);
      for (int i = 0; i <= degree; ++i)
        for (int j = 0; j <= degree; ++j)
          EXPECT_NEAR(rule_moment(rule, i, j), brute_force_moment(r, radius, i, j), 1e-7 * area)
              << "a^" << i << " b^" << j << " over [" << r.a0 << ", " << r.a1 << "] x [" << r.b0 << ", " << r.b1 << "]";
    }
  }
}

TEST(CutCells, ClassifiesInsideOutsideAndCut) {
  EXPECT_EQ(classify_section({0.0, 0.5, 0.0, 0.5}, 1.0), SectionCut::Inside);
  EXPECT_EQ(classify_section({0.8, 1.2, 0.8, 1.2}, 1.0), SectionCut::Outside);
  EXPECT_EQ(classify_section({1.0, 1.5, -0.5, 0.5}, 1.0), SectionCut::Outside);  // touches at one point
  EXPECT_EQ(classify_section({0.5, 1.0, 0.5, 1.0}, 1.0), SectionCut::Cut);
  EXPECT_TRUE(disk_rectangle_rule({0.8, 1.2, 0.8, 1.2}, 1.0, 2).empty());
}

TEST(CutCells, CellsOfADiskSumToItsClosedFormMoments) {
  // A 7 x 7 grid over the disk's square, offset: moments of the whole disk of radius 0.8
  // about its centre, pi r^2, pi r^4 / 4 (a^2), pi r^6 / 8 (a^4), pi r^6 / 24 (a^2 b^2), zero odd.
  const double radius = 0.8, h = 2.0 * radius / 6.0;
  std::vector<SectionPoint> all;
  for (int v = 0; v < 6; ++v)
    for (int u = 0; u < 6; ++u) {
      const SectionRectangle r{-radius + u * h, -radius + (u + 1) * h, -radius + v * h, -radius + (v + 1) * h};
      if (classify_section(r, radius) == SectionCut::Cut) {
        const std::vector<SectionPoint> rule = disk_rectangle_rule(r, radius, 4);
        all.insert(all.end(), rule.begin(), rule.end());
      } else if (classify_section(r, radius) == SectionCut::Inside) {
        std::vector<double> x, w;
        gauss_legendre_01(3, x, w);
        for (std::size_t i = 0; i < 3; ++i)
          for (std::size_t j = 0; j < 3; ++j)
            all.push_back({r.a0 + h * x[i], r.b0 + h * x[j], h * h * w[i] * w[j]});
      }
    }
  const double r2 = radius * radius;
  EXPECT_NEAR(rule_moment(all, 0, 0), kPi * r2, 1e-13);
  EXPECT_NEAR(rule_moment(all, 2, 0), kPi * r2 * r2 / 4.0, 1e-13);
  EXPECT_NEAR(rule_moment(all, 0, 4), kPi * r2 * r2 * r2 / 8.0, 1e-13);
  EXPECT_NEAR(rule_moment(all, 2, 2), kPi * r2 * r2 * r2 / 24.0, 1e-13);
  EXPECT_NEAR(rule_moment(all, 1, 0), 0.0, 1e-14);
  EXPECT_NEAR(rule_moment(all, 1, 3), 0.0, 1e-14);
}

TEST(CutCells, ArcRuleIntegratesTheCircle) {
  // The arcs of all cells of a 5 x 5 grid: length 2 pi r, \oint a^2 ds = pi r^3, \oint a^4 b^2 ds
  // = pi r^7 / 8, and each cell's own arc against its angles.
  const double radius = 0.5, h = 2.0 * radius / 4.0;
  std::vector<SectionPoint> all;
  for (int v = 0; v < 4; ++v)
    for (int u = 0; u < 4; ++u) {
      const std::vector<SectionPoint> arc =
          arc_rule({-radius + u * h, -radius + (u + 1) * h, -radius + v * h, -radius + (v + 1) * h}, radius);
      all.insert(all.end(), arc.begin(), arc.end());
    }
  const double r = radius;
  EXPECT_NEAR(rule_moment(all, 0, 0), 2.0 * kPi * r, 1e-14);
  EXPECT_NEAR(rule_moment(all, 2, 0), kPi * r * r * r, 1e-14);
  EXPECT_NEAR(rule_moment(all, 4, 2), kPi * std::pow(r, 7) / 8.0, 1e-14);
  // The quarter [0, r] x [0, r] holds the arc from 0 to pi / 2: \int cos^3 = 2 / 3 (times r^4).
  const std::vector<SectionPoint> quarter = arc_rule({0.0, r, 0.0, r}, r);
  EXPECT_NEAR(rule_moment(quarter, 3, 0), 2.0 / 3.0 * std::pow(r, 4), 1e-15);
}

TEST(CutCells, CylinderVolumeAndSurfaceAreExact) {
  const CylinderShape c{1, 0.4, 1.5, Vec3(0.1, -0.2, 0.3)};
  for (const std::array<int, 3>& count : {std::array<int, 3>{6, 6, 6}, std::array<int, 3>{4, 9, 5}})
    for (CellRule rule : {CellRule::GaussLegendre, CellRule::KuhnSimplex}) {
    SCOPED_TRACE(rule == CellRule::GaussLegendre ? "Gauss-Legendre" : "Kuhn");
    const FrameGrid grid = grid_for(c, count);
    for (int per_cell = 1; per_cell <= 4; ++per_cell) {
      double v = 0.0;
      for (const QuadraturePoint& q : integration_points(c, grid, per_cell, rule)) {
        EXPECT_GT(q.volume, 0.0);
        EXPECT_TRUE(contains(c, q.position));
        v += q.volume;
      }
      EXPECT_NEAR(v, kPi * 0.16 * 1.5, 1e-13);
    }
    Vec3 vector_area = Vec3::Zero();
    double area = 0.0;
    Vec3 first_moment = Vec3::Zero();
    for (const SurfacePoint& s : cylinder_surface_points(c, grid, rule)) {
      vector_area += s.area;
      area += s.area.norm();
      first_moment += s.position.cwiseProduct(s.area);  // \oint x_k n_k = the volume, per k
    }
    EXPECT_LT(vector_area.norm(), 1e-13);
    EXPECT_NEAR(area, 2.0 * kPi * 0.4 * 1.5 + 2.0 * kPi * 0.16, 1e-13);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(first_moment[k], kPi * 0.16 * 1.5, 1e-13);
  }
}

TEST(CutCells, NoCutCellHoldsMorePointsThanTheBound) {
  // max_cut_cell_points is the scene loader's size estimate: an upper bound for every cut cell.
  const CylinderShape c{2, 0.4, 1.5, Vec3(0.1, -0.2, 0.3)};
  const std::array<int, 3> count{7, 8, 3};
  const FrameGrid grid = grid_for(c, count);
  for (CellRule rule : {CellRule::GaussLegendre, CellRule::KuhnSimplex})
    for (int per_cell = 1; per_cell <= 6; ++per_cell) {
      const CylinderCells cells(c, grid, per_cell, rule);
      std::size_t most = 0;
      for (int i = 0; i + 1 < count[0]; ++i)
        for (int j = 0; j + 1 < count[1]; ++j)
          for (int k = 0; k + 1 < count[2]; ++k) most = std::max(most, cells.cut_rule({i, j, k}).size());
      EXPECT_GT(most, 0u);
      EXPECT_LE(static_cast<int>(most), max_cut_cell_points(per_cell, rule)) << "per_cell " << per_cell;
    }
}

TEST(Caratheodory, KeepsMomentsWithAtMostOnePointPerMoment) {
  // 40 points on [0, 1] with Gauss weights of 1 / 40: the moments of 1, x, ..., x^5.
  const int n = 40, m = 6;
  MatX basis(m, n);
  std::vector<double> w(n, 1.0 / n);
  for (int j = 0; j < n; ++j)
    for (int k = 0; k < m; ++k) basis(k, j) = std::pow((j + 0.5) / n, k);
  const std::vector<double> kept = caratheodory_compress(basis, w);
  int nonzero = 0;
  for (double x : kept) {
    EXPECT_GE(x, 0.0);
    nonzero += x > 0.0;
  }
  EXPECT_LE(nonzero, m);
  const Eigen::VectorXd before = basis * Eigen::Map<const Eigen::VectorXd>(w.data(), n);
  const Eigen::VectorXd after = basis * Eigen::Map<const Eigen::VectorXd>(kept.data(), n);
  EXPECT_LT((before - after).cwiseAbs().maxCoeff(), 1e-14);
}

}  // namespace
}  // namespace fascia
