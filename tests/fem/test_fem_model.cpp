/// @file
/// FEM bodies inside the model: the system's gradient and Hessian against finite differences,
/// locked rotations and DOF counts, the affine patch test on distorted meshes (large rotation
/// and stretch), gravity and clamp reactions, the steel cantilever converging to Timoshenko
/// beam theory, and scene errors.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>

#include "fascia/forces/fem_forces.hpp"
#include "fascia/geometry/grid_mesh.hpp"
#include "fascia/builders/body_builder.hpp"
#include "fascia/scene/scene_loader.hpp"
#include "fascia/sim/body_output.hpp"
#include "fascia/builders/build_model.hpp"
#include "fascia/validate/fem_scenes.hpp"
#include "fascia/sim/simulation.hpp"
#include "fascia/solve/mechanical_system.hpp"
#include "fascia/solve/static_solver.hpp"
#include "solve/solve_test_support.hpp"
#include "util/finite_difference.hpp"
#include "util/tolerance.hpp"

namespace fascia {
namespace {

std::string replaced_once(std::string s, const std::string& from, const std::string& to) {
  return s.replace(s.find(from), from.size(), to);
}

struct Case {
  std::string model;
  std::string formulation;
};

std::string case_name(const testing::TestParamInfo<Case>& info) { return info.param.model + "_" + info.param.formulation; }

class FemModelTest : public testing::TestWithParam<Case> {
 protected:
  FemCantileverOptions small_beam() const {
    FemCantileverOptions o;
    o.model = GetParam().model;
    o.formulation = GetParam().formulation;
    o.grid = {3, 1, 2};
    o.length = 3.0;
    o.load_steps = 1;
    return o;
  }
};

/// Translation DOF of all frames as a flat vector, and back.
VecX translations(const State& s) {
  VecX v(3 * s.frame_count());
  for (int i = 0; i < s.frame_count(); ++i) v.segment<3>(3 * i) = s.displacement[i];
  return v;
}
State with_translations(State s, const VecX& v) {
  for (int i = 0; i < s.frame_count(); ++i) s.displacement[i] = v.segment<3>(3 * i);
  return s;
}

TEST_P(FemModelTest, SystemGradientAndHessianMatchFiniteDifferences) {
  const Model model = build_model(fem_cantilever_scene(small_beam()));
  MechanicalSystem system(model);
  State s = make_rest_state(model);
  std::mt19937 rng(4);
  std::normal_distribution<double> normal(0.0, 0.05);
  const Mat3 Q = quat_from_rotation_vector(Vec3(0.3, -1.1, 0.6)).toRotationMatrix();
  for (int i = 0; i < model.frame_count(); ++i)
    s.displacement[i] = Q * model.rest_position[i] - model.rest_position[i] + Vec3(normal(rng), normal(rng), normal(rng));
  const double lf = 1.0;
  const auto total = [&](const VecX& v) {
    system.set_state(with_translations(s, v));
    return system.elastic_energy() + system.external_energy(lf);
  };
  const auto grad = [&](const VecX& v) {
    system.set_state(with_translations(s, v));
    VecX g;
    system.gradient(lf, g);
    VecX t(3 * model.frame_count());
    for (int i = 0; i < model.frame_count(); ++i) t.segment<3>(3 * i) = g.segment<3>(6 * i);
    return t;
  };
  const VecX x = translations(s);
  system.set_state(s);
  VecX g;
  system.gradient(lf, g);
  for (int i = 0; i < model.frame_count(); ++i) EXPECT_EQ(g.segment<3>(6 * i + 3).norm(), 0.0);  // no torque
  EXPECT_LT(test::relative_difference(grad(x), test::fd_gradient(total, x, 1e-6)), test::kFiniteDifferenceTolerance);
  const MatX K = test::dense_stiffness(model, s, lf);
  MatX Kt(3 * model.frame_count(), 3 * model.frame_count());
  for (int i = 0; i < model.frame_count(); ++i)
    for (int j = 0; j < model.frame_count(); ++j) Kt.block<3, 3>(3 * i, 3 * j) = K.block<3, 3>(6 * i, 6 * j);
  EXPECT_LT(test::relative_difference(Kt, test::fd_jacobian(grad, x, 1e-6)), test::kFiniteDifferenceTolerance);
  // Matrix-free product and diagonal blocks agree with the assembled matrix.
  system.set_state(s);
  VecX dx = VecX::Random(model.dof_count()), y;
  system.apply_stiffness(lf, GeometricStiffness::Symmetric, dx, y);
  EXPECT_LT((y - K * dx).norm(), 1e-12 * (K * dx).norm());
}

TEST_P(FemModelTest, RotationsAreLockedAndDofsCountThreePerNode) {
  const Model model = build_model(fem_cantilever_scene(small_beam()));
  const MechanicalSystem system(model);
  const int nodes = 4 * 2 * 3;
  EXPECT_EQ(model.frame_count(), nodes);
  EXPECT_EQ(model.reported_dof_count(), 3 * nodes);
  for (int i = 0; i < model.frame_count(); ++i) {
    EXPECT_TRUE(model.rotation_locked(i));
    for (int d = 3; d < 6; ++d) EXPECT_TRUE(system.prescribed()[6 * i + d]);
  }
  double mass = 0.0;
  for (const FrameInertia& fi : model.frame_inertia) {
    mass += fi.mass;
    EXPECT_EQ(fi.first_moment.norm(), 0.0);
  }
  EXPECT_NEAR(mass, 5.0, 1e-12);
}

TEST_P(FemModelTest, ClampCarriesTheWeight) {
  FemCantileverOptions o = small_beam();
  o.young = 1e7;  // small deflection
  const RunResult r = run_simulation(build_model(fem_cantilever_scene(o)));
  ASSERT_TRUE(r.report.converged) << r.report.message;
  ASSERT_EQ(r.reactions.size(), 1u);
  EXPECT_NEAR(r.reactions[0].force.z(), 5.0 * 9.81, 1e-8 * 5.0 * 9.81);
  EXPECT_NEAR(r.reactions[0].force.x(), 0.0, 1e-8 * 5.0 * 9.81);
}

/// Affine patch test: boundary nodes of a distorted mesh moved by x = A X + b (a large rotation
/// with a stretch) leave every interior node on the affine map and every element at the same
/// strain, to round-off.
TEST_P(FemModelTest, AffinePatchTestOnADistortedMesh) {
  const ElementKind kind = GetParam().model == "fem_tet" ? ElementKind::Tet4 : ElementKind::Hex8;
  BoxShape box;
  box.min = Vec3(0, 0, 0);
  box.max = Vec3(1, 1.2, 0.8);
  VolumeMesh mesh = grid_mesh(box, {3, 3, 3}, kind);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> jitter(-0.06, 0.06);
  auto on_boundary = [&](const Vec3& x) {
    return ((x - box.min).cwiseAbs().minCoeff() < 1e-12) || ((x - box.max).cwiseAbs().minCoeff() < 1e-12);
  };
  for (Vec3& x : mesh.nodes)
    if (!on_boundary(x)) x += Vec3(jitter(rng), jitter(rng), jitter(rng));
  auto law = std::make_shared<const SaintVenantKirchhoff>(1e4, 0.3);
  Model model;
  const FemFormulation f = GetParam().formulation == "stvk" ? FemFormulation::StVK : FemFormulation::Corotational;
  add_fem_body(model, "patch", box, make_fem_body(mesh, f, law, 1.0));
  const Mat3 Q = quat_from_rotation_vector(Vec3(0.4, 0.2, -0.5)).toRotationMatrix();
  Mat3 G;
  G << 0.05, 0.01, -0.02, 0.0, -0.03, 0.015, 0.02, 0.0, 0.04;
  const Mat3 A = Q * (Mat3::Identity() + G);
  const Vec3 b(0.1, -0.2, 0.3);
  for (int i = 0; i < model.frame_count(); ++i) {
    if (!on_boundary(model.rest_position[i])) continue;
    Constraint c;
    c.kind = ConstraintKind::Translate;
    c.frames = {i};
    c.translation = A * model.rest_position[i] + b - model.rest_position[i];
    model.constraints.push_back(c);
  }
  model.solver.load_steps = 3;
  model.solver.tolerance = 1e-12;
  StaticSolver solver(model);
  State s = make_rest_state(model);
  const SolveReport report = solver.solve(s);
  ASSERT_TRUE(report.converged) << report.message;
  int interior = 0;
  for (int i = 0; i < model.frame_count(); ++i) {
    const Vec3 expected = A * model.rest_position[i] + b;
    EXPECT_LT((frame_position(model, s, i) - expected).norm(), 1e-10) << i;
    interior += !on_boundary(model.rest_position[i]);
  }
  EXPECT_EQ(interior, 8);
  const std::vector<FemElementStress> stresses = fem_element_stresses(model, 0, s);
  for (const FemElementStress& e : stresses) EXPECT_LT((e.F - A).norm(), 1e-10);
  // The surface's von Mises stress (what ParaView and the viewer colour by) is the homogeneous
  // state's at every vertex; for StVK it is the law's at E = (A^T A - I) / 2.
  const double exact = GetParam().formulation == "stvk"
                           ? cauchy_von_mises(A, law->stress(0.5 * (A.transpose() * A - Mat3::Identity())))
                           : cauchy_von_mises(A, stresses[0].stress);
  EXPECT_GT(exact, 1.0);
  FrameRotations r;
  r.update(model, s);
  const VtuData surface = surface_output(model, 0, s, r);
  const PointArray& vm = surface.point_data.at(1);
  ASSERT_EQ(vm.name, "von_mises");
  ASSERT_EQ(vm.values.size(), surface.points.size());
  for (double v : vm.values) EXPECT_NEAR(v, exact, 1e-9 * exact);
}

/// Implicit Euler free fall of an unconstrained FEM body: with lumped node masses every node
/// follows x_n = -g dt^2 n (n + 1) / 2 exactly (no strain arises), and nothing turns.
TEST_P(FemModelTest, FallsFreelyUnderImplicitEuler) {
  std::string yaml = fem_cantilever_yaml(small_beam());
  yaml = yaml.substr(0, yaml.find("constraints:")) + "solver: {kind: implicit_euler, dt: 0.01, steps: 5}\n" +
         "probes:\n  - {name: tip, body: beam, point: [3, 0, 0]}\n";
  const Model model = build_model(load_scene_from_string(yaml, "fall.yaml"));
  const RunResult r = run_simulation(model);
  ASSERT_TRUE(r.report.converged) << r.report.message;
  const double expected = -9.81 * 0.01 * 0.01 * 5 * 6 / 2.0;
  for (int i = 0; i < model.frame_count(); ++i) {
    EXPECT_NEAR(r.state.displacement[i].z(), expected, 1e-10 * std::abs(expected)) << i;
    EXPECT_NEAR(r.state.displacement[i].x(), 0.0, 1e-12);
  }
}

/// The conjugate gradient, assembled and matrix-free, reaches the direct solver's equilibrium.
TEST_P(FemModelTest, ConjugateGradientsAgreeWithTheDirectSolver) {
  FemCantileverOptions o = small_beam();
  o.young = 1e6;
  o.load_steps = 2;
  double reference = 0.0;
  for (const std::string solver : {"ldlt", "cg", "cg_matrix_free"}) {
    o.linear_solver = solver;  // written into the scene text
    const RunResult r = run_simulation(build_model(fem_cantilever_scene(o)));
    ASSERT_TRUE(r.report.converged) << solver << ": " << r.report.message;
    const double tip = test::probe(r, "tip").displacement.z();
    if (solver == "ldlt") reference = tip;
    EXPECT_NEAR(tip, reference, 1e-8 * std::abs(reference)) << solver;
    EXPECT_LT(tip, 0.0);
  }
}

/// Table 1 (AFNOR VPCS traction) with FEM: a 6 m steel cylinder of radius 1 m pulled 3 mm,
/// one face held axially. Linear elements represent the uniform stress exactly, so the lateral
/// displacement at A, B, C is nu * strain * radius = 1.5e-4 m on any mesh of the cylinder
/// (within the finite-strain terms, ~ strain).
TEST_P(FemModelTest, VpcsTractionGivesPoissonTimesStrainTimesRadius) {
  const std::string yaml = std::string("bodies:\n  - name: c\n    model: ") + GetParam().model +
      "\n    formulation: " + GetParam().formulation +
      "\n    geometry: {cylinder: {axis: x, radius: 1, length: 6, origin: [0, 0, 0]}}\n"
      "    mesh: {grid: [6, 4, 4]}\n    material: {law: stvk, young: 2.1e11, poisson: 0.3}\n    density: 7800\n"
      "constraints:\n"
      "  - {body: c, region: {box: {min: [-0.001, -2, -2], max: [0.001, 2, 2]}}, fix: [x]}\n"
      "  - {body: c, region: {sphere: {center: [0, 0, 0], radius: 0.01}}, fix: [y, z]}\n"
      "  - {body: c, region: {sphere: {center: [0, 1, 0], radius: 0.01}}, fix: [z]}\n"
      "  - {body: c, region: {box: {min: [5.999, -2, -2], max: [6.001, 2, 2]}}, translate: [0.003, 0, 0], dofs: [x]}\n"
      "solver: {kind: static, load_steps: 1, tolerance: 1.0e-10}\n"
      "probes:\n  - {name: A, body: c, point: [3, 1, 0]}\n  - {name: B, body: c, point: [3, -1, 0]}\n"
      "  - {name: C, body: c, point: [3, 0, 1]}\n";
  const RunResult r = run_simulation(build_model(load_scene_from_string(yaml, "vpcs.yaml")));
  ASSERT_TRUE(r.report.converged) << r.report.message;
  const double expected = 0.3 * (0.003 / 6.0) * 1.0;
  EXPECT_NEAR(test::probe(r, "A").displacement.y(), -expected, 1e-3 * expected);
  EXPECT_NEAR(test::probe(r, "B").displacement.y(), expected, 1e-3 * expected);
  EXPECT_NEAR(test::probe(r, "C").displacement.z(), -expected, 1e-3 * expected);
}

INSTANTIATE_TEST_SUITE_P(Fem, FemModelTest,
                         testing::Values(Case{"fem_hex", "corotational"}, Case{"fem_tet", "corotational"},
                                         Case{"fem_hex", "stvk"}, Case{"fem_tet", "stvk"}),
                         case_name);

/// A load that crushes corotational elements (their rotation becomes undefined) ends in a
/// reported divergence, never an exception. (StVK has inverted equilibria: it may converge.)
TEST(FemCorotational, CrushingLoadIsAReportedDivergence) {
  for (const std::string kind : {"fem_hex", "fem_tet"}) {
    FemCantileverOptions o;
    o.model = kind;
    o.grid = {3, 1, 2};
    o.length = 3.0;
    o.young = 1.0;
    o.tip_force = -1e9;
    o.load_steps = 1;
    std::string yaml = fem_cantilever_yaml(o);
    yaml.replace(yaml.find("solver: {"), 9, "solver: {max_iterations: 8, ");
    RunResult r;
    ASSERT_NO_THROW(r = run_simulation(build_model(load_scene_from_string(yaml, "crush.yaml")))) << kind;
    EXPECT_FALSE(r.report.converged) << kind;
    EXPECT_FALSE(r.report.message.empty()) << kind;
  }
}

/// Timoshenko deflection of a cantilever under a uniform load q: q L^4 / (8 E I) + q L^2 / (2 k G A).
double timoshenko_uniform_load(double q, double L, double E, double nu, double b, double h) {
  const double I = b * h * h * h / 12.0, G = E / (2 * (1 + nu)), kappa = 10 * (1 + nu) / (12 + 11 * nu);
  return q * std::pow(L, 4) / (8 * E * I) + q * L * L / (2 * kappa * G * b * h);
}

/// The steel cantilever of figures 6-7 (16 x 0.5 x 0.5 m, 31200 kg, E = 200 GPa, nu = 0.3, own
/// weight) converges to beam theory as the hexahedral and tetrahedral grids are refined.
TEST(FemCantilever, ConvergesToBeamTheory) {
  const double L = 16.0, b = 0.5, m = 31200.0, E = 2e11, nu = 0.3, g = 9.81;
  const double analytic = timoshenko_uniform_load(m * g / L, L, E, nu, b, b);
  for (const std::string kind : {"fem_hex", "fem_tet"}) {
    double previous = INFINITY;
    std::vector<double> tips;
    for (int n : {1, 2, 4}) {
      FemCantileverOptions o;
      o.model = kind;
      o.grid = {16 * n, n, n};
      o.width = o.height = b;
      o.mass = m;
      o.young = E;
      o.poisson = nu;
      o.load_steps = 1;
      const RunResult r = run_simulation(build_model(fem_cantilever_scene(o)));
      ASSERT_TRUE(r.report.converged) << r.report.message;
      const double tip = -test::probe(r, "tip").displacement.z();
      const double error = std::abs(tip - analytic) / analytic;
      std::cout << kind << " " << 16 * n << "x" << n << "x" << n << ": tip " << tip << " m, beam theory " << analytic
                << " m, error " << 100 * error << " %\n";
      EXPECT_LT(error, previous) << kind << " " << n;
      EXPECT_LT(tip, analytic * 1.01) << "FEM in displacement is stiff: it does not overshoot";
      previous = error;
      tips.push_back(tip);
    }
    // Fully integrated trilinear hexahedra and linear tetrahedra lock in bending (measured:
    // hexes 63, 30, 10 % stiff; tets 88, 65, 33 %). Hexes are near their asymptotic O(h^2)
    // rate: the error falls by more than 2.5 at the last halving, and Richardson's
    // extrapolation of the two finest grids lies within 5 % of beam theory.
    if (kind == "fem_hex") {
      EXPECT_GT((analytic - tips[1]) / (analytic - tips[2]), 2.5);
      const double extrapolated = tips[2] + (tips[2] - tips[1]) / 3.0;
      EXPECT_LT(std::abs(extrapolated - analytic) / analytic, 0.05);
    } else {
      EXPECT_GT((analytic - tips[1]) / (analytic - tips[2]), 1.8);
      EXPECT_LT(previous, 0.35);
    }
  }
}

/// A gmsh file next to the scene, in millimetres: one unit-cube hexahedron (format 4.1).
TEST(FemScene, LoadsAMeshFileRelativeToTheSceneInItsUnit) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "fascia_test_fem_scene";
  fs::create_directories(dir);
  const std::string msh = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 8 1 8\n3 1 0 8\n1\n2\n3\n4\n5\n6\n7\n8\n"
                          "0 0 0\n10 0 0\n10 10 0\n0 10 0\n0 0 10\n10 0 10\n10 10 10\n0 10 10\n$EndNodes\n"
                          "$Elements\n1 1 1 1\n3 1 5 1\n1 1 2 3 4 5 6 7 8\n$EndElements\n";
  std::ofstream(dir / "cube.msh") << msh;
  std::ofstream(dir / "broken.msh") << replaced_once(msh, "10 10 10", "10 ten 10");
  const std::string scene =
      "gravity: [0, 0, -9.81]\nbodies:\n  - name: cube\n    model: fem_hex\n    mesh: {file: MESH, unit: mm}\n"
      "    material: {young: 1.0e6, poisson: 0.3}\n    density: 1000\n"
      "constraints:\n  - {body: cube, region: {box: {min: [-1, -1, -1], max: [1, 1, 0]}}, fix: all}\n"
      "probes:\n  - {name: top, body: cube, point: [0.005, 0.005, 0.01]}\n";
  std::ofstream(dir / "good.yaml") << replaced_once(scene, "MESH", "cube.msh");
  std::ofstream(dir / "bad.yaml") << replaced_once(scene, "MESH", "broken.msh");
  const Model model = build_model(load_scene((dir / "good.yaml").string()));
  ASSERT_TRUE(model.bodies[0].fem);
  EXPECT_EQ(model.frame_count(), 8);
  double mass = 0.0;
  for (const FrameInertia& fi : model.frame_inertia) mass += fi.mass;
  EXPECT_NEAR(mass, 1000 * 1e-6, 1e-18);  // 1 cm^3 of water
  const RunResult r = run_simulation(model);
  ASSERT_TRUE(r.report.converged);
  EXPECT_LT(test::probe(r, "top").displacement.z(), 0.0);
  EXPECT_NEAR(r.reactions[0].force.z(), 1e-3 * 9.81, 1e-12);
  try {
    build_model(load_scene((dir / "bad.yaml").string()));
    ADD_FAILURE() << "no error";
  } catch (const SceneError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("bad.yaml:5: bodies[0].mesh.file: "), std::string::npos) << what;
    EXPECT_NE(what.find("broken.msh:21: y must be a finite number, got 'ten'"), std::string::npos) << what;
  }
}

TEST(FemScene, ErrorsNameTheKey) {
  const auto error_of = [](const std::string& yaml) {
    try {
      build_model(load_scene_from_string(yaml, "s.yaml"));
    } catch (const SceneError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string head = "bodies:\n  - name: b\n    model: fem_hex\n";
  const std::string tail = "    material: {law: stvk, young: 1000, poisson: 0.3}\n    mass: 1\n";
  EXPECT_EQ(error_of(head + "    geometry: {box: {min: [0, 0, 0], max: [1, 1, 1]}}\n    mesh: {grid: [2, 2]}\n" + tail),
            "s.yaml:5: bodies[0].mesh.grid: expected 3 element counts [nx, ny, nz], got 2");
  EXPECT_EQ(error_of(head + "    geometry: {box: {min: [0, 0, 0], max: [1, 1, 1]}}\n    mesh: {grid: [2, 2, 2]}\n"
                            "    frames: {grid: [2, 2, 2]}\n" + tail),
            "s.yaml:6: bodies[0].frames: not used by model fem_hex (an FEM body is given by its mesh)");
  EXPECT_EQ(error_of(head + "    mesh: {file: none.msh}\n" + tail),
            "s.yaml:4: bodies[0].mesh.file: none.msh: cannot open the mesh file");
  EXPECT_EQ(error_of(head + "    geometry: {box: {min: [0, 0, 0], max: [1, 1, 1]}}\n    mesh: {file: none.msh}\n" + tail),
            "s.yaml:4: bodies[0].geometry: a mesh file gives the body's shape");
  EXPECT_EQ(error_of(head + "    geometry: {box: {min: [0, 0, 0], max: [1, 1, 1]}}\n    mesh: {grid: [2, 2, 2]}\n"
                            "    formulation: linear\n" + tail)
                .substr(0, 40),
            "s.yaml:6: bodies[0].formulation: unknown");
  EXPECT_EQ(error_of(head + "    geometry: {box: {min: [0, 0, 0], max: [1, 1, 1]}}\n    mesh: {grid: [2, 2, 2]}\n" + tail +
                     "probes:\n  - {name: p, body: b, point: [2, 0, 0]}\n")
                .substr(0, 48),
            "s.yaml:9: probes[0]: body 'b': point (2, 0, 0) l");
}

}  // namespace
}  // namespace fascia
