/// @file
/// TriangleMesh: validation, node clean-up, area and enclosed volume, closedness and
/// orientation, and the point queries (inside, distance) against analytic values on a cube and
/// a sphere.

#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "mesh/mesh_test_support.hpp"

namespace fascia {
namespace {

std::string error_of(const TriangleMesh& m) {
  try {
    validate_triangle_mesh(m);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

TEST(TriangleMesh, ValidationNamesTheTriangle) {
  EXPECT_EQ(error_of(test::cube_surface()), "no error");
  TriangleMesh m = test::cube_surface();
  m.triangles[3][1] = 8;
  EXPECT_EQ(error_of(m), "triangle 3 references node 8 of 8");
  m.triangles[3][1] = -1;
  EXPECT_EQ(error_of(m), "triangle 3 references node -1 of 8");
  m = test::cube_surface();
  m.triangles[5] = {2, 4, 2};
  EXPECT_EQ(error_of(m), "triangle 5 repeats a node (2 4 2)");
  m = test::cube_surface();
  m.nodes.push_back({0.5, 0.5, 0.5});
  m.triangles.push_back({0, 6, 8});  // collinear: on the diagonal
  EXPECT_EQ(error_of(m), "triangle 12 is degenerate (its corners are collinear)");
  m = test::cube_surface();
  m.nodes[7].x() = std::nan("");
  EXPECT_EQ(error_of(m), "node 7 is not finite");
  EXPECT_EQ(error_of(TriangleMesh{}), "the surface has no triangle");
}

TEST(TriangleMesh, CubeAreaVolumeBoxClosed) {
  const TriangleMesh cube = test::cube_surface(2.0);
  EXPECT_NEAR(surface_area(cube), 24.0, 1e-12);
  EXPECT_NEAR(enclosed_volume(cube), 8.0, 1e-12);
  EXPECT_TRUE(is_closed(cube));
  const BoundingBox box = bounding_box(cube);
  EXPECT_EQ(box.min, Vec3(0, 0, 0));
  EXPECT_EQ(box.max, Vec3(2, 2, 2));
  // Inward: negative volume, still closed.
  TriangleMesh inward = cube;
  for (auto& t : inward.triangles) std::swap(t[1], t[2]);
  EXPECT_NEAR(enclosed_volume(inward), -8.0, 1e-12);
  EXPECT_TRUE(is_closed(inward));
  // One flipped triangle: its edges are run twice the same way.
  TriangleMesh mixed = cube;
  std::swap(mixed.triangles[4][1], mixed.triangles[4][2]);
  EXPECT_FALSE(is_closed(mixed));
  // One missing triangle: open.
  TriangleMesh open = cube;
  open.triangles.pop_back();
  EXPECT_FALSE(is_closed(open));
  EXPECT_FALSE(is_closed(TriangleMesh{}));
}

TEST(TriangleMesh, OctahedronAndSphereVolumes) {
  EXPECT_NEAR(enclosed_volume(test::octahedron(1.5)), 4.0 / 3.0 * 1.5 * 1.5 * 1.5, 1e-12);
  EXPECT_NEAR(surface_area(test::octahedron(1.0)), 8.0 * std::sqrt(3.0) / 2.0, 1e-12);
  // An icosphere (nodes on the sphere of radius R) lies between its inscribed sphere and the
  // sphere: its volume and area lie between theirs.
  const double R = 0.7;
  const Vec3 c(0.1, -0.2, 0.3);
  const TriangleMesh s = test::icosphere(3, R, c);
  ASSERT_EQ(s.triangle_count(), 20 * 64);
  EXPECT_TRUE(is_closed(s));
  const double r_in = test::inscribed_radius(s, c);
  EXPECT_GT(r_in, 0.995 * R);
  const double v = enclosed_volume(s);
  EXPECT_GT(v, 4.0 / 3.0 * std::numbers::pi * r_in * r_in * r_in);
  EXPECT_LT(v, 4.0 / 3.0 * std::numbers::pi * R * R * R);
  EXPECT_GT(surface_area(s), 4.0 * std::numbers::pi * r_in * r_in);
  EXPECT_LT(surface_area(s), 4.0 * std::numbers::pi * R * R);
}

TEST(TriangleMesh, DropsUnusedNodes) {
  TriangleMesh m = test::cube_surface();
  m.nodes.insert(m.nodes.begin(), Vec3(9, 9, 9));  // unused node 0
  for (auto& t : m.triangles)
    for (int& n : t) ++n;
  drop_unused_nodes(m);
  const TriangleMesh cube = test::cube_surface();
  EXPECT_EQ(m.nodes, cube.nodes);
  EXPECT_EQ(m.triangles, cube.triangles);
}

/// The cube as a triangle soup: every triangle with its own three nodes (as STL stores it).
TriangleMesh soup(const TriangleMesh& m, double jitter = 0.0) {
  TriangleMesh s;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  for (const auto& t : m.triangles) {
    std::array<int, 3> tri{};
    for (int a = 0; a < 3; ++a) {
      tri[a] = s.node_count();
      s.nodes.push_back(m.nodes[t[a]] + Vec3(u(rng), u(rng), u(rng)));
    }
    s.triangles.push_back(tri);
  }
  return s;
}

TEST(TriangleMesh, MergesDuplicateNodes) {
  const TriangleMesh cube = test::cube_surface();
  TriangleMesh s = soup(cube);
  ASSERT_EQ(s.node_count(), 36);
  EXPECT_FALSE(is_closed(s));
  EXPECT_EQ(merge_duplicate_nodes(s), 28);
  EXPECT_EQ(s.node_count(), 8);
  EXPECT_TRUE(is_closed(s));
  EXPECT_NEAR(enclosed_volume(s), 1.0, 1e-12);
  // Nodes in the order of their first use: 0, 2, 1, 3, 4, 5, 6, 7 of the cube.
  const std::vector<Vec3> expected = {cube.nodes[0], cube.nodes[2], cube.nodes[1], cube.nodes[3],
                                      cube.nodes[4], cube.nodes[5], cube.nodes[6], cube.nodes[7]};
  EXPECT_EQ(s.nodes, expected);

  // Perturbed by up to 1e-9: exact merging joins nothing, a tolerance of 1e-6 joins them.
  TriangleMesh jittered = soup(cube, 1e-9);
  EXPECT_EQ(merge_duplicate_nodes(jittered, 0.0), 0);
  EXPECT_EQ(jittered.node_count(), 36);
  EXPECT_EQ(merge_duplicate_nodes(jittered, 1e-6), 28);
  EXPECT_EQ(jittered.node_count(), 8);
  EXPECT_TRUE(is_closed(jittered));
  EXPECT_NEAR(enclosed_volume(jittered), 1.0, 1e-7);

  // A tolerance larger than an edge collapses triangles, which are removed.
  TriangleMesh small = test::cube_surface(1e-3);
  merge_duplicate_nodes(small, 0.01);
  EXPECT_EQ(small.triangle_count(), 0);
  EXPECT_EQ(small.node_count(), 0);
  EXPECT_THROW(merge_duplicate_nodes(small, -1.0), std::invalid_argument);
}

TEST(TriangleMesh, OrientsOutward) {
  const TriangleMesh cube = test::cube_surface();
  TriangleMesh m = cube;
  for (int t : {0, 3, 4, 7, 11}) std::swap(m.triangles[t][1], m.triangles[t][2]);
  EXPECT_FALSE(is_closed(m));
  orient_outward(m);
  EXPECT_TRUE(is_closed(m));
  EXPECT_NEAR(enclosed_volume(m), 1.0, 1e-12);
  // All inward.
  m = cube;
  for (auto& t : m.triangles) std::swap(t[1], t[2]);
  orient_outward(m);
  EXPECT_EQ(m.triangles, cube.triangles);

  // A hollow cube: [0, 3]^3 with a cavity [1, 2]^3, both shells inward at first.
  TriangleMesh hollow = test::cube_surface(3.0);
  TriangleMesh inner = test::cube_surface(1.0);
  for (const Vec3& x : inner.nodes) hollow.nodes.push_back(x + Vec3::Ones());
  for (auto t : inner.triangles) hollow.triangles.push_back({t[0] + 8, t[2] + 8, t[1] + 8});
  for (int t = 0; t < 12; ++t) std::swap(hollow.triangles[t][1], hollow.triangles[t][2]);
  orient_outward(hollow);
  EXPECT_TRUE(is_closed(hollow));
  EXPECT_NEAR(enclosed_volume(hollow), 26.0, 1e-12);
  const SurfaceQuery q(hollow);
  EXPECT_TRUE(q.is_inside(Vec3(0.5, 0.5, 0.7)));
  EXPECT_FALSE(q.is_inside(Vec3(1.5, 1.4, 1.6)));  // in the cavity
  EXPECT_FALSE(q.is_inside(Vec3(3.5, 1.5, 1.5)));

  TriangleMesh open = cube;
  open.triangles.pop_back();
  try {
    orient_outward(open);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("open or non-manifold"), std::string::npos) << e.what();
  }
}

TEST(SurfaceQuery, CubeInsideAndDistance) {
  const SurfaceQuery q(test::cube_surface());
  EXPECT_TRUE(q.closed());
  // The centre: the rays along x, y and z all pass through the diagonals of the faces, so the
  // winding-number fallback decides.
  EXPECT_TRUE(q.is_inside(Vec3(0.5, 0.5, 0.5)));
  EXPECT_FALSE(q.is_inside(Vec3(1.5, 0.5, 0.5)));
  EXPECT_FALSE(q.is_inside(Vec3(-0.5, 0.5, 0.5)));
  EXPECT_FALSE(q.is_inside(Vec3(0.5, 0.5, 1.0 + 1e-9)));
  EXPECT_TRUE(q.is_inside(Vec3(0.5, 0.5, 1.0 - 1e-9)));
  // On the surface: inside.
  EXPECT_TRUE(q.is_inside(Vec3(1.0, 0.3, 0.6)));
  EXPECT_TRUE(q.is_inside(Vec3(0.0, 0.3, 0.6)));
  // A grid of points (many on the ray-ambiguous diagonals) against the analytic answer.
  for (int i = 0; i <= 12; ++i)
    for (int j = 0; j <= 12; ++j)
      for (int k = 0; k <= 12; ++k) {
        const Vec3 p = Vec3(i, j, k) / 8.0 - Vec3::Constant(0.25);  // -0.25 .. 1.25, step 1/8
        const bool on_surface = (p.array() >= 0.0).all() && (p.array() <= 1.0).all() &&
                                ((p.array() == 0.0).any() || (p.array() == 1.0).any());
        const bool inside = (p.array() > 0.0).all() && (p.array() < 1.0).all();
        EXPECT_EQ(q.is_inside(p), inside || on_surface) << p.transpose();
        // Distance: to the box for outside points, to the nearest face inside.
        const double outside = (p.array() - p.array().min(1.0).max(0.0)).matrix().norm();
        const double in = std::min(p.minCoeff(), 1.0 - p.maxCoeff());
        EXPECT_NEAR(q.distance(p), inside || on_surface ? std::max(in, 0.0) : outside, 1e-15) << p.transpose();
      }
  EXPECT_NEAR(q.distance(Vec3(4, 5, 13)), std::sqrt(9.0 + 16.0 + 144.0), 1e-12);
}

TEST(SurfaceQuery, SphereInsideAndDistanceAgainstTheSphere) {
  const double R = 0.05;
  const Vec3 c(0.01, 0.02, -0.03);
  const TriangleMesh s = test::icosphere(4, R, c);  // 5120 triangles
  const SurfaceQuery q(s);
  ASSERT_TRUE(q.closed());
  const double r_in = test::inscribed_radius(s, c);
  const double gap = R - r_in;  // the surface lies in the shell r_in <= |x - c| <= R
  ASSERT_LT(gap, 0.01 * R);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.3 * R, 1.3 * R);
  int inside = 0, checked = 0;
  for (int n = 0; n < 3000; ++n) {
    const Vec3 p = c + Vec3(u(rng), u(rng), u(rng));
    const double rho = (p - c).norm();
    const double d = q.distance(p);
    // Exactly the brute-force distance, and within the shell's width of the sphere's.
    EXPECT_EQ(d, distance_to_surface(s, p));
    EXPECT_LE(std::abs(d - std::abs(rho - R)), gap * (1 + 1e-9) + 1e-15) << p.transpose();
    if (rho < r_in - 1e-12 || rho > R + 1e-12) {
      ++checked;
      EXPECT_EQ(q.is_inside(p), rho < r_in) << p.transpose();
      EXPECT_NEAR(winding_number(s, p), rho < r_in ? 1.0 : 0.0, 1e-9);
      inside += rho < r_in;
    }
  }
  // About 4/3 pi / 2.6^3 = 24 % of the box is inside the sphere.
  EXPECT_GT(checked, 2900);
  EXPECT_NEAR(static_cast<double>(inside) / checked, 4.0 / 3.0 * std::numbers::pi / (2.6 * 2.6 * 2.6), 0.03);
  // Points on the axes through the centre (rays along the grid) and far away.
  EXPECT_TRUE(q.is_inside(c));
  EXPECT_NEAR(q.distance(c), r_in, gap);
  for (int a = 0; a < 3; ++a) {
    const Vec3 far = c + 40.0 * R * Vec3::Unit(a);
    EXPECT_FALSE(q.is_inside(far));
    EXPECT_EQ(q.distance(far), distance_to_surface(s, far));
    EXPECT_NEAR(q.distance(far), 39.0 * R, 1e-12);
  }
}

TEST(SurfaceQuery, OpenSurfacesHaveDistancesButNoInside) {
  TriangleMesh open = test::cube_surface();
  open.triangles.resize(2);  // the bottom square z = 0
  const SurfaceQuery q(open);
  EXPECT_FALSE(q.closed());
  EXPECT_NEAR(q.distance(Vec3(0.5, 0.25, 0.75)), 0.75, 1e-15);
  EXPECT_NEAR(q.distance(Vec3(2.0, 0.5, -1.0)), std::sqrt(2.0), 1e-15);
  EXPECT_THROW((void)q.is_inside(Vec3(0.5, 0.5, 0.5)), std::logic_error);
  TriangleMesh bad = test::cube_surface();
  bad.triangles[0][0] = 99;
  EXPECT_THROW(SurfaceQuery{bad}, std::invalid_argument);
}

}  // namespace
}  // namespace fascia
