// Tissue regions given by triangle surfaces: the gap `between` two bodies meshed from files (a
// shell's mid-surface, an FEM mesh's boundary) and `region: {mesh: {file}}`, the inside of a
// closed surface. Volumes against the analytic ones, points where they should lie, errors.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <numeric>
#include <sstream>
#include <string>

#include "fascia/geometry/gap_region.hpp"
#include "fascia/geometry/mesh_region.hpp"
#include "fascia/builders/tissue_builder.hpp"
#include "fascia/scene/scene_loader.hpp"
#include "fascia/builders/build_model.hpp"
#include "mesh/mesh_test_support.hpp"
#include "tissue/tissue_test_support.hpp"

namespace fascia::test {
namespace {

constexpr double kPi = std::numbers::pi;

/// Volume of the intersection of two balls of radii r1, r2 whose centres are c apart
/// (|r1 - r2| < c < r1 + r2).
double lens_volume(double r1, double r2, double c) {
  return kPi * std::pow(r1 + r2 - c, 2) * (c * c + 2 * c * r2 - 3 * r2 * r2 + 2 * c * r1 + 6 * r1 * r2 - 3 * r1 * r1) / (12 * c);
}

/// The gap between two balls of radius R, centres c apart (2R < c < 2R + d): outside both,
/// within d of both surfaces. The two grown balls' lens less the parts of the balls in it.
double ball_gap_volume(double R, double c, double d) { return lens_volume(R + d, R + d, c) - 2.0 * lens_volume(R, R + d, c); }

double total(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0); }

/// A gmsh 2.2 ASCII file of the triangles (type 2).
std::string msh22(const TriangleMesh& m) {
  std::ostringstream s;
  s.precision(17);
  s << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n" << m.node_count() << "\n";
  for (int i = 0; i < m.node_count(); ++i) s << i + 1 << " " << m.nodes[i].x() << " " << m.nodes[i].y() << " " << m.nodes[i].z() << "\n";
  s << "$EndNodes\n$Elements\n" << m.triangle_count() << "\n";
  for (int t = 0; t < m.triangle_count(); ++t) {
    const auto& tri = m.triangles[static_cast<size_t>(t)];
    s << t + 1 << " 2 2 1 1 " << tri[0] + 1 << " " << tri[1] + 1 << " " << tri[2] + 1 << "\n";
  }
  s << "$EndElements\n";
  return s.str();
}

/// A Wavefront OBJ file of the triangles.
std::string obj(const TriangleMesh& m) {
  std::ostringstream s;
  s.precision(17);
  for (const Vec3& x : m.nodes) s << "v " << x.x() << " " << x.y() << " " << x.z() << "\n";
  for (const auto& t : m.triangles) s << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
  return s.str();
}

/// The sphere with its triangles above z = cut removed: an open surface.
TriangleMesh cut_open(TriangleMesh m, double cut) {
  std::vector<std::array<int, 3>> kept;
  for (const auto& t : m.triangles)
    if (m.nodes[t[0]].z() < cut || m.nodes[t[1]].z() < cut || m.nodes[t[2]].z() < cut) kept.push_back(t);
  m.triangles = kept;
  drop_unused_nodes(m);
  return m;
}

TEST(MeshRegions, BoundedDistanceIsTheDistanceWithinItsLimit) {
  const SurfaceQuery query(icosphere(3, 1.0));
  for (int i = -12; i <= 12; ++i)
    for (double limit : {0.05, 0.3, 1.0}) {
      const Vec3 p(0.13 * i, 0.07 * i - 0.2, 0.3);
      const double exact = query.distance(p), bounded = query.distance_within(p, limit);
      if (exact <= limit)
        EXPECT_EQ(bounded, exact) << i << " " << limit;
      else
        EXPECT_GT(bounded, limit) << i << " " << limit;
    }
}

TEST(MeshRegions, GapBetweenTwoMeshedSpheresHasTheAnalyticVolume) {
  // Balls of radius 1, centres 2.2 apart, d = 0.6. Icospheres of level 3 (1280 triangles): their
  // faces lie up to 1 - inscribed ~ 5e-3 inside the sphere, which moves the gap's faces by that
  // much (about 1 % of the volume); with the lattice measure (r2 / 4), 2 % covers both.
  const double R = 1.0, c = 2.2, d = 0.6;
  const TriangleMesh a = icosphere(3, R, Vec3::Zero()), b = icosphere(3, R, Vec3(c, 0, 0));
  TissueDefinition def = tissue_of(BoxShape{Vec3::Zero(), Vec3::Ones()}, 0.4);
  def.point_radius = 0.15;
  def.domain = gap_domain(GapBody(a), GapBody(b), d);
  EXPECT_FALSE(def.domain.measure.has_value());
  const TissueLayout layout = layout_tissue(Model{}, def);
  const double expected = ball_gap_volume(R, c, d);
  std::printf("[ mesh gap ] %zu points, volume %.5f m^3, analytic %.5f m^3\n", layout.points.size(), total(layout.volumes), expected);
  EXPECT_NEAR(total(layout.volumes), expected, 0.02 * expected);
  const double sag = 1.0 - inscribed_radius(a, Vec3::Zero());  // the polyhedron's faces inside the sphere
  for (const std::vector<Vec3>* set : {&layout.points, &layout.frames})
    for (const Vec3& p : *set) {
      const double ra = p.norm(), rb = (p - Vec3(c, 0, 0)).norm();
      EXPECT_GE(ra, R - sag - 1e-9);
      EXPECT_GE(rb, R - sag - 1e-9);
      EXPECT_LE(ra, R + d + 1e-9);
      EXPECT_LE(rb, R + d + 1e-9);
    }
  // Inside one sphere, or too far from one, is out; the middle of the gap is in.
  EXPECT_TRUE(def.domain.contains(Vec3(1.1, 0, 0)));
  EXPECT_FALSE(def.domain.contains(Vec3(0.5, 0, 0)));
  EXPECT_FALSE(def.domain.contains(Vec3(1.1, 1.5, 0)));
}

TEST(MeshRegions, AnOpenSurfaceHasNoInsideOnlyTheDistance) {
  // A sphere cut open above z = 0.5 has no inside: a point 0.5 below its centre is 0.5 from the
  // surface either way, but counts as in the gap only for the open one.
  const TriangleMesh open = cut_open(icosphere(3, 1.0), 0.5), closed = icosphere(3, 1.0);
  const GapBody open_body(open), closed_body(closed);
  EXPECT_FALSE(open_body.has_inside());
  EXPECT_TRUE(closed_body.has_inside());
  const Vec3 p(0, 0, -0.5);
  EXPECT_NEAR(open_body.signed_distance(p), closed_body.signed_distance(p) * -1.0, 1e-2);
  EXPECT_TRUE(open_body.in_shell(p, 0.6, 1e-9));
  EXPECT_FALSE(closed_body.in_shell(p, 0.6, 1e-9));
  // The gap between the open sphere and a box under it includes points inside the sphere.
  const SamplingDomain d = gap_domain(GapBody(open), GapBody(Primitive(BoxShape{Vec3(-1, -1, -2.0), Vec3(1, 1, -1.2)})), 0.6);
  EXPECT_TRUE(d.contains(Vec3(0, 0, -0.7)));   // inside the sphere, 0.3 from it and 0.5 from the box
  EXPECT_TRUE(d.contains(Vec3(0, 0, -1.1)));   // outside, between them
  EXPECT_FALSE(d.contains(Vec3(0, 0, -0.3)));  // 0.9 from the box
}

TEST(MeshRegions, ClosedSurfaceRegionFillsTheEnclosedVolume) {
  const auto dir = temp_dir("mesh_region");
  const TriangleMesh sphere = icosphere(3, 0.3, Vec3(0.1, 0.2, 0.3));
  write_file(dir, "sphere.obj", obj(sphere));
  const std::string yaml =
      "bodies:\n"
      "  - name: t\n"
      "    model: tissue\n"
      "    region: {mesh: {file: sphere.obj, unit: m}}\n"
      "    frames: {poisson_radius: 0.1, seed: 3}\n"
      "    integration: {poisson_radius: 0.04}\n"
      "    material: {young: 6000, poisson: 0.3}\n"
      "    density: 1000\n";
  const Model model = build_model(load_scene_from_string(yaml, (dir / "scene.yaml").string()));
  const Body& t = model.bodies[0];
  const double v = total(t.points.volume), expected = enclosed_volume(sphere);
  std::printf("[ mesh region ] %d frames, %d points, volume %.6f m^3, enclosed %.6f m^3\n", t.frame_count, t.points.size(), v, expected);
  EXPECT_NEAR(v, expected, 0.02 * expected);
  EXPECT_GT(t.frame_count, 10);
  EXPECT_GT(t.points.size(), 8 * t.frame_count);
  const SurfaceQuery query(sphere);
  for (const Vec3& p : t.points.rest_position) EXPECT_TRUE(query.is_inside(p) || query.distance(p) < 1e-9);
  for (int f = t.first_frame; f < t.first_frame + t.frame_count; ++f) EXPECT_LE((model.rest_position[f] - Vec3(0.1, 0.2, 0.3)).norm(), 0.3 + 1e-9);
}

std::string region_error(const std::string& file_line, const std::filesystem::path& dir) {
  const std::string yaml =
      "bodies:\n"
      "  - name: t\n"
      "    model: tissue\n"
      "    region: {mesh: {" + file_line + "}}\n"
      "    frames: {poisson_radius: 0.1}\n"
      "    material: {young: 6000, poisson: 0.3}\n"
      "    density: 1000\n";
  try {
    build_model(load_scene_from_string(yaml, (dir / "scene.yaml").string()));
  } catch (const SceneError& e) {
    return e.what();
  }
  return "no error";
}

TEST(MeshRegions, MeshRegionErrorsNameFileLineAndKey) {
  const auto dir = temp_dir("mesh_region_errors");
  write_file(dir, "open.obj", obj(cut_open(icosphere(2, 0.3), 0.1)));
  const std::string missing = region_error("file: none.stl", dir);
  EXPECT_NE(missing.find("scene.yaml:4: bodies[0].region.mesh.file: "), std::string::npos) << missing;
  EXPECT_NE(missing.find("none.stl"), std::string::npos) << missing;
  const std::string open = region_error("file: open.obj", dir);
  EXPECT_NE(open.find("scene.yaml:4: bodies[0].region.mesh.file: "), std::string::npos) << open;
  EXPECT_NE(open.find("a region needs a closed surface"), std::string::npos) << open;
  const std::string no_file = region_error("unit: mm", dir);
  EXPECT_NE(no_file.find("bodies[0].region.mesh"), std::string::npos) << no_file;
  EXPECT_NE(region_error("file: open.obj, grid: [1, 1, 1]", dir).find("bodies[0].region.mesh"), std::string::npos);
}

TEST(MeshRegions, BetweenTwoShellsMeshedFromFiles) {
  // Two closed shell spheres (radius 40 mm, 100 mm apart) from .msh files, tissue within 30 mm
  // of both: it shares the nodes of both shells that face each other, and no point is inside
  // either sphere.
  const auto dir = temp_dir("mesh_between");
  write_file(dir, "a.msh", msh22(icosphere(2, 40.0, Vec3(0, 0, 0))));
  write_file(dir, "b.msh", msh22(icosphere(2, 40.0, Vec3(0, 0, -100))));
  std::string shells;
  for (const char* name : {"a", "b"})
    shells += std::string("  - {name: ") + name + ", model: shell, thickness: 0.003, mesh: {file: " + name +
              ".msh, unit: mm}, material: {young: 3.0e4, poisson: 0.45}, density: 1000}\n";
  const std::string yaml = "bodies:\n" + shells +
                           "  - name: t\n"
                           "    model: tissue\n"
                           "    region: {between: {bodies: [a, b], distance: 0.03}}\n"
                           "    frames: {poisson_radius: 0.012}\n"
                           "    integration: {poisson_radius: 0.005}\n"
                           "    material: {young: 3000, poisson: 0.3}\n"
                           "    density: 1000\n";
  // The default coupling (penalty) ties the tissue to the caps of both spheres that face the gap.
  const Model tied = build_model(load_scene_from_string(yaml, (dir / "scene.yaml").string()));
  ASSERT_EQ(tied.interfaces.size(), 1u);
  double tied_area[2] = {0.0, 0.0};
  for (int q = 0; q < tied.interfaces[0].size(); ++q)
    tied_area[tied.interfaces[0].organ[static_cast<size_t>(q)]] += tied.interfaces[0].area[static_cast<size_t>(q)];
  std::printf("[ shells gap ] tied areas %.3e + %.3e m^2\n", tied_area[0], tied_area[1]);
  EXPECT_GT(tied_area[0], 1e-4);  // a cap of a few cm^2 on each sphere (radius 40 mm)
  EXPECT_GT(tied_area[1], 1e-4);
  EXPECT_LT(tied_area[0], 0.5 * 4.0 * M_PI * 0.04 * 0.04);
  const Model model = build_model(load_scene_from_string(yaml + "    coupling: shared_frames\n", (dir / "scene.yaml").string()));
  const Body& t = model.bodies[2];
  int shared[2] = {0, 0};
  std::vector<char> used(static_cast<size_t>(model.frame_count()), 0);
  for (int f : t.points.frame) used[static_cast<size_t>(f)] = 1;
  for (int f = 0; f < t.first_frame; ++f)
    if (used[static_cast<size_t>(f)]) ++shared[model.frame_body[static_cast<size_t>(f)]];
  std::printf("[ shells gap ] %d own frames, shared %d + %d nodes, %d points\n", t.frame_count, shared[0], shared[1], t.points.size());
  EXPECT_GT(shared[0], 3);
  EXPECT_GT(shared[1], 3);
  for (const Vec3& p : t.points.rest_position) {
    EXPECT_GE(p.norm(), 0.040 * 0.98);  // level-2 icosphere faces lie within 2 % of the sphere
    EXPECT_GE((p - Vec3(0, 0, -0.1)).norm(), 0.040 * 0.98);
    EXPECT_LE(p.norm(), 0.070 + 1e-9);
    EXPECT_LE((p - Vec3(0, 0, -0.1)).norm(), 0.070 + 1e-9);
  }
}

TEST(MeshRegions, BetweenAnFemMeshFromAFileUsesItsBoundary) {
  // A unit cube meshed by 6 tetrahedra in a .msh file, a frame block 0.5 above it: the gap is
  // the same as with the cube's primitive (an FEM grid body): the slab and its rims.
  const auto dir = temp_dir("mesh_between_fem");
  std::ostringstream s;
  s << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n8\n";
  const double x[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  for (int i = 0; i < 8; ++i) s << i + 1 << " " << x[i][0] << " " << x[i][1] << " " << x[i][2] << "\n";
  const int tets[6][4] = {{1, 2, 3, 7}, {1, 3, 4, 7}, {1, 4, 8, 7}, {1, 8, 5, 7}, {1, 5, 6, 7}, {1, 6, 2, 7}};
  s << "$EndNodes\n$Elements\n6\n";
  for (int e = 0; e < 6; ++e) s << e + 1 << " 4 2 1 1 " << tets[e][0] << " " << tets[e][1] << " " << tets[e][2] << " " << tets[e][3] << "\n";
  s << "$EndElements\n";
  write_file(dir, "cube.msh", s.str());
  const auto yaml = [](const std::string& lower) {
    return "bodies:\n" + lower +
           "  - {name: upper, geometry: {box: {min: [0, 0, 1.5], max: [1, 1, 2]}}, frames: {grid: [2, 2, 2]},\n"
           "     material: {young: 1.0e6, poisson: 0.3}, density: 1000}\n"
           "  - {name: t, model: tissue, region: {between: {bodies: [lower, upper], distance: 0.5}},\n"
           "     frames: {poisson_radius: 0.25}, integration: {poisson_radius: 0.1}, material: {young: 1.0e4, poisson: 0.3}, density: 100}\n";
  };
  const Model from_file = build_model(load_scene_from_string(
      yaml("  - {name: lower, model: fem_tet, mesh: {file: cube.msh}, material: {young: 1.0e6, poisson: 0.3}, density: 1000}\n"),
      (dir / "scene.yaml").string()));
  const Model from_grid = build_model(load_scene_from_string(
      yaml("  - {name: lower, model: fem_tet, geometry: {box: {min: [0, 0, 0], max: [1, 1, 1]}}, mesh: {grid: [1, 1, 1]},\n"
           "     material: {young: 1.0e6, poisson: 0.3}, density: 1000}\n"),
      (dir / "scene.yaml").string()));
  const double v_file = total(from_file.bodies[2].points.volume), v_grid = total(from_grid.bodies[2].points.volume);
  std::printf("[ fem gap ] volume from the file's boundary %.6f m^3, from the primitive %.6f m^3\n", v_file, v_grid);
  EXPECT_NEAR(v_file, v_grid, 1e-3 * v_grid);
  EXPECT_GT(v_file, 0.5);  // the slab 0.5 m^3 and its rims
  for (const Vec3& p : from_file.bodies[2].points.rest_position) EXPECT_GE(signed_distance(BoxShape{Vec3::Zero(), Vec3::Ones()}, p), -1e-9);
}

}  // namespace
}  // namespace fascia::test
