/// @file
/// Meshes: structured hexahedra and conforming Kuhn tetrahedra over boxes and cylinders (counts,
/// exact volumes, conformity through the boundary-face count, the disk map's convergence), and
/// the gmsh reader (2.2 and 4.1, files written by gmsh itself, and broken files with their
/// messages).

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "fascia/mesh/gmsh_reader.hpp"
#include "fascia/geometry/grid_mesh.hpp"

namespace fascia {
namespace {

BoxShape box(const Vec3& lo, const Vec3& hi) {
  BoxShape b;
  b.min = lo;
  b.max = hi;
  return b;
}

TEST(GridMesh, BoxHexahedraHaveTheGridCountsAndVolume) {
  const VolumeMesh m = grid_mesh(box({0, -1, 0}, {4, 1, 1}), {4, 3, 2}, ElementKind::Hex8);
  EXPECT_EQ(m.node_count(), 5 * 4 * 3);
  EXPECT_EQ(m.element_count(), 24);
  EXPECT_NEAR(mesh_volume(m), 8.0, 1e-12);
  EXPECT_EQ(boundary_faces(m).size(), 2u * (4 * 3 + 3 * 2 + 2 * 4));
}

TEST(GridMesh, KuhnTetrahedraAreConformingAndFillTheBox) {
  for (const std::array<int, 3> n : {std::array<int, 3>{1, 1, 1}, {3, 2, 2}, {4, 5, 3}}) {
    const VolumeMesh m = grid_mesh(box({0, 0, 0}, {2, 1, 3}), n, ElementKind::Tet4);
    EXPECT_EQ(m.element_count(), 6 * n[0] * n[1] * n[2]);
    EXPECT_NEAR(mesh_volume(m), 6.0, 1e-12);
    // Every boundary quad is two triangles; a non-matching face diagonal inside would add more.
    EXPECT_EQ(boundary_faces(m).size(), 4u * (n[0] * n[1] + n[1] * n[2] + n[2] * n[0]));
  }
}

TEST(GridMesh, CylinderVolumeConvergesToPiR2L) {
  CylinderShape c;
  c.axis = 1;
  c.radius = 0.5;
  c.length = 3.0;
  c.origin = Vec3(1, 0, 2);
  const double exact = std::numbers::pi * 0.25 * 3.0;
  double previous = INFINITY;
  for (int n : {2, 4, 8, 16}) {
    for (ElementKind kind : {ElementKind::Hex8, ElementKind::Tet4}) {
      const VolumeMesh m = grid_mesh(c, {n, 3, n}, kind);
      const double error = std::abs(mesh_volume(m) - exact) / exact;
      if (kind == ElementKind::Hex8) {
        EXPECT_LT(error, previous) << n;
        previous = error;
      }
      EXPECT_LT(error, 4.0 / (n * n)) << n;  // inscribed polygon: O(h^2)
      for (const Vec3& x : m.nodes) {
        const double r = std::hypot(x.x() - 1.0, x.z() - 2.0);
        EXPECT_LE(r, 0.5 + 1e-12);
      }
    }
  }
}

TEST(GridMesh, RejectsSheetsAndThinTetCylinders) {
  SheetShape s;
  EXPECT_THROW(grid_mesh(s, {2, 2, 1}, ElementKind::Hex8), std::invalid_argument);
  CylinderShape c;
  EXPECT_THROW(grid_mesh(c, {4, 1, 1}, ElementKind::Tet4), std::invalid_argument);
  EXPECT_THROW(grid_mesh(box({0, 0, 0}, {1, 1, 1}), {0, 1, 1}, ElementKind::Hex8), std::invalid_argument);
}

// --- gmsh ---------------------------------------------------------------------------------

/// Two tetrahedra filling the unit cube's corner prism, with boundary triangles, in format 2.2.
const char* kMsh22 = R"($MeshFormat
2.2 0 8
$EndMeshFormat
$PhysicalNames
1
3 1 "body"
$EndPhysicalNames
$Nodes
6
1 0 0 0
2 1 0 0
3 0 1 0
4 0 0 1
5 1 1 1
9 5 5 5
$EndNodes
$Elements
4
1 2 2 1 1 1 2 3
2 4 2 1 1 1 3 2 4
3 4 2 1 1 2 3 4 5
4 15 2 1 1 9
$EndElements
)";

/// One hexahedron (the unit cube) in format 4.1, non-contiguous tags, a quad on its bottom.
const char* kMsh41 = R"($MeshFormat
4.1 0 8
$EndMeshFormat
$Entities
0 0 1 1
1 0 0 0 1 1 1 0 0
1 0 0 0 1 1 1 0 0
$EndEntities
$Nodes
2 8 10 80
3 1 0 4
10
20
30
40
0 0 0
1 0 0
1 1 0
0 1 0
3 1 0 4
50
60
70
80
0 0 1
1 0 1
1 1 1
0 1 1
$EndNodes
$Elements
2 2 1 2
2 1 3 1
1 10 40 30 20
3 1 5 1
2 10 20 30 40 50 60 70 80
$EndElements
)";

TEST(Gmsh, Reads22TetrahedraAndSkipsLowerElements) {
  const VolumeMesh m = parse_gmsh(kMsh22, "two.msh", ElementKind::Tet4, 1e-3);
  EXPECT_EQ(m.element_count(), 2);
  EXPECT_EQ(m.node_count(), 5);  // node 9 belongs to a point element only
  EXPECT_NEAR(mesh_volume(m), 0.5e-9, 1e-20);  // volumes 1/6 and 2/6 mm^3; the first is reversed in the file
}

TEST(Gmsh, Reads41Hexahedra) {
  const VolumeMesh m = parse_gmsh(kMsh41, "cube.msh", ElementKind::Hex8);
  EXPECT_EQ(m.element_count(), 1);
  EXPECT_NEAR(mesh_volume(m), 1.0, 1e-14);
  EXPECT_THROW(parse_gmsh(kMsh41, "cube.msh", ElementKind::Tet4), MeshFileError);
}

std::string error_of(const std::string& text, ElementKind kind = ElementKind::Tet4) {
  try {
    parse_gmsh(text, "bad.msh", kind);
  } catch (const MeshFileError& e) {
    return e.what();
  }
  return "no error";
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const std::size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST(Gmsh, BrokenFilesNameTheFileLineAndProblem) {
  EXPECT_EQ(error_of(replaced(kMsh22, "1 0 0 0\n", "1 0 zero 0\n")), "bad.msh:10: y must be a finite number, got 'zero'");
  EXPECT_EQ(error_of(replaced(kMsh22, "2 4 2 1 1 1 3 2 4", "2 4 2 1 1 1 3 2 7")),
            "bad.msh:20: element references node 7, which $Nodes does not define");
  EXPECT_EQ(error_of(replaced(kMsh22, "$EndNodes", "$EndNode")), "bad.msh:16: expected $EndNodes, got '$EndNode'");
  EXPECT_EQ(error_of(replaced(kMsh22, "2.2 0 8", "2.2 1 8")), "bad.msh:2: binary .msh files are not supported: save the mesh as ASCII");
  EXPECT_EQ(error_of(replaced(kMsh22, "2.2 0 8", "3.0 0 8")), "bad.msh:2: unsupported .msh version 3.0 (Fascia reads ASCII 2.2 and 4.1)");
  EXPECT_EQ(error_of(replaced(kMsh22, "3 4 2 1 1 2 3 4 5", "3 4 2 1 1 2 3 4")), "bad.msh:21: element of type 4: expected 9 values, got 8");
  EXPECT_EQ(error_of(replaced(kMsh22, "3 4 2 1 1 2 3 4 5", "3 6 2 1 1 2 3 4 5 1 2")),
            "bad.msh:21: element type 6 is not supported (only 4-node tetrahedra, type 4, and 8-node hexahedra, type 5)");
  EXPECT_EQ(error_of(replaced(kMsh22, "4 15 2 1 1 9\n$EndElements\n", "4 15 2 1 1 9\n")),
            "bad.msh:22: unexpected end of file, expected $EndElements");
  EXPECT_EQ(error_of(replaced(kMsh22, "1 0 0 0\n", "2 0 0 0\n")), "bad.msh:11: node 2 is defined twice");
  EXPECT_EQ(error_of("hello\n"), "bad.msh:1: expected a section such as $Nodes, got 'hello'");
  EXPECT_EQ(error_of(kMsh22, ElementKind::Hex8), "bad.msh: has no 8-node hexahedra (it has tetrahedra: use model: fem_tet)");
  // Flat tetrahedron: four coplanar nodes.
  EXPECT_NE(error_of(replaced(kMsh22, "5 1 1 1", "5 1 1 -1")).find("bad.msh: element 1: inverted or flat element"),
            std::string::npos);
}

TEST(Gmsh, ReadsWhatGmshWrites) {
  if (std::system("command -v gmsh > /dev/null 2>&1") != 0) GTEST_SKIP() << "gmsh is not installed";
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "fascia_test_gmsh";
  std::filesystem::create_directories(dir);
  {
    std::ofstream geo(dir / "box.geo");
    geo << "SetFactory(\"OpenCASCADE\");\nBox(1) = {0, 0, 0, 2, 1, 0.5};\nMesh.CharacteristicLengthMax = 0.3;\n";
  }
  for (const std::string format : {"msh22", "msh41"}) {
    const std::string out = (dir / (format + ".msh")).string();
    const std::string cmd = "gmsh -3 -format " + format + " -o " + out + " " + (dir / "box.geo").string() + " > /dev/null 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    const VolumeMesh m = read_gmsh(out, ElementKind::Tet4, 1.0);
    EXPECT_GT(m.element_count(), 20) << format;
    EXPECT_NEAR(mesh_volume(m), 1.0, 1e-10) << format;
  }
  EXPECT_THROW(read_gmsh((dir / "missing.msh").string(), ElementKind::Tet4), MeshFileError);
}

}  // namespace
}  // namespace fascia
