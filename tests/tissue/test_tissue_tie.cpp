// The penalty tie of a tissue to its organs (coupling: penalty, builders/tissue_interface.hpp),
// through the user's path (a scene, default settings, the static solver), against exact answers:
// a stack organ / tissue / organ of one material pulled along z with free sides is a homogeneous
// uniaxial state, and of three materials with nu = 0 a series of springs. The shared-frames
// coupling of the paper gives 40 to 60 % of these forces (docs/validation.md, "Coupling").

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "fascia/forces/frame_kinematics.hpp"
#include "fascia/solve/mechanical_system.hpp"
#include "solve/solve_test_support.hpp"

namespace fascia::test {
namespace {

std::string read_example(const std::string& name) {
  std::ifstream in(std::string(FASCIA_SOURCE_DIR) + "/examples/" + name + ".yaml");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

struct StackOptions {
  std::string element = "fem_hex";
  double organ_young = 1.0e4, tissue_young = 1.0e4, poisson = 0.3;
  double frame_radius = 0.2;
  std::string coupling = "penalty";
  std::string extra_tissue_keys;  ///< more keys of the tissue, "    key: value\n" lines
  double pull = 1.5e-3;           ///< top face displacement along z (m)
};

/// Lower organ on z in [0, 0.5], tissue on [0.5, 1], upper organ on [1, 1.5], 1 x 1 m across;
/// bottom face fix z, planes x = 0 and y = 0 symmetry, top face pulled along z, sides free.
std::string stack_yaml(const StackOptions& o) {
  std::ostringstream s;
  s.precision(17);
  const std::string organ_material = "{young: " + std::to_string(o.organ_young) + ", poisson: " + std::to_string(o.poisson) + "}";
  s << "bodies:\n"
    << "  - {name: lower, model: " << o.element << ", geometry: {box: {min: [0, 0, 0], max: [1, 1, 0.5]}},\n"
    << "     mesh: {grid: [4, 4, 2]}, material: " << organ_material << ", density: 1000}\n"
    << "  - {name: upper, model: " << o.element << ", geometry: {box: {min: [0, 0, 1.0], max: [1, 1, 1.5]}},\n"
    << "     mesh: {grid: [4, 4, 2]}, material: " << organ_material << ", density: 1000}\n"
    << "  - name: tissue\n"
    << "    model: tissue\n"
    << "    region: {box: {min: [0, 0, 0.5], max: [1, 1, 1.0]}}\n"
    << "    frames: {poisson_radius: " << o.frame_radius << ", seed: 7}\n"
    << "    material: {young: " << o.tissue_young << ", poisson: " << o.poisson << "}\n"
    << "    density: 1000\n"
    << "    coupling: " << o.coupling << "\n"
    << o.extra_tissue_keys
    << "constraints:\n"
    << "  - {body: lower, region: {box: {min: [-1, -1, -0.001], max: [2, 2, 0.001]}}, fix: [z]}\n";
  for (const char* body : {"lower", "upper"})
    s << "  - {body: " << body << ", region: {box: {min: [-0.001, -1, -1], max: [0.001, 2, 2]}}, fix: [x]}\n"
      << "  - {body: " << body << ", region: {box: {min: [-1, -0.001, -1], max: [2, 0.001, 2]}}, fix: [y]}\n";
  s << "  - {body: upper, region: {box: {min: [-1, -1, 1.499], max: [2, 2, 1.501]}}, translate: [0, 0, " << o.pull
    << "], dofs: [z]}\n"
    << "probes:\n";
  for (double x : {0.1, 0.5, 0.9})
    for (double y : {0.1, 0.5, 0.9}) s << "  - {name: face_" << x << "_" << y << ", body: upper, point: [" << x << ", " << y << ", 1.0]}\n";
  s << "  - {name: tissue_inside, body: tissue, point: [0.5, 0.5, 0.95]}\n"
    << "solver: {kind: static}\n";
  return s.str();
}

struct StackResult {
  RunResult run;
  double force = 0.0;    ///< reaction on the pulled face (N)
  double lateral = 0.0;  ///< largest reaction on a symmetry plane (N)
};

StackResult run_stack(const StackOptions& o) {
  StackResult r;
  r.run = run_simulation(model_from_yaml(stack_yaml(o), "stack.yaml"));
  EXPECT_TRUE(r.run.report.converged) << r.run.report.message;
  if (r.run.reactions.empty()) return r;
  r.force = r.run.reactions.back().force.z();
  for (std::size_t k = 1; k + 1 < r.run.reactions.size(); ++k)
    r.lateral = std::max(r.lateral, r.run.reactions[k].force.cwiseAbs().maxCoeff());
  return r;
}

/// Series springs: the force of a pull `pull` across layers (length, Young's modulus), area 1.
double series_force(double pull, std::initializer_list<std::pair<double, double>> layers) {
  double compliance = 0.0;
  for (const auto& [length, young] : layers) compliance += length / young;
  return pull / compliance;
}

TEST(TissueTie, OneMaterialStackCarriesTheUniaxialForce) {
  // E A strain = 1e4 * 1 * 1e-3 = 10 N; shared frames: 5.5 N.
  const StackOptions o;
  const StackResult r = run_stack(o);
  const double exact = o.organ_young * o.pull / 1.5;
  std::printf("[ tie ] hex stack, one material: force %.6f N (exact %.6f, error %.2e), lateral reactions %.2e N\n", r.force,
              exact, r.force / exact - 1.0, r.lateral);
  EXPECT_NEAR(r.force, exact, 1e-3 * exact);
  EXPECT_LT(r.lateral, 1e-3 * exact);
  // The tissue follows the organ's face: u_z = strain * z uniform across the face, within 0.5 %.
  for (const ProbeResult& p : r.run.probes) {
    const double z = p.name == "tissue_inside" ? 0.95 : 1.0;
    EXPECT_NEAR(p.displacement.z(), o.pull / 1.5 * z, 5e-3 * o.pull / 1.5 * z) << p.name;
  }
}

TEST(TissueTie, TetStackOfThreeMaterialsIsASeriesOfSprings) {
  StackOptions o;
  o.element = "fem_tet";
  o.poisson = 0.0;  // no lateral contraction: each layer is a bar, the stack three springs in series
  o.tissue_young = 2.0e3;
  const StackResult r = run_stack(o);
  const double exact = series_force(o.pull, {{0.5, o.organ_young}, {0.5, o.tissue_young}, {0.5, o.organ_young}});
  std::printf("[ tie ] tet stack, E = 1e4 / 2e3 / 1e4, nu = 0: force %.6f N (series springs %.6f, error %.2e)\n", r.force,
              exact, r.force / exact - 1.0);
  EXPECT_NEAR(r.force, exact, 2e-3 * exact);
  EXPECT_LT(r.lateral, 1e-3 * exact);
}

TEST(TissueTie, ThePenaltysErrorFallsAsOneOverItsFactor) {
  // The tie adds a compliance r / (kappa M) per unit area and interface: the stack's force error
  // is first order in 1 / kappa. Measured: 1.9e-2, 1.7e-3 at kappa = 10, 100.
  double error[2];
  int k = 0;
  for (double kappa : {10.0, 100.0}) {
    StackOptions o;
    o.extra_tissue_keys = "    penalty_factor: " + std::to_string(kappa) + "\n";
    const double exact = o.organ_young * o.pull / 1.5;
    error[k] = std::abs(run_stack(o).force / exact - 1.0);
    std::printf("[ tie ] penalty factor %g: force error %.3e\n", kappa, error[k]);
    ++k;
  }
  EXPECT_LT(error[1], 0.15 * error[0]);
  EXPECT_GT(error[1], 0.05 * error[0]);
}

TEST(TissueTie, TheGaugeStabilisationDoesNotChangeTheForce) {
  double force[2];
  int k = 0;
  for (const char* factor : {"1.0e-7", "1.0e-3"}) {
    StackOptions o;
    o.extra_tissue_keys = std::string("    gauge_stabilization: ") + factor + "\n";
    force[k++] = run_stack(o).force;
  }
  std::printf("[ tie ] gauge stabilisation 1e-7 / 1e-3: force %.9f / %.9f N\n", force[0], force[1]);
  EXPECT_NEAR(force[0], force[1], 1e-6 * force[1]);
}

TEST(TissueTie, InterfaceCoversBothFacesAndRestAndRigidMotionsGiveNoForce) {
  const Model model = model_from_yaml(stack_yaml(StackOptions{}), "stack.yaml");
  ASSERT_EQ(model.interfaces.size(), 1u);
  double area[2] = {0.0, 0.0};
  const TissueInterface& in = model.interfaces[0];
  for (int q = 0; q < in.size(); ++q) area[in.organ[static_cast<std::size_t>(q)]] += in.area[static_cast<std::size_t>(q)];
  EXPECT_NEAR(area[0], 1.0, 1e-12);  // the lower block's top face
  EXPECT_NEAR(area[1], 1.0, 1e-12);  // the upper block's bottom face

  MechanicalSystem system(model);
  VecX g;
  system.set_state(make_rest_state(model));
  system.gradient(1.0, g);
  EXPECT_LT(g.cwiseAbs().maxCoeff(), 1e-12);

  const Mat3 Q = Eigen::AngleAxisd(2.0, Vec3(1, 2, -1).normalized()).toRotationMatrix();
  const Vec3 t(3.0, -1.0, 2.0);
  State state = make_rest_state(model);
  for (int i = 0; i < model.frame_count(); ++i) {
    const Vec3& x = model.rest_position[static_cast<std::size_t>(i)];
    state.displacement[static_cast<std::size_t>(i)] = Q * x + t - x;
    state.orientation[static_cast<std::size_t>(i)] = (Quat(Q) * model.rest_orientation[static_cast<std::size_t>(i)]).normalized();
  }
  system.set_state(state);
  system.gradient(1.0, g);
  std::printf("[ tie ] rigid motion (turn 2 rad): |force|_inf = %.2e N\n", g.cwiseAbs().maxCoeff());
  EXPECT_LT(g.cwiseAbs().maxCoeff(), 1e-9 * 10.0);
}

TEST(TissueTie, TheHangingBlockExampleIsWithinTenPercentOfCalculix) {
  // examples/tissue_hanging_block.yaml at its default resolution against CalculiX on one
  // conforming C3D20R mesh of the column (scripts/calculix_hanging_block.py, 12181 nodes):
  // u_z = -2.4759 mm at the probe. Measured: -2.278 mm (8.0 % stiff; 1.1 % at r = 0.08,
  // docs/validation.md "Coupling"); shared frames: -5.37 mm.
  const RunResult r = run_simulation(model_from_yaml(read_example("tissue_hanging_block"), "tissue_hanging_block.yaml"));
  ASSERT_TRUE(r.report.converged) << r.report.message;
  const double calculix = -2.4759e-3, sag = probe(r, "bottom").displacement.z();
  std::printf("[ tie ] hanging block: u_z %.4e m, CalculiX %.4e m (%+.2f %%)\n", sag, calculix, 100.0 * (sag / calculix - 1.0));
  EXPECT_NEAR(sag, calculix, 0.1 * std::abs(calculix));
}

TEST(TissueTie, SharedFramesStayAnOptionWithTheirKnownError) {
  // The paper's coupling, kept as `coupling: shared_frames`: measured 5.50 N of the 10 N.
  StackOptions o;
  o.coupling = "shared_frames";
  const StackResult r = run_stack(o);
  std::printf("[ tie ] shared frames: force %.4f N of 10 N\n", r.force);
  EXPECT_LT(r.force, 0.8 * 10.0);
}

}  // namespace
}  // namespace fascia::test
