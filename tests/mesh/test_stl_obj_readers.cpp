/// @file
/// Fascia's own STL and OBJ readers, on what exporters write: binary STL whose header starts
/// with "solid", ASCII STL in upper case with several solids and CRLF line ends, OBJ with every
/// corner syntax, relative indices, continued lines, w coordinates and concave polygons (an
/// L-shaped prism: exact area and volume). Every malformed case names the file and the line
/// (ASCII) or the facet (binary).

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>

#include "fascia/mesh/mesh_file.hpp"
#include "mesh/mesh_test_support.hpp"

namespace fascia {
namespace {

std::string error_of(const std::function<void()>& read) { return test::mesh_error_of(read); }

void append_u32(std::string& out, std::uint32_t v) {
  for (int b = 0; b < 4; ++b) out.push_back(static_cast<char>((v >> (8 * b)) & 0xff));
}

/// A binary STL of the mesh's triangles, little-endian whatever the machine, with `header`.
std::string binary_stl(const TriangleMesh& m, const std::string& header) {
  std::string out = header;
  out.resize(80, ' ');
  append_u32(out, static_cast<std::uint32_t>(m.triangles.size()));
  for (const auto& t : m.triangles) {
    for (int d = 0; d < 3; ++d) append_u32(out, std::bit_cast<std::uint32_t>(0.0f));  // normal: not used
    for (int a = 0; a < 3; ++a)
      for (int d = 0; d < 3; ++d) append_u32(out, std::bit_cast<std::uint32_t>(static_cast<float>(m.nodes[t[a]][d])));
    out.append(2, '\0');
  }
  return out;
}

/// An ASCII STL in upper case, CRLF, with the triangles split over two solids.
std::string ascii_stl_two_solids(const TriangleMesh& m) {
  std::string out = "SOLID part one (mm)\r\n";
  for (std::size_t f = 0; f < m.triangles.size(); ++f) {
    if (f == m.triangles.size() / 2) out += "ENDSOLID part one (mm)\r\nsolid second\r\n";
    out += "  FACET NORMAL nan nan nan\r\n    OUTER LOOP\r\n";
    for (int n : m.triangles[f]) {
      const Vec3& x = m.nodes[n];
      out += "      VERTEX " + std::to_string(x.x()) + " " + std::to_string(x.y()) + " " + std::to_string(x.z()) + "\r\n";
    }
    out += "    ENDLOOP\r\n  ENDFACET\r\n";
  }
  return out + "endsolid second\r\n";
}

TEST(StlReader, BinaryWithASolidHeaderAndAsciiWithTwoUpperCaseSolidsReadTheCube) {
  const TriangleMesh cube = test::cube_surface(10.0);
  for (const std::string& bytes : {binary_stl(cube, "solid exported by a CAD program"), ascii_stl_two_solids(cube)}) {
    const TriangleMesh m = parse_stl_surface(bytes, "cube.stl", 1e-3);
    EXPECT_EQ(m.node_count(), 8);
    EXPECT_EQ(m.triangle_count(), 12);
    EXPECT_TRUE(is_closed(m));
    EXPECT_NEAR(enclosed_volume(m), 1e-6, 1e-18);
    EXPECT_NEAR(surface_area(m), 6e-4, 1e-16);
  }
}

TEST(StlObj, AUtf8ByteOrderMarkIsSkipped) {
  const std::string bom = "\xEF\xBB\xBF";
  const TriangleMesh stl = parse_stl_surface(bom + ascii_stl_two_solids(test::cube_surface()), "bom.stl");
  EXPECT_NEAR(enclosed_volume(stl), 1.0, 1e-12);
  // The first vertex is not lost: the face refers to vertices 1 to 3.
  const TriangleMesh obj = parse_obj_surface(bom + "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "bom.obj");
  EXPECT_EQ(obj.nodes, (std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}));
}

TEST(StlReader, MalformedFilesNameTheLineOrTheFacet) {
  const std::string head = "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n";
  const std::string facet_end = "endloop\nendfacet\n";
  EXPECT_EQ(error_of([&] { parse_stl_surface(head + "vertex 1 1 0\n" + facet_end + "endsolid\n", "q.stl"); }),
            "q.stl:7: facet 0 has more than 3 corners (an STL facet is a triangle)");
  EXPECT_EQ(error_of([&] { parse_stl_surface("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 x 0\n", "n.stl"); }),
            "n.stl:4: coordinate 1 of a vertex in facet 0 must be a finite number, got 'x'");
  EXPECT_EQ(error_of([&] { parse_stl_surface(head + facet_end, "open.stl"); }),
            "open.stl:8: unexpected end of file, expected 'facet' or 'endsolid'");
  EXPECT_EQ(error_of([&] { parse_stl_surface(head + facet_end + "endsolid x\njunk\n", "tail.stl"); }),
            "tail.stl:10: expected 'solid' after endsolid (or the end of the file), got 'junk'");
  EXPECT_EQ(error_of([&] { parse_stl_surface("solid x\nfacet normal 0 0 1\nouter lop\n", "kw.stl"); }),
            "kw.stl:3: expected 'loop' in facet 0, got 'lop'");
  const std::string far = "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 10 0 0\nvertex 0 1 0\n";
  EXPECT_EQ(error_of([&] { parse_stl_surface(far + facet_end + "endsolid\n", "big.stl", 1e308); }),
            "big.stl:5: a vertex in facet 0 is not finite after scaling to metres");
  TriangleMesh bad = test::cube_surface();
  bad.nodes[bad.triangles[1][1]].y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(error_of([&] { parse_stl_surface(binary_stl(bad, "binary"), "nan.stl"); }),
            "nan.stl: corner 1 of facet 1 is not finite");
  EXPECT_EQ(error_of([&] { parse_stl_surface("solid x\nendsolid x\n", "none.stl"); }), "none.stl: has no triangles");
}

/// The prism of height 1 over the L-shaped hexagon (0,0) (2,0) (2,1) (1,1) (1,2) (0,2): area 3,
/// perimeter 8, so volume 3 and surface 2 * 3 + 8 = 14. The caps are concave hexagons written
/// from the corner (2,0), whose fan would cover the L's notch; the file uses every corner
/// syntax, relative indices, a w coordinate, a continued line, comments and CRLF.
const std::string kLPrismObj =
    "# L-shaped prism\r\nmtllib prism.mtl\r\no prism\r\n"
    "v 2 0 0\r\nv 2 1 0\r\nv 1 1 0\r\nv 1 2 0\r\nv 0 2 0\r\nv 0 0 0\r\n"
    "v 4 0 2 2  # w = 2: the point (2, 0, 1)\r\nv 2 1 1\r\nv 1 1 1 0.5 0.5 0.5\r\nv 1 2 1\r\nv 0 2 1\r\nv 0 0 1\r\n"
    "vt 0 0\r\nvn 0 0 1\r\ng caps\r\nusemtl skin\r\ns 1\r\n"
    "f 1/1 6/1 5/1 4/1 3/1 2/1\r\n"
    "f 7//1 8//1 9//1 \\\r\n  10//1 11//1 12//1\r\n"
    "g sides\r\nf 1 2 8 7\r\nf 2/1/1 3/1/1 9/1/1 8/1/1\r\nf 3 4 10 9\r\nf 4 5 11 10\r\nf 5 6 12 11\r\n"
    "f -7 -12 -6 -1\r\nl 1 7\r\np 3\r\n";

TEST(ObjReader, ConcavePolygonsEveryCornerSyntaxAndContinuedLinesGiveTheExactPrism) {
  const std::filesystem::path dir = test::temp_dir("obj_prism");
  const TriangleMesh m = read_surface_mesh(test::write_file(dir, "prism.OBJ", kLPrismObj), 0.01);
  EXPECT_EQ(m.node_count(), 12);
  EXPECT_EQ(m.triangle_count(), 2 * 4 + 6 * 2);
  EXPECT_TRUE(is_closed(m));
  EXPECT_NEAR(enclosed_volume(m), 3e-6, 1e-18);
  EXPECT_NEAR(surface_area(m), 14e-4, 1e-16);  // a fan over the notch would add its area twice
  for (const auto& t : m.triangles) {          // no cap triangle covers the notch (1, 2) x (1, 2)
    const Vec3 c = (m.nodes[t[0]] + m.nodes[t[1]] + m.nodes[t[2]]) / 3.0;
    EXPECT_FALSE(c.x() > 0.01 && c.y() > 0.01) << c.transpose();
  }
  const SurfaceQuery query(m);
  EXPECT_FALSE(query.is_inside(Vec3(0.015, 0.015, 0.005)));
  EXPECT_TRUE(query.is_inside(Vec3(0.005, 0.015, 0.005)));
}

TEST(ObjReader, MalformedFilesNameTheLine) {
  const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {tri + "f 0 1 2\n", "o.obj:4: vertex index 0 in a face: OBJ indices start at 1"},
      {tri + "f -1 -2 -4\n", "o.obj:4: relative vertex index -4 in a face, but only 3 vertices are defined before it"},
      {tri + "f 1 2\n", "o.obj:4: a face needs at least 3 corners, this one has 2"},
      {tri + "f 1 2 3/x\n", "o.obj:4: a face corner is v, v/vt, v//vn or v/vt/vn, got '3/x'"},
      {tri + "f 1 2 a\n", "o.obj:4: a face corner must start with a vertex index, got 'a'"},
      {"v 0 0 0\nv 1 0 0 1 1\n", "o.obj:2: a vertex has 3 coordinates (and an optional w, or an r g b colour), this one has 5 numbers"},
      {"v 0 0 0\nv 1 0 0 0\n", "o.obj:2: the vertex's weight w is 0 (a point at infinity)"},
      {"v 0 0 inf\n", "o.obj:1: number 3 of the vertex must be a finite number, got 'inf'"},
      {tri + "\n\nf 1 2 3 4\n", "o.obj:6: a face refers to vertex 4, but the file defines 3"},
      {tri + "surf 0 1 0 1 1 2 3\n", "o.obj:4: free-form surfaces (surf) are not supported: export the surface as polygons"},
      {tri + "# f 1 2 3\n", "o.obj: has no triangles (no face with 3 or more corners)"},
      {"", "o.obj: the file is empty"},
      {tri + "V 1 1 0\nf 1 2 3\n", "o.obj:4: unknown OBJ statement 'V' (the keywords are lower case: v, f, vt, vn, g, o, ...)"},
  };
  for (const auto& c : cases) EXPECT_EQ(error_of([&] { parse_obj_surface(c.first, "o.obj"); }), c.second) << c.first;
}

/// The same L-shaped prism as a legacy VTK POLYDATA: VTK polygons are split by the same code.
TEST(VtkPolygons, ConcavePolygonsAreSplitInsideThePolygon) {
  const std::string vtk =
      "# vtk DataFile Version 4.2\nL prism\nASCII\nDATASET POLYDATA\nPOINTS 12 double\n"
      "2 0 0 2 1 0 1 1 0 1 2 0 0 2 0 0 0 0 2 0 1 2 1 1 1 1 1 1 2 1 0 2 1 0 0 1\n"
      "POLYGONS 8 44\n6 0 5 4 3 2 1\n6 6 7 8 9 10 11\n4 0 1 7 6\n4 1 2 8 7\n4 2 3 9 8\n4 3 4 10 9\n4 4 5 11 10\n"
      "4 5 0 6 11\n";
  const TriangleMesh m = parse_vtk_legacy_surface(vtk, "prism.vtk");
  EXPECT_TRUE(is_closed(m));
  EXPECT_NEAR(enclosed_volume(m), 3.0, 1e-12);
  EXPECT_NEAR(surface_area(m), 14.0, 1e-12);
}

}  // namespace
}  // namespace fascia
