/// @file
/// FEM bodies from mesh files of every volume format: the same tetrahedral mesh written as
/// .msh, .vtk and .vtu (ASCII and base64) in millimetres, loaded through the scene loader
/// (`mesh: {file: ..., unit: mm}`), solves to the same displacements and reactions.

#include <gtest/gtest.h>

#include <cstdint>
#include <sstream>

#include "fascia/geometry/grid_mesh.hpp"
#include "fascia/scene/scene_loader.hpp"
#include "fascia/builders/build_model.hpp"
#include "fascia/sim/simulation.hpp"
#include "mesh/mesh_test_support.hpp"
#include "solve/solve_test_support.hpp"

namespace fascia {
namespace {

std::string number(double x) {
  std::ostringstream out;
  out.precision(17);
  out << x;
  return out.str();
}

std::string as_msh(const VolumeMesh& m) {
  std::ostringstream out;
  out << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n" << m.node_count() << "\n";
  for (int n = 0; n < m.node_count(); ++n)
    out << n + 1 << " " << number(m.nodes[n].x()) << " " << number(m.nodes[n].y()) << " " << number(m.nodes[n].z()) << "\n";
  out << "$EndNodes\n$Elements\n" << m.element_count() << "\n";
  for (int e = 0; e < m.element_count(); ++e) {
    out << e + 1 << " 4 2 1 1";
    for (int a = 0; a < 4; ++a) out << " " << m.element(e)[a] + 1;
    out << "\n";
  }
  out << "$EndElements\n";
  return out.str();
}

std::string as_vtk(const VolumeMesh& m) {
  std::ostringstream out;
  out << "# vtk DataFile Version 4.2\nblock\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS " << m.node_count() << " double\n";
  for (const Vec3& x : m.nodes) out << number(x.x()) << " " << number(x.y()) << " " << number(x.z()) << "\n";
  out << "CELLS " << m.element_count() << " " << 5 * m.element_count() << "\n";
  for (int e = 0; e < m.element_count(); ++e) {
    out << 4;
    for (int a = 0; a < 4; ++a) out << " " << m.element(e)[a];
    out << "\n";
  }
  out << "CELL_TYPES " << m.element_count() << "\n";
  for (int e = 0; e < m.element_count(); ++e) out << "10\n";
  return out.str();
}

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
std::string data_array(const std::string& attributes, const std::vector<T>& values, bool binary) {
  std::ostringstream out;
  out << "<DataArray " << attributes << " format=\"" << (binary ? "binary" : "ascii") << "\">\n";
  if (binary) {
    const std::string data(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
    const auto size = static_cast<std::uint32_t>(data.size());
    out << base64(std::string(reinterpret_cast<const char*>(&size), 4) + data);
  } else {
    for (const T& v : values) out << number(static_cast<double>(v)) << " ";
  }
  out << "\n</DataArray>\n";
  return out.str();
}

std::string as_vtu(const VolumeMesh& m, bool binary) {
  std::vector<double> xyz;
  for (const Vec3& x : m.nodes) xyz.insert(xyz.end(), {x.x(), x.y(), x.z()});
  std::vector<std::int64_t> conn(m.connectivity.begin(), m.connectivity.end()), offsets;
  for (int e = 1; e <= m.element_count(); ++e) offsets.push_back(4 * e);
  const std::vector<std::uint8_t> types(static_cast<std::size_t>(m.element_count()), 10);
  return "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
         "<UnstructuredGrid>\n<Piece NumberOfPoints=\"" + std::to_string(m.node_count()) + "\" NumberOfCells=\"" +
         std::to_string(m.element_count()) + "\">\n<Points>\n" +
         data_array("type=\"Float64\" NumberOfComponents=\"3\"", xyz, binary) + "</Points>\n<Cells>\n" +
         data_array("type=\"Int64\" Name=\"connectivity\"", conn, binary) +
         data_array("type=\"Int64\" Name=\"offsets\"", offsets, binary) +
         data_array("type=\"UInt8\" Name=\"types\"", types, binary) + "</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
}

TEST(FemSceneMeshFiles, EveryVolumeFormatSolvesLikeTheMsh) {
  const std::filesystem::path dir = test::temp_dir("mesh_scene");
  BoxShape box;
  box.min = Vec3(0, 0, 0);
  box.max = Vec3(10, 10, 20);  // mm
  const VolumeMesh mesh = grid_mesh(box, {1, 1, 2}, ElementKind::Tet4);
  ASSERT_EQ(mesh.element_count(), 12);
  test::write_file(dir, "block.msh", as_msh(mesh));
  test::write_file(dir, "block.vtk", as_vtk(mesh));
  test::write_file(dir, "block.vtu", as_vtu(mesh, false));
  test::write_file(dir, "block_base64.vtu", as_vtu(mesh, true));
  const std::string scene =
      "gravity: [0, 0, -9.81]\nbodies:\n  - name: block\n    model: fem_tet\n    mesh: {file: MESH, unit: mm}\n"
      "    material: {young: 2.0e4, poisson: 0.3}\n    density: 1000\n"
      "constraints:\n  - {body: block, region: {box: {min: [-1, -1, -1], max: [1, 1, 0]}}, fix: all}\n"
      "probes:\n  - {name: top, body: block, point: [0.01, 0.01, 0.02]}\n";
  std::vector<RunResult> results;
  for (const std::string file : {"block.msh", "block.vtk", "block.vtu", "block_base64.vtu"}) {
    SCOPED_TRACE(file);
    std::string yaml = scene;
    yaml.replace(yaml.find("MESH"), 4, file);
    const std::string path = test::write_file(dir, file + ".yaml", yaml);
    const Model model = build_model(load_scene(path));
    ASSERT_TRUE(model.bodies[0].fem);
    EXPECT_EQ(model.frame_count(), mesh.node_count());
    double mass = 0.0;
    for (const FrameInertia& fi : model.frame_inertia) mass += fi.mass;
    EXPECT_NEAR(mass, 1000 * 2e-6, 1e-15);  // 2 cm^3 of water
    results.push_back(run_simulation(model));
    ASSERT_TRUE(results.back().report.converged);
  }
  const Vec3 u = test::probe(results[0], "top").displacement;
  EXPECT_LT(u.z(), -1e-6);  // sags under its weight
  EXPECT_NEAR(results[0].reactions[0].force.z(), 2e-3 * 9.81, 1e-12);
  for (std::size_t k = 1; k < results.size(); ++k) {
    EXPECT_NEAR((test::probe(results[k], "top").displacement - u).norm(), 0.0, 1e-12 * u.norm()) << k;
    EXPECT_NEAR((results[k].reactions[0].force - results[0].reactions[0].force).norm(), 0.0, 1e-15) << k;
  }
}

TEST(FemSceneMeshFiles, ABadFileIsASceneErrorAtTheKey) {
  const std::filesystem::path dir = test::temp_dir("mesh_scene_bad");
  test::write_file(dir, "bad.vtu", "<VTKFile type=\"UnstructuredGrid\">\n<UnstructuredGrid>\n</VTKFile>\n");
  test::write_file(dir, "surface.stl", "solid x\nendsolid x\n");
  const std::string scene = "bodies:\n  - name: b\n    model: fem_hex\n    mesh: {file: MESH}\n"
                            "    material: {law: stvk, young: 1000, poisson: 0.3}\n    mass: 1\n";
  for (const auto& [file, message] : std::vector<std::pair<std::string, std::string>>{
           {"bad.vtu", "bad.vtu:2: not valid XML: "},
           {"surface.stl", "surface.stl: a .stl file holds a surface, not a volume mesh; accepted for volumes: .msh, .vtk, .vtu"}}) {
    std::string yaml = scene;
    yaml.replace(yaml.find("MESH"), 4, file);
    const std::string path = test::write_file(dir, file + ".yaml", yaml);
    try {
      build_model(load_scene(path));
      ADD_FAILURE() << "no error";
    } catch (const SceneError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(":4: bodies[0].mesh.file: "), std::string::npos) << what;
      EXPECT_NE(what.find(message), std::string::npos) << what;
    }
  }
}

}  // namespace
}  // namespace fascia
