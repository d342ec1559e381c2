// The potentials (assembly/potential.hpp) one by one, and the MechanicalSystem as their sum, on
// example scenes that hold every kind of term: FEM blocks bound by a tissue (with its gauge
// stabilisation), a shell, a frame body with Poisson modes and point loads, pressure on a frame
// body. Each term's gradient is the central finite difference of its energy, its Hessian (mode
// Full, the exact derivative under left increments) that of its gradient; its matrix-free product
// and diagonal blocks equal its assembled Hessian; the system's energy, gradient and stiffness are
// the sums of the terms', threaded or not; the energies summary.json reports add up to the
// potential the solver minimises.

#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <set>

#include "fascia/forces/frame_kinematics.hpp"
#include "fascia/potentials/potential_list.hpp"
#include "fascia/scene/scene_loader.hpp"
#include "fascia/builders/build_model.hpp"
#include "fascia/sim/simulation.hpp"
#include "fascia/solve/mechanical_system.hpp"
#include "util/random_model.hpp"
#include "util/tolerance.hpp"

namespace fascia::test {
namespace {

namespace fs = std::filesystem;

Model example_model(const std::string& name) {
  return build_model(load_scene((fs::path(FASCIA_SOURCE_DIR) / "examples" / (name + ".yaml")).string()));
}

/// The example with a grab spring on every body (Model::grabs, as an interactive session adds
/// them): each pulls the body's first surface point towards a target off its rest position.
Model example_model_with_grabs(const std::string& name) {
  Model model = example_model(name);
  for (std::size_t b = 0; b < model.bodies.size(); ++b) {
    const Body& body = model.bodies[b];
    if (body.surface_skin.size() == 0) continue;
    append_point(body.surface_skin, 0, model.grabs.points);
    model.grabs.target.push_back(body.surface_skin.rest_position[0] + 0.01 * body.characteristic_length * Vec3(1.0, -2.0, 1.5));
    model.grabs.stiffness.push_back(1e3);
  }
  return model;
}

/// A state near rest (strains of a few percent, rotations of a few degrees): every term is
/// active, and away from equilibrium the geometric terms matter.
State moved_state(const Model& model) {
  Vec3 lo = model.rest_position.front(), hi = lo;
  for (const Vec3& x : model.rest_position) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  std::mt19937 rng(7);
  return random_state(model, rng, 0.005 * (hi - lo).norm(), 0.05);
}

double energy_of(const Potential& p, const Model& model, const State& s, double lf) {
  FrameRotations r;
  r.update(model, s);
  double e = 0.0;
  PotentialRequest rq;
  rq.energy = &e;
  p.evaluate({model, s, r, lf}, rq, *p.make_workspace());
  return e;
}

VecX gradient_of(const Potential& p, const Model& model, const State& s, double lf) {
  FrameRotations r;
  r.update(model, s);
  VecX g = VecX::Zero(model.dof_count());
  PotentialRequest rq;
  rq.gradient = &g;
  p.evaluate({model, s, r, lf}, rq, *p.make_workspace());
  return g;
}

/// The DOF of the frames a potential acts on (those its gradient or Hessian diagonal touches), a sample.
std::vector<int> sample_dofs(const VecX& g, const std::vector<Mat6>& diagonal, int count) {
  std::vector<int> touched;
  for (int k = 0; k < g.size(); ++k)
    if (g[k] != 0.0 || diagonal[k / 6].col(k % 6).squaredNorm() > 0.0) touched.push_back(k);
  std::mt19937 rng(11);
  std::shuffle(touched.begin(), touched.end(), rng);
  if (static_cast<int>(touched.size()) > count) touched.resize(count);
  return touched;
}

BlockSparseMatrix assembled_hessian(const Potential& p, const Model& model, const State& s, const FrameRotations& r,
                                    const AssemblyPattern& pattern, double lf, GeometricStiffness mode) {
  BlockSparseMatrix K = pattern.matrix;
  K.set_zero();
  PotentialRequest rq;
  rq.hessian = &K;
  rq.pattern = &pattern;
  rq.geometric = mode;
  p.evaluate({model, s, r, lf}, rq, *p.make_workspace());
  return K;
}

/// Column j of a block-sparse matrix.
VecX column(const BlockSparseMatrix& K, int j) {
  VecX e = VecX::Zero(6 * K.frame_count()), y;
  e[j] = 1.0;
  K.multiply(e, y);
  return y;
}

double largest_entry(const BlockSparseMatrix& K) {
  double m = 0.0;
  for (int k = 0; k < K.block_count(); ++k) m = std::max(m, K.block(k).cwiseAbs().maxCoeff());
  return m;
}

/// An example's model, its reference potentials on their pattern, and a moved state.
class PotentialsOfExample : public ::testing::TestWithParam<const char*> {
 protected:
  void SetUp() override { r.update(model, s); }

  const Model model = example_model_with_grabs(GetParam());
  PotentialList potentials = make_potentials(model, false);
  const AssemblyPattern pattern = assemble_pattern(model, potentials);
  const State s = moved_state(model);
  FrameRotations r;
};

TEST_P(PotentialsOfExample, EachTermsDerivativesMatchFiniteDifferences) {
  const double lf = 0.7, h = 1e-6;
  for (const auto& p : potentials) {
    SCOPED_TRACE(std::string(p->name()) + " of body " + std::to_string(p->body()));
    const VecX g = gradient_of(*p, model, s, lf);
    const BlockSparseMatrix H = assembled_hessian(*p, model, s, r, pattern, lf, GeometricStiffness::Full);
    const std::vector<int> dofs = sample_dofs(g, H.diagonal_blocks(), 24);
    ASSERT_FALSE(dofs.empty()) << "the term touches no DOF";
    const double gscale = g.cwiseAbs().maxCoeff(), hscale = largest_entry(H);
    for (int j : dofs) {
      const double fd = (energy_of(*p, model, perturbed(s, j, h), lf) - energy_of(*p, model, perturbed(s, j, -h), lf)) / (2 * h);
      EXPECT_NEAR(g[j], fd, 1e-5 * gscale + 1e-12) << "gradient, DOF " << j;
      const VecX fd_column = (gradient_of(*p, model, perturbed(s, j, h), lf) - gradient_of(*p, model, perturbed(s, j, -h), lf)) / (2 * h);
      EXPECT_LT((column(H, j) - fd_column).cwiseAbs().maxCoeff(), 1e-5 * hscale + 1e-12) << "Hessian column " << j;
    }
  }
}

TEST_P(PotentialsOfExample, EachTermsMatrixFreeProductAndDiagonalEqualItsAssembledHessian) {
  const VecX x = VecX::Random(model.dof_count());
  for (const auto& p : potentials)
    for (GeometricStiffness mode : {GeometricStiffness::Off, GeometricStiffness::Symmetric}) {
      SCOPED_TRACE(std::string(p->name()) + " of body " + std::to_string(p->body()));
      const BlockSparseMatrix H = assembled_hessian(*p, model, s, r, pattern, 0.7, mode);
      VecX y = VecX::Zero(model.dof_count()), Hx;
      p->apply_hessian({model, s, r, 0.7}, mode, x, y, *p->make_workspace());
      H.multiply(x, Hx);
      EXPECT_LE((y - Hx).norm(), 1e-12 * std::max(Hx.norm(), 1e-300));
      std::vector<Mat6> blocks(model.frame_count(), Mat6::Zero());
      p->add_hessian_diagonal({model, s, r, 0.7}, mode, blocks, *p->make_workspace());
      const std::vector<Mat6> assembled = H.diagonal_blocks();
      const double scale = std::max(largest_entry(H), 1e-300);
      for (int i = 0; i < model.frame_count(); ++i)
        EXPECT_LE((blocks[i] - assembled[i]).cwiseAbs().maxCoeff(), 1e-12 * scale) << "frame " << i;
    }
}

TEST_P(PotentialsOfExample, TheSystemIsTheSumOfItsTermsThreadedOrNot) {
  MechanicalSystem reference(model, false), threaded(model, true);
  reference.set_state(s);
  threaded.set_state(s);
  const double lf = 0.7;
  double sum = 0.0;
  for (const PotentialEnergy& e : reference.energies(lf)) sum += e.energy;
  VecX g_ref, g_thr;
  const double pi_ref = reference.gradient_and_stiffness(lf, g_ref, nullptr, GeometricStiffness::Symmetric);
  const double pi_thr = threaded.gradient_and_stiffness(lf, g_thr, nullptr, GeometricStiffness::Symmetric);
  EXPECT_NEAR(pi_ref, sum, 1e-13 * std::abs(sum));
  EXPECT_NEAR(pi_thr, pi_ref, 1e-12 * std::abs(pi_ref));
  EXPECT_NEAR(reference.elastic_energy() + reference.external_energy(lf), pi_ref, 1e-13 * std::abs(pi_ref));
  EXPECT_LE((g_thr - g_ref).norm(), 1e-12 * g_ref.norm());
  VecX g_sum = VecX::Zero(model.dof_count());
  for (const auto& p : reference.potentials()) g_sum += gradient_of(*p, model, s, lf);
  EXPECT_LE((g_sum - g_ref).norm(), 1e-13 * g_ref.norm());
  const BlockSparseMatrix& K_ref = reference.stiffness();
  const BlockSparseMatrix& K_thr = threaded.stiffness();
  ASSERT_EQ(K_ref.block_count(), K_thr.block_count());
  double worst = 0.0;
  for (int k = 0; k < K_ref.block_count(); ++k) worst = std::max(worst, (K_thr.block(k) - K_ref.block(k)).cwiseAbs().maxCoeff());
  EXPECT_LE(worst, 1e-12 * largest_entry(K_ref));
}

INSTANTIATE_TEST_SUITE_P(Examples, PotentialsOfExample,
                         ::testing::Values("tissue_hanging_block", "shell_plate", "cantilever", "pressure_indentation", "liver_ligament"));

TEST(Potentials, TheExamplesHoldEveryKindOfTerm) {
  std::set<std::string> names;
  for (const char* scene : {"tissue_hanging_block", "shell_plate", "cantilever", "pressure_indentation"}) {
    const Model model = example_model_with_grabs(scene);
    for (const auto& p : make_potentials(model, false)) names.insert(std::string(p->name()));
  }
  EXPECT_EQ(names, (std::set<std::string>{"external_loads", "fem_elasticity", "frame_elasticity", "gauge_stabilization",
                                          "grab_springs", "interface_penalty", "shell_elasticity"}));
}

TEST(Potentials, ReportedEnergiesAddUpToTheTotalNewtonMinimises) {
  // The coupled scene: two FEM blocks bound by a tissue, hanging under gravity.
  const Model model = example_model("tissue_hanging_block");
  const RunResult run = run_simulation(model);
  ASSERT_EQ(run.status, RunStatus::Converged);
  MechanicalSystem solver_system(model, true);  // as the static solver builds it
  solver_system.set_state(run.state);
  VecX g;
  const double minimised = solver_system.gradient(run.energy_load_factor, g);
  EXPECT_DOUBLE_EQ(run.energy_load_factor, 1.0);
  EXPECT_NEAR(run.total_potential_energy, minimised, 1e-12 * std::abs(minimised));
  EXPECT_NEAR(run.elastic_energy + run.external_energy, run.total_potential_energy, 1e-14 * std::abs(minimised));
  double sum = 0.0;
  std::multiset<std::string> terms;
  for (const PotentialEnergy& e : run.potential_energies) {
    sum += e.energy;
    terms.insert(std::string(e.name) + (e.body >= 0 ? ":" + model.bodies[e.body].name : ""));
    if (e.part == EnergyPart::Internal) {
      EXPECT_GE(e.energy, 0.0) << e.name;
    }
    if (e.body >= 0 && model.bodies[e.body].name != "upper") {
      EXPECT_GT(e.energy, 0.0) << e.name;  // the hanging parts are strained; the upper block is fixed
    }
  }
  EXPECT_NEAR(sum, run.total_potential_energy, 1e-14 * std::abs(sum));
  EXPECT_EQ(terms.count("external_loads"), 1u);
  EXPECT_EQ(terms.count("fem_elasticity:upper"), 1u);
  EXPECT_EQ(terms.count("fem_elasticity:lower"), 1u);
  EXPECT_EQ(terms.count("frame_elasticity:tissue"), 1u);
  // The static equilibrium of a linear-ish problem under dead loads: the external potential is
  // minus twice the elastic energy (Clapeyron), to the nonlinearity of a 1e-3 strain.
  EXPECT_NEAR(run.external_energy, -2.0 * run.elastic_energy, 2e-2 * run.elastic_energy);
}

TEST(AssemblyPattern, BlocksOfEveryStencilPairAndAClearErrorForUndeclaredStencils) {
  PatternBuilder builder(5);
  StencilTable a;
  const std::vector<int> s0 = {0, 3}, s1 = {4, 1, 3};
  a.add(s0.begin(), s0.end());
  a.add(s1.begin(), s1.end());
  builder.declare({StencilKind::Elements, 2}, [&] { return a; });
  int calls = 0;
  builder.declare({StencilKind::Elements, 2}, [&] { ++calls; return StencilTable{}; });  // shared: not called
  EXPECT_EQ(calls, 0);
  const AssemblyPattern p = builder.build();
  // Diagonal 5, pairs (0,3), (1,3), (1,4), (3,4) both ways: 13 blocks.
  EXPECT_EQ(p.matrix.block_count(), 13);
  const StencilBlocks& b = p.blocks({StencilKind::Elements, 2});
  for (int s = 0; s < a.size(); ++s) {
    const int n = a.frames_of(s);
    for (int k = 0; k < n; ++k)
      for (int l = 0; l < n; ++l)
        EXPECT_EQ(b.of(s)[k * n + l], p.matrix.block_index(a.frame[a.offset[s] + k], a.frame[a.offset[s] + l]));
  }
  EXPECT_EQ(p.matrix.block_index(0, 1), -1);
  try {
    p.blocks({StencilKind::IntegrationPoints, 2});
    ADD_FAILURE() << "no error";
  } catch (const std::logic_error& e) {
    EXPECT_STREQ(e.what(), "assembly pattern: no stencils were declared for the integration points of body 2");
  }
  StencilTable bad;
  const std::vector<int> out_of_range = {1, 5};
  bad.add(out_of_range.begin(), out_of_range.end());
  EXPECT_THROW(builder.declare({StencilKind::Elements, 0}, [&] { return bad; }), std::logic_error);
}

}  // namespace
}  // namespace fascia::test
