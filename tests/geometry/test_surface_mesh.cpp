#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <set>

#include "fascia/geometry/quadrature.hpp"
#include "fascia/geometry/surface_mesh.hpp"

namespace fascia::test {
namespace {

const BoxShape kBox{Vec3(-0.2, 0.1, 0.3), Vec3(0.9, 0.7, 1.8)};
const CylinderShape kCylinder{0, 0.4, 1.5, Vec3(0.1, -0.2, 0.3)};
const SheetShape kSheet{Vec3(0.1, -0.3, 0.4), Vec3(1.3, -0.3, 1.2), 0.02};
const RodShape kRod{Vec3(0.2, 0.1, -0.4), Vec3(1.1, 0.8, 0.5), 3e-4};

/// Smallest cell measure accepted as non-degenerate, relative to the square (or length) of the
/// body size.
constexpr double kDegenerateFraction = 1e-8;

/// Area of a triangle or a (planar) quad split along its first diagonal; length of a line.
double cell_measure_of(const SurfaceMesh& mesh, const std::vector<int>& cell) {
  const auto p = [&](int k) { return mesh.points[static_cast<size_t>(cell[static_cast<size_t>(k)])]; };
  if (cell.size() == 2) return (p(1) - p(0)).norm();
  double area = 0.5 * (p(1) - p(0)).cross(p(2) - p(0)).norm();
  if (cell.size() == 4) area += 0.5 * (p(2) - p(0)).cross(p(3) - p(0)).norm();
  return area;
}

/// Volume enclosed by a closed, outward oriented surface: sum of signed tetrahedra to the origin.
double enclosed_volume(const SurfaceMesh& mesh) {
  double v = 0.0;
  for (const auto& c : mesh.cells) {
    const auto p = [&](size_t k) { return mesh.points[static_cast<size_t>(c[k])]; };
    for (size_t k = 1; k + 1 < c.size(); ++k) v += p(0).dot(p(k).cross(p(k + 1))) / 6.0;
  }
  return v;
}

/// Common checks: cell sizes match the VTK type, indices valid and distinct, measures positive,
/// points inside the body. Returns the total measure of the cells.
double check_mesh(const Primitive& shape, const SurfaceMesh& mesh, int vtk_type, size_t cell_size) {
  EXPECT_EQ(mesh.vtk_cell_type, vtk_type);
  EXPECT_FALSE(mesh.cells.empty());
  Vec3 lo, hi;
  bounding_box(shape, lo, hi);
  const double size = (hi - lo).norm();
  const double smallest = kDegenerateFraction * (cell_size == 2 ? size : size * size);
  double total = 0.0;
  for (const auto& c : mesh.cells) {
    EXPECT_EQ(c.size(), cell_size);
    std::set<int> distinct(c.begin(), c.end());
    EXPECT_EQ(distinct.size(), c.size());
    for (int i : c) {
      EXPECT_GE(i, 0);
      EXPECT_LT(i, static_cast<int>(mesh.points.size()));
    }
    const double m = cell_measure_of(mesh, c);
    EXPECT_GT(m, smallest);
    total += m;
  }
  for (const Vec3& p : mesh.points) EXPECT_TRUE(contains(shape, p)) << p.transpose();
  return total;
}

TEST(SurfaceMesh, BoxIsAClosedQuadSurfaceFollowingTheGrid) {
  const FrameGrid grid = grid_for(kBox, {3, 4, 5});
  const SurfaceMesh mesh = surface_mesh(kBox, grid, 2);
  const Vec3 e = kBox.max - kBox.min;
  const double area = check_mesh(kBox, mesh, 9, 4);
  EXPECT_NEAR(area, 2.0 * (e.x() * e.y() + e.y() * e.z() + e.z() * e.x()), 1e-12);
  EXPECT_NEAR(enclosed_volume(mesh), volume(kBox), 1e-12);  // closed and outward
  // (count - 1) * refine subdivisions per edge: 4, 6, 8 along x, y, z.
  EXPECT_EQ(mesh.cells.size(), 2u * (4 * 6 + 6 * 8 + 8 * 4));
}

TEST(SurfaceMesh, CylinderIsAClosedTriangulatedSurface) {
  const FrameGrid grid = grid_for(kCylinder, {6, 4, 4});
  const SurfaceMesh mesh = surface_mesh(kCylinder, grid, 2);
  check_mesh(kCylinder, mesh, 5, 3);
  const double error = enclosed_volume(mesh) / volume(kCylinder) - 1.0;
  std::printf("[ cylinder ] surface of %zu triangles, enclosed volume error %+.3f %%\n", mesh.cells.size(),
              100.0 * error);
  EXPECT_LT(error, 0.0);  // an inscribed polygon: a little less, and positive (outward normals)
  EXPECT_GT(error, -0.02);
  // Lateral points and cap rims lie on the surface exactly (up to round-off).
  int on_surface = 0;
  for (const Vec3& p : mesh.points) {
    const double r = std::hypot(p.y() - kCylinder.origin.y(), p.z() - kCylinder.origin.z());
    const double t = p.x() - kCylinder.origin.x();
    const bool on_side = std::abs(r - kCylinder.radius) < 1e-12;
    const bool on_cap = std::abs(t) < 1e-12 || std::abs(t - kCylinder.length) < 1e-12;
    EXPECT_TRUE(on_side || on_cap) << p.transpose();
    on_surface += on_side || on_cap;
  }
  EXPECT_EQ(on_surface, static_cast<int>(mesh.points.size()));
}

TEST(SurfaceMesh, SheetIsItsRectangleInQuads) {
  const FrameGrid grid = grid_for(kSheet, {4, 3, 1});
  const SurfaceMesh mesh = surface_mesh(kSheet, grid, 3);
  EXPECT_NEAR(check_mesh(kSheet, mesh, 9, 4), 1.2 * 0.8, 1e-12);
  EXPECT_EQ(mesh.cells.size(), 9u * 6u);
}

TEST(SurfaceMesh, RodIsItsSegmentInLines) {
  const FrameGrid grid = grid_for(kRod, {6, 1, 1});
  const SurfaceMesh mesh = surface_mesh(kRod, grid, 2);
  EXPECT_NEAR(check_mesh(kRod, mesh, 3, 2), (kRod.to - kRod.from).norm(), 1e-12);
  EXPECT_EQ(mesh.cells.size(), 10u);
}

}  // namespace
}  // namespace fascia::test
