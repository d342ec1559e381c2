/// @file
/// Shell meshes and scene keys: the sheet triangulation, gmsh triangle files (MSH 2.2 and 4.1),
/// `model: shell` bodies and `pressure` loads through load_scene / build_model, their errors
/// (file:line: key), mass and pressure totals.

#include <gtest/gtest.h>

#include <filesystem>
#include <cmath>
#include <fstream>
#include <tuple>

#include "fascia/forces/parallel_elasticity.hpp"
#include "fascia/potentials/potential_list.hpp"
#include "fascia/model/state.hpp"
#include "fascia/scene/scene_loader.hpp"
#include "fascia/forces/shell_forces.hpp"
#include "fascia/shell/shell_body.hpp"
#include "fascia/model/shell_builder.hpp"
#include "fascia/sim/build_model.hpp"

namespace fascia {
namespace {

namespace fs = std::filesystem;

constexpr const char* kFile = "shell.yaml";

const std::string kPlate = R"(bodies:
  - name: plate
    model: shell
    thickness: 0.01
    geometry: {sheet: {min: [0, 0, 0], max: [2, 1, 0], thickness: 0.01}}
    mesh: {grid: [4, 2]}
    material: {law: stvk, young: 1.0e9, poisson: 0.3}
    density: 1000
constraints:
  - {body: plate, region: {box: {min: [0, 0, 0], max: [0, 1, 0]}}, fix: all}
loads:
  - {body: plate, pressure: 100}
)";

std::string error_of(const std::string& text) {
  try {
    build_model(load_scene_from_string(text, kFile));
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

TEST(ShellMesh, SheetGridHasTheCountsAndCoversTheArea) {
  SheetShape sheet;
  sheet.min = Vec3(0, 0, 1);
  sheet.max = Vec3(2, 0, 4);  // an x-z sheet
  const ShellMesh m = sheet_mesh(sheet, 3, 5);
  EXPECT_EQ(m.nodes.size(), 4u * 6u);
  EXPECT_EQ(m.triangles.size(), 2u * 3u * 5u);
  double area = 0.0;
  for (const auto& t : m.triangles) {
    const Vec3 n = (m.nodes[t[1]] - m.nodes[t[0]]).cross(m.nodes[t[2]] - m.nodes[t[0]]);
    EXPECT_GT(n.normalized().dot(-Vec3::UnitY()), 1.0 - 1e-12);  // e_x x e_z = -e_y
    area += 0.5 * n.norm();
  }
  EXPECT_NEAR(area, 6.0, 1e-12);
  EXPECT_THROW(sheet_mesh(sheet, 0, 2), std::invalid_argument);
}

TEST(ShellMesh, ReadsTrianglesOfGmsh22And41) {
  const fs::path dir = fs::temp_directory_path() / "fascia_shell_mesh_test";
  fs::create_directories(dir);
  const fs::path v2 = dir / "square22.msh", v4 = dir / "square41.msh";
  std::ofstream(v2) << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n5\n1 0 0 0\n2 10 0 0\n3 10 10 0\n4 0 10 0\n9 5 5 5\n$EndNodes\n"
                       "$Elements\n3\n1 1 2 0 1 1 2\n2 2 2 0 1 1 2 3\n3 2 2 0 1 1 3 4\n$EndElements\n";
  std::ofstream(v4) << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 4 1 4\n2 1 0 4\n1\n2\n3\n4\n0 0 0\n10 0 0\n10 10 0\n0 10 0\n$EndNodes\n"
                       "$Elements\n1 2 1 2\n2 1 2 2\n1 1 2 3\n2 1 3 4\n$EndElements\n";
  for (const fs::path& p : {v2, v4}) {
    const ShellMesh m = read_shell_gmsh(p.string(), 0.001);
    EXPECT_EQ(m.triangles.size(), 2u) << p;
    EXPECT_EQ(m.nodes.size(), 4u) << p;  // node 9 is unused and dropped
    EXPECT_NEAR(m.nodes[2].x(), 0.01, 1e-15) << p;
  }
  const fs::path bad = dir / "bad.msh";
  std::ofstream(bad) << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n2\n1 0 0 0\n2 1 zero 0\n$EndNodes\n";
  try {
    read_shell_gmsh(bad.string());
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("bad.msh:7: expected 3 node coordinates"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

TEST(ShellScene, PlateSceneBuildsAShellBodyWithItsMassAndPressure) {
  const SceneSpec spec = load_scene_from_string(kPlate, kFile);
  ASSERT_EQ(spec.bodies.size(), 1u);
  EXPECT_EQ(spec.bodies[0].model, "shell");
  EXPECT_DOUBLE_EQ(spec.bodies[0].thickness, 0.01);
  EXPECT_EQ(spec.loads[0].kind, LoadSpec::Kind::Pressure);
  const Model model = build_model(spec);
  ASSERT_TRUE(model.bodies[0].shell);
  EXPECT_EQ(model.frame_count(), 5 * 3);
  EXPECT_EQ(model.bodies[0].shell->elements.size(), 16u);
  EXPECT_FALSE(model.rotation_locked(0));
  double mass = 0.0, inertia = 0.0;
  for (const FrameInertia& fi : model.frame_inertia) {
    mass += fi.mass;
    inertia += fi.inertia.trace();
    EXPECT_GT(fi.inertia.minCoeff() + fi.inertia.trace(), 0.0);
  }
  EXPECT_NEAR(mass, 1000.0 * 2.0 * 0.01, 1e-12);
  EXPECT_GT(inertia, 0.0);
  Vec3 total = Vec3::Zero();
  for (const FrameForce& f : model.frame_forces) total += f.force;
  EXPECT_LT((total - Vec3(0, 0, 100.0 * 2.0)).norm(), 1e-12 * 200.0);
}

TEST(ShellScene, ThreadedTrianglesGiveTheSameBitsWhateverTheThreadCount) {
  // The triangles are evaluated on OpenMP threads and summed in element order.
  const Model model = build_model(load_scene_from_string(replaced(kPlate, "grid: [4, 2]", "grid: [12, 6]"), kFile));
  State state = make_rest_state(model);
  for (int i = 0; i < model.frame_count(); ++i) {
    const double t = 0.01 * i;
    state.displacement[i] = Vec3(0.02 * std::sin(3 * t), 0.01 * t, 0.05 * t * t);
    state.orientation[i] = Quat(Eigen::AngleAxisd(0.1 * std::cos(5 * t), Vec3(1, 2, 3).normalized()));
  }
  const AssemblyPattern pattern = build_assembly_pattern(model);
  auto evaluate = [&](int threads) {
    const int before = kernel_threads();
    set_kernel_threads(threads);
    BlockSparseMatrix K = pattern.matrix;
    K.set_zero();
    double energy = 0.0;
    VecX g = VecX::Zero(model.dof_count());
    PotentialRequest rq{&energy, &g, nullptr, &K, &pattern, GeometricStiffness::Symmetric};
    evaluate_shell_elasticity(model, state, rq);
    set_kernel_threads(before);
    SparseMatrix S;
    K.to_sparse(S);
    return std::make_tuple(energy, g, MatX(S));
  };
  const auto [e1, g1, k1] = evaluate(1);
  ASSERT_GT(g1.norm(), 0.0);
  for (int threads : {2, 3}) {
    const auto [e, g, k] = evaluate(threads);
    EXPECT_EQ(e, e1) << threads;
    EXPECT_TRUE((g.array() == g1.array()).all()) << threads;
    EXPECT_TRUE((k.array() == k1.array()).all()) << threads;
  }
}

TEST(ShellScene, BadInputNamesFileLineAndKey) {
  const auto expect = [](const std::string& text, const std::string& where, const std::string& what) {
    const std::string e = error_of(text);
    EXPECT_EQ(e.rfind(where, 0), 0u) << e;
    EXPECT_NE(e.find(what), std::string::npos) << e;
  };
  expect(replaced(kPlate, "    thickness: 0.01\n", ""), "shell.yaml:2: bodies[0]", "thickness");
  expect(replaced(kPlate, "thickness: 0.01\n", "thickness: -1\n"), "shell.yaml:4: bodies[0].thickness", "");
  expect(replaced(kPlate, "grid: [4, 2]", "grid: [4, 2, 1]"), "shell.yaml:6: bodies[0].mesh.grid", "expected 2");
  expect(replaced(kPlate, "max: [2, 1, 0], thickness: 0.01", "max: [2, 1, 0], thickness: 0.02"), "shell.yaml:5: bodies[0].geometry",
         "thickness differs");
  expect(replaced(kPlate, "pressure: 100", "pressure: 100, force: [0, 0, 1]"), "shell.yaml:12: loads[0]", "force");
  expect(replaced(replaced(kPlate, "    mesh: {grid: [4, 2]}\n", "    mesh: {file: missing.msh}\n"),
                  "    geometry: {sheet: {min: [0, 0, 0], max: [2, 1, 0], thickness: 0.01}}\n", ""),
         "shell.yaml:5: bodies[0].mesh.file", "cannot open");
  expect(replaced(kPlate, "    mesh: {grid: [4, 2]}\n", "    mesh: {file: missing.msh}\n"), "shell.yaml:5: bodies[0].geometry",
         "a mesh file gives the body's shape");
  expect(replaced(kPlate, "density: 1000", "density: 1000\n    frames: {grid: [2, 2]}"), "shell.yaml:", "not used by model shell");
}

}  // namespace
}  // namespace fascia
