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
#include "fascia/builders/shell_builder.hpp"
#include "fascia/builders/build_model.hpp"
#include "fascia/sim/simulation.hpp"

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
  EXPECT_EQ(spec.bodies[0].model, BodyModel::Shell);
  EXPECT_DOUBLE_EQ(spec.bodies[0].thickness, 0.01);
  EXPECT_EQ(spec.loads[0].kind, LoadKind::Pressure);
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
  expect(replaced(kPlate, "density: 1000", "density: 1000\n    formulation: green"), "shell.yaml:9: bodies[0].formulation",
         "corotational");
}

/// A strip 1 x 0.2 m (t = 0.01 m, E = 1e5 Pa, nu = 0.3) stretched to 1.2 times its length, free
/// sides, held in its plane: a homogeneous uniaxial plane-stress state. With `formulation: stvk`
/// the exact answer is Saint Venant-Kirchhoff's: E11 = (1.2^2 - 1) / 2 = 0.22, S11 = E E11, a pull
/// of 1.2 S11 t w = 52.8 N and a width that shrinks by sqrt(1 - 2 nu E11); with the default
/// (small strain in the corotated frame) it is linear elasticity's 40 N and a width shrunk by
/// nu * 0.2.
std::string stretched_strip_yaml(const std::string& formulation) {
  return R"(bodies:
  - name: strip
    model: shell
    thickness: 0.01
    geometry: {sheet: {min: [0, 0, 0], max: [1, 0.2, 0], thickness: 0.01}}
    mesh: {grid: [10, 3]}
    formulation: )" + formulation + R"(
    material: {young: 1.0e5, poisson: 0.3}
    density: 1000
constraints:
  - {body: strip, region: {box: {min: [-1, -1, -1], max: [2, 1, 1]}}, fix: [z, rx, ry]}
  - {body: strip, region: {box: {min: [-0.001, -0.001, -1], max: [0.001, 0.001, 1]}}, fix: [y]}
  - {body: strip, region: {box: {min: [-0.001, -1, -1], max: [0.001, 1, 1]}}, fix: [x]}
  - {body: strip, region: {box: {min: [0.999, -1, -1], max: [1.001, 1, 1]}}, translate: [0.2, 0, 0], dofs: [x]}
probes:
  - {name: far_corner, body: strip, frame_near: [1, 0.2, 0]}
solver: {kind: static, load_steps: 4, tolerance: 1.0e-10}
)";
}

TEST(ShellScene, AStretchedStripCarriesTheForceOfItsMembraneStrain) {
  const double young = 1e5, poisson = 0.3, area = 0.01 * 0.2, stretch = 1.2;
  const double green = 0.5 * (stretch * stretch - 1.0);
  struct Case {
    const char* formulation;
    double force;
    double width_change;
  };
  for (const Case c : {Case{"stvk", stretch * young * green * area, 0.2 * (std::sqrt(1.0 - 2.0 * poisson * green) - 1.0)},
                       Case{"corotational", young * (stretch - 1.0) * area, -0.2 * poisson * (stretch - 1.0)}}) {
    const RunResult run = run_simulation(build_model(load_scene_from_string(stretched_strip_yaml(c.formulation), kFile)));
    ASSERT_TRUE(run.report.converged) << c.formulation << ": " << run.report.message;
    ASSERT_EQ(run.reactions.size(), 4u);
    EXPECT_NEAR(run.reactions.back().force.x(), c.force, 1e-6 * c.force) << c.formulation;
    EXPECT_NEAR(run.probes.at(0).displacement.y(), c.width_change, 1e-6 * std::abs(c.width_change)) << c.formulation;
    EXPECT_NEAR(run.probes.at(0).displacement.x(), 0.2, 1e-9) << c.formulation;
  }
}

}  // namespace
}  // namespace fascia
