/// @file
/// triangulate_polygon: n - 2 triangles that tile the polygon exactly (their areas add up to the
/// polygon's, none lies outside it, all turn the polygon's way), for convex, concave, tilted and
/// clockwise polygons; the limits and the degenerate cases.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "fascia/mesh/polygon_triangulation.hpp"

namespace fascia {
namespace {

/// The polygon's corners (indices 0..n-1 into `nodes`).
std::vector<int> iota_corners(std::size_t n) {
  std::vector<int> c(n);
  for (std::size_t i = 0; i < n; ++i) c[i] = static_cast<int>(i);
  return c;
}

/// A planar polygon given in 2-D (u, v), placed in the plane through `origin` spanned by the
/// orthonormal `e1`, `e2`.
std::vector<Vec3> placed(const std::vector<std::array<double, 2>>& uv, const Vec3& origin, const Vec3& e1, const Vec3& e2) {
  std::vector<Vec3> nodes;
  for (const auto& p : uv) nodes.push_back(origin + p[0] * e1 + p[1] * e2);
  return nodes;
}

/// Shoelace area of a 2-D polygon (> 0 counter-clockwise).
double signed_area(const std::vector<std::array<double, 2>>& uv) {
  double a = 0.0;
  for (std::size_t i = 0; i < uv.size(); ++i) {
    const auto& p = uv[i];
    const auto& q = uv[(i + 1) % uv.size()];
    a += p[0] * q[1] - q[0] * p[1];
  }
  return 0.5 * a;
}

/// Even-odd test: is the 2-D point inside the polygon?
bool inside(const std::vector<std::array<double, 2>>& uv, double u, double v) {
  bool in = false;
  for (std::size_t i = 0, j = uv.size() - 1; i < uv.size(); j = i++) {
    const auto& a = uv[i];
    const auto& b = uv[j];
    if ((a[1] > v) != (b[1] > v) && u < (b[0] - a[0]) * (v - a[1]) / (b[1] - a[1]) + a[0]) in = !in;
  }
  return in;
}

/// Checks that the triangles tile the polygon: n - 2 of them, each turning like the polygon
/// (normal along `normal`), their areas adding up to |area|, each centroid inside the polygon.
void expect_tiles(const std::vector<std::array<double, 2>>& uv, const std::vector<Vec3>& nodes,
                  const std::vector<std::array<int, 3>>& triangles, const Vec3& normal) {
  ASSERT_EQ(triangles.size(), uv.size() - 2);
  double total = 0.0;
  for (const auto& t : triangles) {
    const Vec3 n = 0.5 * (nodes[t[1]] - nodes[t[0]]).cross(nodes[t[2]] - nodes[t[0]]);
    EXPECT_GT(n.dot(normal), 0.0) << "a triangle turns the other way or is degenerate";
    total += n.norm();
    const double u = (uv[t[0]][0] + uv[t[1]][0] + uv[t[2]][0]) / 3.0;
    const double v = (uv[t[0]][1] + uv[t[1]][1] + uv[t[2]][1]) / 3.0;
    EXPECT_TRUE(inside(uv, u, v)) << "a triangle lies outside the polygon";
  }
  EXPECT_NEAR(total, std::abs(signed_area(uv)), 1e-12 * std::abs(signed_area(uv)));
}

const Vec3 kE1 = Vec3(1.0, 2.0, 2.0) / 3.0;
const Vec3 kE2 = Vec3(2.0, 1.0, -2.0) / 3.0;  // orthonormal to kE1

TEST(PolygonTriangulation, ConcavePolygonsAreTiledInAnyPlaneAndOrientation) {
  const std::vector<std::vector<std::array<double, 2>>> polygons = {
      {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}},                  // L
      {{-1, 0}, {0, 0.4}, {1, 0}, {0, 1}},                               // dart (reflex at its second corner)
      {{0, 0}, {4, 0}, {4, 3}, {3, 3}, {3, 1}, {1, 1}, {1, 3}, {0, 3}},  // U
      {{0, 0}, {3, 0}, {3, 3}, {2, 1}, {1, 3}, {0, 3}},                  // W-ish comb
  };
  for (std::size_t p = 0; p < polygons.size(); ++p)
    for (const auto& axes : {std::pair{kE1, kE2}, std::pair{kE2, kE1}}) {  // counter-clockwise, then mirrored
      for (std::size_t first = 0; first < polygons[p].size(); ++first) {  // written from every corner
      std::vector<std::array<double, 2>> uv = polygons[p];
      std::rotate(uv.begin(), uv.begin() + static_cast<std::ptrdiff_t>(first), uv.end());
      SCOPED_TRACE("polygon " + std::to_string(p) + " from corner " + std::to_string(first) +
                   (axes.first == kE1 ? "" : ", mirrored"));
      const std::vector<Vec3> nodes = placed(uv, Vec3(0.3, -1.0, 2.0), axes.first, axes.second);
      std::vector<std::array<int, 3>> triangles;
      triangulate_polygon(iota_corners(uv.size()), nodes, triangles);
      expect_tiles(uv, nodes, triangles, axes.first.cross(axes.second) * (signed_area(uv) > 0 ? 1.0 : -1.0));
      }
    }
}

TEST(PolygonTriangulation, EveryStartingCornerOfARandomStarPolygonGivesATiling) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> radius(0.2, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    const int n = 4 + trial % 20;
    std::vector<std::array<double, 2>> uv;
    for (int k = 0; k < n; ++k) {
      const double a = 2.0 * std::numbers::pi * k / n, r = radius(random);
      uv.push_back({r * std::cos(a), r * std::sin(a)});
    }
    std::rotate(uv.begin(), uv.begin() + trial % n, uv.end());
    const std::vector<Vec3> nodes = placed(uv, Vec3::Zero(), kE1, kE2);
    std::vector<std::array<int, 3>> triangles;
    triangulate_polygon(iota_corners(uv.size()), nodes, triangles);
    SCOPED_TRACE(trial);
    expect_tiles(uv, nodes, triangles, kE1.cross(kE2));
  }
}

TEST(PolygonTriangulation, TrianglesAndCollinearCornersPassThroughAndTooFewIsAnError) {
  const std::vector<Vec3> nodes = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {0, 1, 0}};
  std::vector<std::array<int, 3>> out;
  triangulate_polygon(std::vector<int>{0, 1, 4}, nodes, out);
  EXPECT_EQ(out, (std::vector<std::array<int, 3>>{{0, 1, 4}}));
  out.clear();
  triangulate_polygon(std::vector<int>{0, 1, 2, 3}, nodes, out);  // collinear: a fan, degenerate (validation says so)
  EXPECT_EQ(out.size(), 2u);
  EXPECT_THROW(triangulate_polygon(std::vector<int>{0, 1}, nodes, out), std::invalid_argument);
}

TEST(PolygonTriangulation, LargePolygonsAreFannedWhenConvexAndRefusedWhenConcave) {
  const int n = kMaxEarClippingCorners + 44;
  std::vector<std::array<double, 2>> circle, star;
  for (int k = 0; k < n; ++k) {
    const double a = 2.0 * std::numbers::pi * k / n;
    circle.push_back({std::cos(a), std::sin(a)});
    const double r = k % 2 ? 0.5 : 1.0;
    star.push_back({r * std::cos(a), r * std::sin(a)});
  }
  std::vector<Vec3> nodes = placed(circle, Vec3::Zero(), kE1, kE2);
  std::vector<std::array<int, 3>> out;
  triangulate_polygon(iota_corners(n), nodes, out);
  expect_tiles(circle, nodes, out, kE1.cross(kE2));
  nodes = placed(star, Vec3::Zero(), kE1, kE2);
  try {
    triangulate_polygon(iota_corners(n), nodes, out);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "a concave polygon of 300 corners (Fascia splits concave polygons of up to 256): "
                                     "triangulate it when exporting the mesh");
  }
}

}  // namespace
}  // namespace fascia
