/// @file
/// The mesh file readers behind read_surface_mesh / read_volume_mesh: small files written here
/// (STL ASCII and binary, OBJ with quads, gmsh triangles, VTK legacy 4.2 and 5.1, VTU ASCII and
/// base64) read back to exact nodes and connectivity, in their unit; every malformed case is a
/// MeshFileError that names the file (and the line where the parser knows it), and nothing is
/// printed.

#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <cstring>
#include <functional>

#include "fascia/mesh/gmsh_reader.hpp"
#include "fascia/mesh/mesh_file.hpp"
#include "fascia/shell/shell_mesh.hpp"
#include "mesh/mesh_test_support.hpp"

namespace fascia {
namespace {

namespace fs = std::filesystem;

std::string error_of(const std::function<void()>& read) { return test::mesh_error_of(read); }

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const std::size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? s : s.replace(at, from.size(), to);
}

/// The mesh with nodes renumbered in the order the triangles first use them (what a reader of a
/// triangle soup such as STL returns), scaled by `s`.
TriangleMesh in_first_use_order(const TriangleMesh& m, double s) {
  TriangleMesh out;
  std::vector<int> index(m.nodes.size(), -1);
  for (const auto& t : m.triangles) {
    std::array<int, 3> tri{};
    for (int a = 0; a < 3; ++a) {
      if (index[t[a]] < 0) {
        index[t[a]] = out.node_count();
        out.nodes.push_back(s * m.nodes[t[a]]);
      }
      tri[a] = index[t[a]];
    }
    out.triangles.push_back(tri);
  }
  return out;
}

std::string ascii_stl(const TriangleMesh& m) {
  std::ostringstream out;
  out << "solid cube\n";
  for (const auto& t : m.triangles) {
    out << "  facet normal 0 0 0\n    outer loop\n";
    for (int n : t) out << "      vertex " << m.nodes[n].x() << " " << m.nodes[n].y() << " " << m.nodes[n].z() << "\n";
    out << "    endloop\n  endfacet\n";
  }
  out << "endsolid cube\n";
  return out.str();
}

std::string binary_stl(const TriangleMesh& m, std::uint32_t declared) {
  std::string out(80, ' ');
  out.replace(0, 12, "binary cube.");
  out.append(reinterpret_cast<const char*>(&declared), 4);
  for (const auto& t : m.triangles) {
    float v[12] = {0, 0, 0};
    for (int a = 0; a < 3; ++a)
      for (int d = 0; d < 3; ++d) v[3 + 3 * a + d] = static_cast<float>(m.nodes[t[a]][d]);
    out.append(reinterpret_cast<const char*>(v), sizeof v);
    out.append(2, '\0');
  }
  return out;
}

void expect_same(const TriangleMesh& a, const TriangleMesh& b) {
  EXPECT_EQ(a.nodes, b.nodes);
  EXPECT_EQ(a.triangles, b.triangles);
}

void expect_same(const VolumeMesh& a, const VolumeMesh& b) {
  EXPECT_EQ(a.kind, b.kind);
  EXPECT_EQ(a.nodes, b.nodes);
  EXPECT_EQ(a.connectivity, b.connectivity);
}

TEST(StlObj, AsciiAndBinaryStlReadBackExactlyInTheirUnit) {
  const fs::path dir = test::temp_dir("stl");
  const TriangleMesh cube = test::cube_surface(10.0);  // mm
  const TriangleMesh expected = in_first_use_order(cube, 1e-3);
  const std::string ascii = test::write_file(dir, "cube.stl", ascii_stl(cube));
  const std::string binary = test::write_file(dir, "cube_bin.STL", binary_stl(cube, 12));
  for (const std::string& path : {ascii, binary}) {
    SCOPED_TRACE(path);
    const TriangleMesh m = read_surface_mesh(path, 1e-3);
    expect_same(m, expected);
    EXPECT_TRUE(is_closed(m));
    EXPECT_NEAR(enclosed_volume(m), 1e-6, 1e-18);
  }
  // Unit 1: coordinates as written.
  expect_same(read_surface_mesh(ascii, 1.0), in_first_use_order(cube, 1.0));
}

TEST(StlObj, ObjQuadsAreTriangulatedAndGroupsJoined) {
  const fs::path dir = test::temp_dir("obj");
  // The unit cube as 6 outward quads in two groups, with a line element (skipped) and normals.
  const std::string obj =
      "# cube\nmtllib none.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
      "vn 0 0 1\ng bottom_top\nf 1 4 3 2\nf 5 6 7 8\ng sides\nf 1//1 2//1 6//1 5//1\nf 4 8 7 3\nf 1 5 8 4\nf 2 3 7 6\n"
      "l 1 7\n";
  const std::string path = test::write_file(dir, "cube.obj", obj);
  const TriangleMesh m = read_surface_mesh(path, 2.0);
  EXPECT_EQ(m.node_count(), 8);
  ASSERT_EQ(m.triangle_count(), 12);
  EXPECT_TRUE(is_closed(m));
  EXPECT_NEAR(enclosed_volume(m), 8.0, 1e-12);
  EXPECT_NEAR(surface_area(m), 24.0, 1e-12);
  // Every node is a corner of the cube [0, 2]^3, and each corner appears once.
  std::vector<Vec3> corners = m.nodes;
  std::sort(corners.begin(), corners.end(), [](const Vec3& a, const Vec3& b) {
    return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
  });
  std::vector<Vec3> expected;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 2; ++k) expected.emplace_back(2.0 * i, 2.0 * j, 2.0 * k);
  EXPECT_EQ(corners, expected);
  // Each triangle lies in one face of the cube (a coordinate constant at 0 or 2).
  for (const auto& t : m.triangles) {
    bool in_face = false;
    for (int d = 0; d < 3; ++d)
      in_face |= m.nodes[t[0]][d] == m.nodes[t[1]][d] && m.nodes[t[1]][d] == m.nodes[t[2]][d];
    EXPECT_TRUE(in_face);
  }
}

TEST(StlObj, MalformedFilesAreErrorsNamingTheFileAndPrintNothing) {
  const fs::path dir = test::temp_dir("stl_bad");
  const TriangleMesh cube = test::cube_surface();
  const std::string truncated = test::write_file(dir, "truncated.stl", binary_stl(cube, 12).substr(0, 84 + 5 * 50));
  const std::string short_header = test::write_file(dir, "short.stl", std::string(40, 'x'));
  const std::string empty = test::write_file(dir, "empty.stl", "");
  const std::string ascii_broken =
      test::write_file(dir, "broken.stl", "solid x\n facet normal 0 0 1\n outer loop\n vertex 0 0 0\n vertex 1 0\n");
  const std::string bad_index = test::write_file(dir, "bad_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99\n");
  const std::string no_faces = test::write_file(dir, "points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\n");
  const std::string degenerate = test::write_file(dir, "flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n");
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  const std::vector<std::pair<std::string, std::string>> cases = {
      {truncated, error_of([&] { read_surface_mesh(truncated); })},
      {short_header, error_of([&] { read_surface_mesh(short_header); })},
      {empty, error_of([&] { read_surface_mesh(empty); })},
      {ascii_broken, error_of([&] { read_surface_mesh(ascii_broken); })},
      {bad_index, error_of([&] { read_surface_mesh(bad_index); })},
      {no_faces, error_of([&] { read_surface_mesh(no_faces); })},
      {degenerate, error_of([&] { read_surface_mesh(degenerate); })},
  };
  const std::string out = testing::internal::GetCapturedStdout();
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(out, "");
  EXPECT_EQ(err, "");
  for (const auto& [path, what] : cases) {
    EXPECT_EQ(what.rfind(path + ":", 0), 0u) << what;
    EXPECT_GT(what.size(), path.size() + 10) << what;
  }
  EXPECT_EQ(cases[2].second, empty + ": the file is empty");
  EXPECT_EQ(cases[5].second, no_faces + ": has no triangles (no face with 3 or more corners)");
  EXPECT_EQ(cases[6].second, degenerate + ": triangle 0 is degenerate (its corners are collinear)");
  EXPECT_EQ(cases[0].second, truncated + ": binary STL declares 12 facets, which take 684 bytes, but the file has 334 (truncated)");
  EXPECT_EQ(cases[1].second, short_header + ": not an ASCII STL (no 'solid') and too short for a binary one (40 bytes, the header alone is 84)");
  EXPECT_EQ(cases[3].second, ascii_broken + ":5: unexpected end of file, expected coordinate 2 of a vertex in facet 0");
  EXPECT_EQ(cases[4].second, bad_index + ":4: a face refers to vertex 99, but the file defines 3");
}

// ---- gmsh triangles ----------------------------------------------------------------------------

/// A tetrahedron with its four faces as outward triangles (lines 14-17) and an unused node 9.
const std::string kMshSurface =
    "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n5\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n9 5 5 5\n$EndNodes\n"
    "$Elements\n5\n1 2 2 1 1 1 3 2\n2 2 2 1 1 1 2 4\n3 2 2 1 1 2 3 4\n4 2 2 1 1 1 4 3\n5 4 2 1 1 1 2 3 4\n$EndElements\n";

TEST(GmshSurface, ReadsTheTriangles) {
  const fs::path dir = test::temp_dir("gmsh_surface");
  const std::string path = test::write_file(dir, "tet.msh", kMshSurface);
  const TriangleMesh m = read_surface_mesh(path, 0.01);
  const std::vector<Vec3> nodes = {{0, 0, 0}, {0.01, 0, 0}, {0, 0.01, 0}, {0, 0, 0.01}};
  EXPECT_EQ(m.nodes, nodes);
  const std::vector<std::array<int, 3>> triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  EXPECT_EQ(m.triangles, triangles);
  EXPECT_TRUE(is_closed(m));
  EXPECT_NEAR(enclosed_volume(m), 1e-6 / 6.0, 1e-20);
  // The same file still reads as a volume.
  EXPECT_EQ(read_volume_mesh(path, ElementKind::Tet4).element_count(), 1);
  EXPECT_EQ(error_of([&] { parse_gmsh_surface(replaced(kMshSurface, "3 2 2 1 1 2 3 4", "3 2 2 1 1 2 3 7"), "bad.msh"); }),
            "bad.msh:16: element references node 7, which $Nodes does not define");
  EXPECT_EQ(error_of([&] { parse_gmsh_surface(replaced(kMshSurface, "3 2 2 1 1 2 3 4", "3 2 2 1 1 2 3"), "bad.msh"); }),
            "bad.msh:16: element of type 2: expected 8 values, got 7");
  EXPECT_EQ(error_of([&] { parse_gmsh_surface(replaced(kMshSurface, "3 2 2 1 1 2 3 4", "3 2 2 1 1 2 3 3"), "bad.msh"); }),
            "bad.msh:16: triangle repeats a node");
  const std::string volume_only = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n"
                                  "$EndNodes\n$Elements\n1\n1 4 2 1 1 1 2 3 4\n$EndElements\n";
  EXPECT_EQ(error_of([&] { parse_gmsh_surface(volume_only, "v.msh"); }), "v.msh: has no 3-node triangles (gmsh element type 2)");
}

// ---- VTK legacy ---------------------------------------------------------------------------------

/// Two tetrahedra sharing a face (mm), a triangle on that face, a vertex cell and an unused
/// point 5. Version 4.2 layout: CELLS on line 13, the cells on 14-17, CELL_TYPES on 18.
const std::string kVtk42 =
    "# vtk DataFile Version 4.2\ntwo tets\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 6 double\n"
    "0 0 0\n10 0 0\n0 10 0\n0 0 10\n10 10 10\n99 99 99\n\n"
    "CELLS 4 16\n4 0 1 2 3\n4 1 2 3 4\n3 1 2 3\n1 5\nCELL_TYPES 4\n10\n10\n5\n1\n"
    "POINT_DATA 6\nSCALARS s float 1\nLOOKUP_TABLE default\n0 1 2 3 4 5\n";

/// The same in the 5.1 layout (OFFSETS and CONNECTIVITY).
const std::string kVtk51 =
    "# vtk DataFile Version 5.1\ntwo tets\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 6 float\n"
    "0 0 0 10 0 0 0 10 0\n0 0 10 10 10 10 99 99 99\n"
    "CELLS 5 12\nOFFSETS vtktypeint64\n0 4 8 11 12\nCONNECTIVITY vtktypeint64\n0 1 2 3 1 2 3 4\n1 2 3 5\n"
    "CELL_TYPES 4\n10 10 5 1\n";

VolumeMesh two_tets(double s) {
  VolumeMesh m;
  m.kind = ElementKind::Tet4;
  m.nodes = {{0, 0, 0}, {10, 0, 0}, {0, 10, 0}, {0, 0, 10}, {10, 10, 10}};
  for (Vec3& x : m.nodes) x *= s;
  m.connectivity = {0, 1, 2, 3, 1, 2, 3, 4};
  return m;
}

TEST(VtkLegacy, ReadsTetsAndTrianglesOfBothLayouts) {
  const fs::path dir = test::temp_dir("vtk");
  for (const std::string& text : {kVtk42, kVtk51}) {
    const std::string path = test::write_file(dir, "two.vtk", text);
    expect_same(read_volume_mesh(path, ElementKind::Tet4, 1e-3), two_tets(1e-3));
    expect_same(read_volume_mesh(path, ElementKind::Tet4, 1.0), two_tets(1.0));
    const TriangleMesh tri = read_surface_mesh(path, 1e-3);
    const std::vector<Vec3> nodes = {{0.01, 0, 0}, {0, 0.01, 0}, {0, 0, 0.01}};
    EXPECT_EQ(tri.nodes, nodes);
    EXPECT_EQ(tri.triangles, (std::vector<std::array<int, 3>>{{0, 1, 2}}));
  }
  // Negatively oriented tetrahedra are flipped, as for gmsh files (after unused nodes are
  // dropped, which numbers the nodes in the order the elements first use them).
  const VolumeMesh flipped = parse_vtk_legacy_volume(replaced(kVtk42, "4 0 1 2 3", "4 0 2 1 3"), "f.vtk", ElementKind::Tet4);
  const VolumeMesh m = two_tets(1.0);
  EXPECT_EQ(flipped.nodes, (std::vector<Vec3>{m.nodes[0], m.nodes[2], m.nodes[1], m.nodes[3], m.nodes[4]}));
  EXPECT_EQ(flipped.connectivity, (std::vector<int>{0, 2, 1, 3, 2, 1, 3, 4}));
}

TEST(VtkLegacy, ReadsHexahedraAndPolydata) {
  const std::string hex =
      "# vtk DataFile Version 3.0\ncube\nascii\nDATASET UNSTRUCTURED_GRID\nPOINTS 8 float\n"
      "0 0 0 1 0 0 1 1 0 0 1 0 0 0 1 1 0 1 1 1 1 0 1 1\nCELLS 1 9\n8 0 1 2 3 4 5 6 7\nCELL_TYPES 1\n12\n";
  const VolumeMesh m = parse_vtk_legacy_volume(hex, "cube.vtk", ElementKind::Hex8, 0.5);
  EXPECT_EQ(m.kind, ElementKind::Hex8);
  EXPECT_EQ(m.connectivity, (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7}));
  EXPECT_EQ(m.nodes[6], Vec3(0.5, 0.5, 0.5));
  EXPECT_NEAR(mesh_volume(m), 0.125, 1e-15);
  EXPECT_EQ(error_of([&] { parse_vtk_legacy_volume(hex, "cube.vtk", ElementKind::Tet4); }),
            "cube.vtk: has no tetrahedra (VTK type 10) (it has hexahedra: use model: fem_hex)");
  EXPECT_EQ(error_of([&] { parse_vtk_legacy_surface(hex, "cube.vtk"); }), "cube.vtk: has no triangles (VTK cell types 5, 7 or 9)");

  // The cube's surface as quads (split into fans 0 k k+1) and a line (skipped).
  const std::string poly =
      "# vtk DataFile Version 4.2\ncube surface\nASCII\nDATASET POLYDATA\nPOINTS 8 float\n"
      "0 0 0 1 0 0 1 1 0 0 1 0 0 0 1 1 0 1 1 1 1 0 1 1\nLINES 1 3\n2 0 6\n"
      "POLYGONS 6 30\n4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 3 7 6 2\n4 0 4 7 3\n4 1 2 6 5\n";
  const TriangleMesh s = parse_vtk_legacy_surface(poly, "cube.vtk", 3.0);
  const std::vector<std::array<int, 3>> fans = {{0, 3, 2}, {0, 2, 1}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                                                {3, 7, 6}, {3, 6, 2}, {0, 4, 7}, {0, 7, 3}, {1, 2, 6}, {1, 6, 5}};
  EXPECT_EQ(s.triangles, fans);
  EXPECT_EQ(s.nodes, test::cube_surface(3.0).nodes);
  EXPECT_TRUE(is_closed(s));
  EXPECT_NEAR(enclosed_volume(s), 27.0, 1e-12);
  EXPECT_EQ(error_of([&] { parse_vtk_legacy_volume(poly, "cube.vtk", ElementKind::Tet4); }),
            "cube.vtk: a POLYDATA dataset holds a surface; a volume mesh is an UNSTRUCTURED_GRID");
}

TEST(VtkLegacy, MalformedFilesNameTheFileAndLine) {
  const auto volume = [](const std::string& text) {
    return error_of([&] { parse_vtk_legacy_volume(text, "bad.vtk", ElementKind::Tet4); });
  };
  EXPECT_EQ(volume(replaced(kVtk42, "CELLS 4 16", "CELLS 4 17")), "bad.vtk:13: CELLS declares 17 integers, but its 4 cells hold 16");
  EXPECT_EQ(volume(replaced(kVtk42, "CELLS 4 16", "CELLS 4 15")),
            "bad.vtk:17: cell 3 has 1 points, more than the 15 integers CELLS declares");
  EXPECT_EQ(volume(replaced(kVtk42, "CELL_TYPES 4", "CELL_TYPES 3")),
            "bad.vtk:18: CELL_TYPES has 3 entries, but CELLS (line 13) has 4 cells");
  EXPECT_EQ(volume(replaced(kVtk42, "POINTS 6", "POINTS 7")), "bad.vtk:13: coordinate 0 of point 6 must be a finite number, got 'CELLS'");
  EXPECT_EQ(volume(replaced(kVtk42, "4 1 2 3 4", "4 1 2 3 9")),
            "bad.vtk:15: cell 1 references point 9, but the file has 6 points (indices start at 0)");
  EXPECT_EQ(volume(replaced(kVtk42, "10\n10\n5", "10\n13\n5")),
            "bad.vtk:20: cell 1 has VTK type 13, which is not supported (only 4-node tetrahedra, type 10, and 8-node hexahedra, type 12)");
  EXPECT_EQ(volume(replaced(kVtk42, "10\n10\n5", "10\n12\n5")), "bad.vtk:20: cell 1 of type 12 has 4 points, expected 8");
  EXPECT_EQ(volume(replaced(kVtk42, "4 0 1 2 3", "4 0 1 2 x")), "bad.vtk:14: point 3 of cell 0 must be an integer, got 'x'");
  EXPECT_EQ(volume(replaced(kVtk42, "ASCII", "BINARY")), "bad.vtk:3: binary legacy VTK files are not supported: save the file as ASCII");
  EXPECT_EQ(volume(replaced(kVtk42, "UNSTRUCTURED_GRID", "STRUCTURED_POINTS")),
            "bad.vtk:4: DATASET STRUCTURED_POINTS is not supported (Fascia reads UNSTRUCTURED_GRID and POLYDATA)");
  EXPECT_EQ(volume("solid x\n"), "bad.vtk:1: not a legacy VTK file (the first line must be '# vtk DataFile Version x.y')");
  // A header announcing more than the rest of the file holds fails at once, at the header.
  EXPECT_EQ(volume(kVtk42.substr(0, kVtk42.find("4 1 2 3 4"))),
            "bad.vtk:13: the CELLS size is 16, but the rest of the file (11 bytes) cannot hold them");
  EXPECT_EQ(volume(replaced(kVtk51, "0 4 8 11 12", "0 4 3 11 12")),
            "bad.vtk:10: offset 2 is 3, offsets must increase up to the size 12");
  EXPECT_EQ(volume(replaced(kVtk51, "0 4 8 11 12", "0 4 8 11 13")), "bad.vtk:10: offset 4 is 13, offsets must increase up to the size 12");
  EXPECT_EQ(volume(replaced(kVtk51, "CONNECTIVITY", "CONNECT")), "bad.vtk:11: expected CONNECTIVITY, got 'CONNECT'");
  EXPECT_EQ(volume(replaced(kVtk42, "CELL_TYPES 4\n10\n10\n5\n1\n", "")), "bad.vtk: no CELL_TYPES section");
  // A second CELL_TYPES section once appended its types to the first (read past the offsets, found by fuzz_vtk).
  EXPECT_EQ(volume(kVtk51 + "CELL_TYPES 4\n10 10 5 1\n"), "bad.vtk:16: CELL_TYPES given twice");
  EXPECT_EQ(volume(kVtk51 + "CELLS 1 5\n4 0 1 2 3\n"), "bad.vtk:16: CELLS given twice");
}

// ---- VTU ----------------------------------------------------------------------------------------

std::string base64(const std::string& bytes) {
  static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    std::uint32_t v = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    if (i + 2 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 2]);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? kAlphabet[(v >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kAlphabet[v & 63] : '=';
  }
  return out;
}

template <typename T>
std::string raw_bytes(const std::vector<T>& values) {
  return std::string(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
}

/// A binary DataArray's text: the byte count (UInt32 or UInt64) and the values, encoded
/// together or (`separate`) as two padded base64 blocks.
template <typename T>
std::string binary_data(const std::vector<T>& values, bool header64, bool separate) {
  const std::string data = raw_bytes(values);
  std::string header;
  if (header64) header = raw_bytes(std::vector<std::uint64_t>{data.size()});
  else header = raw_bytes(std::vector<std::uint32_t>{static_cast<std::uint32_t>(data.size())});
  return separate ? base64(header) + base64(data) : base64(header + data);
}

/// The two tetrahedra of kVtk42 in a .vtu: lines 5 (Points DataArray), 10 (connectivity
/// DataArray), 11 and 12 (its two lines of values).
const std::string kVtuAscii = R"(<?xml version="1.0"?>
<VTKFile type="UnstructuredGrid" version="1.0" byte_order="LittleEndian" header_type="UInt32">
  <UnstructuredGrid>
    <Piece NumberOfPoints="6" NumberOfCells="4">
      <Points><DataArray type="Float64" NumberOfComponents="3" format="ascii">
        0 0 0 10 0 0 0 10 0 0 0 10 10 10 10 99 99 99
      </DataArray></Points>
      <PointData><DataArray type="Float32" Name="s" format="ascii">0 1 2 3 4 5</DataArray></PointData>
      <Cells>
        <DataArray type="Int64" Name="connectivity" format="ascii">
          0 1 2 3 1 2 3 4
          1 2 3 5
        </DataArray>
        <DataArray type="Int64" Name="offsets" format="ascii">4 8 11 12</DataArray>
        <DataArray type="UInt8" Name="types" format="ascii">10 10 5 1</DataArray>
      </Cells>
    </Piece>
  </UnstructuredGrid>
</VTKFile>
)";

std::string vtu_binary(bool header64, bool separate, bool float32) {
  const std::vector<double> xyz = {0, 0, 0, 10, 0, 0, 0, 10, 0, 0, 0, 10, 10, 10, 10, 99, 99, 99};
  const std::vector<float> xyz32(xyz.begin(), xyz.end());
  const std::string points = float32 ? binary_data(xyz32, header64, separate) : binary_data(xyz, header64, separate);
  return std::string("<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\"") +
         (header64 ? " header_type=\"UInt64\"" : "") +
         ">\n<UnstructuredGrid>\n<Piece NumberOfPoints=\"6\" NumberOfCells=\"4\">\n<Points>\n<DataArray type=\"" +
         (float32 ? "Float32" : "Float64") + "\" NumberOfComponents=\"3\" format=\"binary\">\n  " + points +
         "\n</DataArray>\n</Points>\n<Cells>\n<DataArray type=\"Int32\" Name=\"connectivity\" format=\"binary\">" +
         binary_data(std::vector<std::int32_t>{0, 1, 2, 3, 1, 2, 3, 4, 1, 2, 3, 5}, header64, separate) +
         "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"binary\">" +
         binary_data(std::vector<std::int64_t>{4, 8, 11, 12}, header64, separate) +
         "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"binary\">" +
         binary_data(std::vector<std::uint8_t>{10, 10, 5, 1}, header64, separate) +
         "</DataArray>\n</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
}

TEST(Vtu, ReadsAsciiAndBase64) {
  const fs::path dir = test::temp_dir("vtu");
  const std::string ascii = test::write_file(dir, "two.vtu", kVtuAscii);
  expect_same(read_volume_mesh(ascii, ElementKind::Tet4, 1e-3), two_tets(1e-3));
  const TriangleMesh tri = read_surface_mesh(ascii, 1e-3);
  EXPECT_EQ(tri.nodes, (std::vector<Vec3>{{0.01, 0, 0}, {0, 0.01, 0}, {0, 0, 0.01}}));
  EXPECT_EQ(tri.triangles, (std::vector<std::array<int, 3>>{{0, 1, 2}}));
  for (const bool header64 : {false, true})
    for (const bool separate : {false, true})
      for (const bool float32 : {false, true}) {
        SCOPED_TRACE(testing::Message() << "header64 " << header64 << " separate " << separate << " float32 " << float32);
        const std::string path = test::write_file(dir, "two_bin.VTU", vtu_binary(header64, separate, float32));
        expect_same(read_volume_mesh(path, ElementKind::Tet4, 1e-3), two_tets(1e-3));
      }
  // Two pieces: the second's indices are its own.
  std::string two_pieces = kVtuAscii;
  const std::size_t begin = two_pieces.find("    <Piece"), end = two_pieces.find("  </UnstructuredGrid>");
  std::string piece = two_pieces.substr(begin, end - begin);
  two_pieces.insert(end, piece);
  const VolumeMesh m = parse_vtu_volume(two_pieces, "two.vtu", ElementKind::Tet4);
  EXPECT_EQ(m.element_count(), 4);
  EXPECT_EQ(m.node_count(), 10);  // the unused points 5 and 11 dropped
  EXPECT_EQ(m.connectivity, (std::vector<int>{0, 1, 2, 3, 1, 2, 3, 4, 5, 6, 7, 8, 6, 7, 8, 9}));
}

TEST(Vtu, MalformedFilesNameTheFileAndLine) {
  const auto volume = [](const std::string& text) {
    return error_of([&] { parse_vtu_volume(text, "bad.vtu", ElementKind::Tet4); });
  };
  const std::string bad_xml = volume(replaced(kVtuAscii, "</Cells>", "</Cell>"));
  EXPECT_EQ(bad_xml.rfind("bad.vtu:", 0), 0u) << bad_xml;
  EXPECT_NE(bad_xml.find(": not valid XML: "), std::string::npos) << bad_xml;
  EXPECT_EQ(volume(replaced(kVtuAscii, "byte_order=", "compressor=\"vtkZLibDataCompressor\" byte_order=")),
            "bad.vtu:2: compressed .vtu files (vtkZLibDataCompressor) are not supported: write the file without "
            "compression (ascii, or binary with no compressor)");
  EXPECT_EQ(volume(replaced(kVtuAscii, "NumberOfComponents=\"3\" format=\"ascii\"", "NumberOfComponents=\"3\" format=\"appended\" offset=\"0\"")),
            "bad.vtu:5: appended data (format=\"appended\") is not supported: write the .vtu with inline ascii or binary DataArrays");
  EXPECT_EQ(volume(replaced(kVtuAscii, "NumberOfPoints=\"6\"", "NumberOfPoints=\"7\"")), "bad.vtu:5: Points: expected 21 values, got 18");
  EXPECT_EQ(volume(replaced(kVtuAscii, "1 2 3 5", "1 2 3 6")),
            "bad.vtu:12: connectivity entry 11 is point 6, but the Piece has 6 points (indices start at 0)");
  EXPECT_EQ(volume(replaced(kVtuAscii, "1 2 3 5", "1 2 y 5")), "bad.vtu:12: connectivity: expected an integer, got 'y'");
  EXPECT_EQ(volume(replaced(kVtuAscii, "4 8 11 12", "4 8 7 12")),
            "bad.vtu:14: offsets: offset 2 is 7, smaller than the one before (offsets are the cells' ends and must not decrease)");
  EXPECT_EQ(volume(replaced(kVtuAscii, "10 10 5 1", "10 14 5 1")),
            "bad.vtu:15: cell 1 has VTK type 14, which is not supported (only 4-node tetrahedra, type 10, and 8-node hexahedra, type 12)");
  EXPECT_EQ(volume(replaced(kVtuAscii, "type=\"Float64\"", "type=\"Float16\"")), "bad.vtu:5: Points: unknown DataArray type 'Float16'");
  EXPECT_EQ(volume(replaced(kVtuAscii, "UnstructuredGrid\" version", "PolyData\" version")),
            "bad.vtu:2: VTKFile type 'PolyData' is not supported (Fascia reads UnstructuredGrid .vtu files)");
  const std::string binary = vtu_binary(false, false, false);
  EXPECT_EQ(volume(replaced(binary, "format=\"binary\">\n  ", "format=\"binary\">\n  !")).rfind("bad.vtu:6: binary DataArray: '!' is not base64", 0), 0u);
  // The connectivity's header declares 44 bytes, 4 fewer than it holds.
  const std::string conn = binary_data(std::vector<std::int32_t>{0, 1, 2, 3, 1, 2, 3, 4, 1, 2, 3, 5}, false, false);
  std::string short_header = raw_bytes(std::vector<std::uint32_t>{44}) + raw_bytes(std::vector<std::int32_t>{0, 1, 2, 3, 1, 2, 3, 4, 1, 2, 3, 5});
  EXPECT_EQ(volume(replaced(binary, conn, base64(short_header))),
            "bad.vtu:11: connectivity: the binary header declares 44 bytes, the DataArray holds 48");
  EXPECT_EQ(volume(replaced(binary, conn, conn.substr(0, conn.size() - 1))),
            "bad.vtu:11: binary DataArray: the base64 text is truncated (its length is not a multiple of 4)");
}

// ---- Robustness --------------------------------------------------------------------------------

/// Every prefix of a valid file, and the file with one byte changed at each position, reads or
/// throws a MeshFileError naming the file: no crash, no other exception.
TEST(MeshFile, TruncatedAndCorruptedFilesNeverCrash) {
  const fs::path dir = test::temp_dir("mesh_fuzz");
  const std::string obj = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nf 1 4 3 2\nf 1 2 5\nf 2 3 5\nf 3 4 5\nf 4 1 5\n";
  const TriangleMesh cube = test::cube_surface();
  const std::vector<std::pair<std::string, std::string>> files = {
      {"f.obj", obj}, {"f.stl", ascii_stl(cube)}, {"g.stl", binary_stl(cube, 12)}, {"f.msh", kMshSurface},
      {"f.vtk", kVtk42}, {"g.vtk", kVtk51}, {"f.vtu", kVtuAscii}, {"g.vtu", vtu_binary(false, false, true)}};
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  int errors = 0, reads = 0;
  for (const auto& [name, text] : files) {
    const std::string path = (dir / name).string();
    const bool volume = name.find(".vtk") != std::string::npos || name.find(".vtu") != std::string::npos;
    const std::size_t step = text.size() / 80 + 1;
    for (std::size_t n = 0; n < 2 * text.size(); n += step) {
      std::string bytes = text.substr(0, n < text.size() ? n : text.size());
      if (n >= text.size()) bytes[n - text.size()] = "\x01?9-e \n<"[n % 8];
      test::write_file(dir, name, bytes);
      const std::string what = error_of([&] {
        read_surface_mesh(path);
        if (volume) read_volume_mesh(path, ElementKind::Tet4);
      });
      if (what == "no error") {
        ++reads;
        continue;
      }
      ++errors;
      EXPECT_EQ(what.rfind(path + ":", 0), 0u) << name << " " << n << ": " << what;
    }
  }
  EXPECT_EQ(testing::internal::GetCapturedStdout(), "");
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  EXPECT_GT(errors, 500);
  EXPECT_GT(reads, 10);
}

// ---- The dispatchers ----------------------------------------------------------------------------

TEST(MeshFile, ExtensionsMissingFilesAndKinds) {
  const fs::path dir = test::temp_dir("mesh_file");
  EXPECT_EQ(error_of([&] { read_surface_mesh((dir / "organ.ply").string()); }),
            (dir / "organ.ply").string() + ": unknown extension .ply for a surface mesh; accepted: .msh, .stl, .obj, .vtk, .vtu");
  EXPECT_EQ(error_of([&] { read_volume_mesh("organ", ElementKind::Tet4); }),
            "organ: no file extension for a volume mesh; accepted: .msh, .vtk, .vtu");
  EXPECT_EQ(error_of([&] { read_volume_mesh("organ.STL", ElementKind::Tet4); }),
            "organ.STL: a .stl file holds a surface, not a volume mesh; accepted for volumes: .msh, .vtk, .vtu");
  for (const std::string ext : {".msh", ".stl", ".obj", ".vtk", ".vtu", ".OBJ"}) {
    const std::string path = (dir / ("missing" + ext)).string();
    EXPECT_EQ(error_of([&] { read_surface_mesh(path); }), path + ": cannot open the mesh file");
  }
  for (const std::string ext : {".msh", ".vtk", ".vtu", ".Vtk"}) {
    const std::string path = (dir / ("missing" + ext)).string();
    EXPECT_EQ(error_of([&] { read_volume_mesh(path, ElementKind::Hex8); }), path + ": cannot open the mesh file");
  }
  // A directory named like a mesh is not readable either.
  fs::create_directories(dir / "folder.vtu");
  EXPECT_EQ(error_of([&] { read_volume_mesh((dir / "folder.vtu").string(), ElementKind::Tet4); }).rfind((dir / "folder.vtu").string() + ": ", 0), 0u);
}

// ---- Size limits and duplicates (issue 14) -------------------------------------------------------

/// The error of `read`, and that it came within a second (no allocation from the count).
std::string quick_error_of(const std::function<void()>& read) {
  const auto start = std::chrono::steady_clock::now();
  const std::string message = error_of(read);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0) << message;
  return message;
}

TEST(MeshLimits, GmshCountsBeyondTheLimitOrTheFileFailAtTheirHeader) {
  const std::string head = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n";
  const auto volume = [](const std::string& text) {
    return quick_error_of([&] { parse_gmsh(text, "big.msh", ElementKind::Tet4); });
  };
  // A 7-line file announcing 5e8 nodes: in the $Nodes header, then in a block header.
  EXPECT_EQ(volume(head + "1 500000000 1 500000000\n2 1 0 500000000\n1\n"),
            "big.msh:5: node count: the file asks for 500000000 nodes (about 512 GB of memory); the limit is 4000000 nodes per mesh");
  EXPECT_EQ(volume(head + "1 1 1 1\n2 1 0 500000000\n1\n"),
            "big.msh:6: node count of the block: the file asks for 500000000 nodes (about 512 GB of memory); the limit is "
            "4000000 nodes per mesh");
  // Within the limit but more than the file holds: fails at once, at the header.
  EXPECT_EQ(volume(head + "1 1000 1 1000\n2 1 0 1000\n1\n0 0 0\n$EndNodes\n"),
            "big.msh:5: node count is 1000, but only 4 lines follow");
  EXPECT_EQ(volume(head + "1 3 1 3\n2 1 0 3\n1\n"), "big.msh:5: node count is 3, but only 2 lines follow");
  EXPECT_EQ(volume(head + "1 2 1 2\n2 1 0 2\n1\n2\n0 0 0\n1 0 0\n$EndNodes\n$Elements\n1 3000000 1 3000000\n"
                          "3 1 4 3000000\n1 1 2 1 2\n$EndElements\n"),
            "big.msh:13: element count is 3000000, but only 3 lines follow");
  EXPECT_EQ(volume(head + "1 2 1 2\n2 1 0 2\n1\n2\n0 0 0\n1 0 0\n$EndNodes\n$Elements\n3 9000000 1 9000000\n"),
            "big.msh:13: element count: the file asks for 9000000 elements (about 4.61 GB of memory); the limit is 8000000 "
            "elements per mesh");
  // Blocks add up: two blocks of 3e6 elements pass one by one, not together.
  EXPECT_EQ(volume(head + "1 2 1 2\n2 1 0 2\n1\n2\n0 0 0\n1 0 0\n$EndNodes\n$Elements\n2 2 1 2\n3 1 4 3\n1 1 2 1 2\n"
                          "2 1 2 1 2\n3 1 2 1 2\n3 2 4 7999998\n"),
            "big.msh:18: element count of the block: the file asks for 8000001 elements (about 4.1 GB of memory); the limit is "
            "8000000 elements per mesh");
  // Version 2.2.
  const std::string v2 = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n";
  EXPECT_EQ(volume(v2 + "500000000\n1 0 0 0\n"),
            "big.msh:5: node count: the file asks for 500000000 nodes (about 512 GB of memory); the limit is 4000000 nodes per mesh");
  EXPECT_EQ(volume(v2 + "1000\n1 0 0 0\n$EndNodes\n"), "big.msh:5: node count is 1000, but only 2 lines follow");
  EXPECT_EQ(volume(v2 + "1\n1 0 0 0\n$EndNodes\n$Elements\n9223372036854775807\n"),
            "big.msh:9: element count: the file asks for more than 9.2e18 elements (about 4.72e+21 B of memory); the limit is "
            "8000000 elements per mesh");
}

TEST(MeshLimits, VtkCountsBeyondTheLimitOrTheFileFailAtTheirKeyword) {
  const auto volume = [](const std::string& text) {
    return quick_error_of([&] { parse_vtk_legacy_volume(text, "big.vtk", ElementKind::Tet4); });
  };
  EXPECT_EQ(volume(replaced(kVtk42, "POINTS 6", "POINTS 500000000")),
            "big.vtk:5: the point count: the file asks for 500000000 points (about 512 GB of memory); the limit is 4000000 "
            "points per mesh");
  EXPECT_EQ(volume(replaced(kVtk42, "POINTS 6", "POINTS 600")).rfind("big.vtk:5: the point count is 600, but the rest of the file (", 0),
            0u);
  EXPECT_EQ(volume(replaced(kVtk42, "CELLS 4 16", "CELLS 9000000 16")),
            "big.vtk:13: the CELLS count: the file asks for 9000000 cells (about 4.61 GB of memory); the limit is 8000001 cells "
            "per mesh");
  EXPECT_EQ(volume(replaced(kVtk42, "CELLS 4 16", "CELLS 4 100000000")),
            "big.vtk:13: the CELLS size: the file asks for 100000000 connectivity integers (about 800 MB of memory); the limit "
            "is 64000000 connectivity integers per mesh");
  EXPECT_EQ(volume(replaced(kVtk42, "CELLS 4 16", "CELLS 4 1600")).rfind("big.vtk:13: the CELLS size is 1600, but the rest", 0), 0u);
  const auto vtu = [](const std::string& text) {
    return quick_error_of([&] { parse_vtu_volume(text, "big.vtu", ElementKind::Tet4); });
  };
  EXPECT_EQ(vtu(replaced(kVtuAscii, "NumberOfPoints=\"6\"", "NumberOfPoints=\"5000000\"")),
            "big.vtu:4: the file asks for 5000000 points (about 5.12 GB of memory); the limit is 4000000 points per mesh");
  EXPECT_EQ(vtu(replaced(kVtuAscii, "NumberOfCells=\"4\"", "NumberOfCells=\"9000000\"")),
            "big.vtu:4: the file asks for 9000000 cells (about 4.61 GB of memory); the limit is 8000000 cells per mesh");
  EXPECT_EQ(vtu(replaced(kVtuAscii, "NumberOfPoints=\"6\"", "NumberOfPoints=\"4611686018427387904\"")),
            "big.vtu:4: NumberOfPoints is 4611686018427387904, more than any mesh may hold");
}

TEST(MeshLimits, ShellMeshCountsAndDuplicatesAreErrorsWithTheLine) {
  const fs::path dir = test::temp_dir("shell_limits");
  const auto shell = [&dir](const std::string& text) {
    const std::string path = test::write_file(dir, "s.msh", text);
    const std::string message = quick_error_of([&] { read_shell_gmsh(path); });
    return message.substr(0, path.size()) == path ? "s.msh" + message.substr(path.size()) : message;
  };
  const std::string head = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n";
  EXPECT_EQ(shell(head + "1 3 1 3\n2 1 0 500000000\n1\n"),
            "s.msh:6: the block's node count: the file asks for 500000000 nodes (about 512 GB of memory); the limit is 4000000 "
            "nodes per mesh");
  EXPECT_EQ(shell(head + "1 -3 1 3\n"), "s.msh:5: the total node count must be >= 0, got -3");
  const std::string v2 = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 1 1 0\n4 0 1 0\n$EndNodes\n";
  EXPECT_EQ(shell(replaced(v2, "4 0 1 0", "2 0 1 0")), "s.msh:9: node 2 is defined twice");
  EXPECT_EQ(shell(v2 + "$Elements\n2\n1 2 0 1 2 3\n2 2 0 3 2 1\n$EndElements\n"),
            "s.msh:14: the triangle repeats the nodes of the triangle on line 13");
  EXPECT_EQ(shell(v2 + "$Elements\n2\n1 2 0 1 2 3\n1 2 0 1 3 4\n$EndElements\n"),
            "s.msh:14: element 1 is defined twice (first on line 13)");
  EXPECT_EQ(shell(v2 + "$Elements\n9000000\n1 2 0 1 2 3\n$EndElements\n"),
            "s.msh:12: the element count: the file asks for 9000000 elements (about 4.61 GB of memory); the limit is 8000000 "
            "elements per mesh");
  EXPECT_EQ(shell(v2 + "$Elements\n2\n1 2 0 1 2 3\n2 2 0 1 3 7\n$EndElements\n"),
            "s.msh:14: a triangle uses node 7, which is not in $Nodes");
  // A good file still reads.
  const std::string path = test::write_file(dir, "good.msh", v2 + "$Elements\n2\n1 2 0 1 2 3\n2 2 0 1 3 4\n$EndElements\n");
  EXPECT_EQ(read_shell_gmsh(path).triangles.size(), 2u);
}

}  // namespace
}  // namespace fascia
