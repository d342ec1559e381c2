/// The threaded kernel (forces/parallel_elasticity.hpp) against the reference path
/// (forces/frame_elasticity.hpp): energy, gradient, assembled Hessian in every geometric mode,
/// matrix-free product and block diagonal, on random tables and on a shape-function beam;
/// identical bits whatever the thread count; no allocation once warm.

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <new>
#include <random>

#include "fascia/builders/build_model.hpp"
#include "fascia/forces/elastic_tables.hpp"
#include "fascia/forces/gauge_stabilization.hpp"
#include "fascia/forces/parallel_elasticity.hpp"
#include "fascia/potentials/potential_list.hpp"
#include "fascia/scene/scene_loader.hpp"
#include "fascia/validate/benchmark_scenes.hpp"
#include "fascia/solve/implicit_euler.hpp"
#include "fascia/solve/mechanical_system.hpp"
#include "util/random_model.hpp"
#include "util/tolerance.hpp"

namespace {
std::atomic<long> g_allocations{0};
std::atomic<bool> g_counting{false};
}  // namespace

void* operator new(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
// The nothrow form too (std::stable_sort's buffer): under ASan the default one does not call the
// replacement above, and its block then reached the free() below (alloc-dealloc-mismatch).
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(n ? n : 1);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }

namespace fascia {
namespace {

using test::relative_difference;

constexpr double kAgreement = 1e-12;  // same arithmetic, other summation order

struct Evaluation {
  double energy = 0.0;
  VecX gradient, magnitude;
  MatX hessian;
};

Evaluation reference(const Model& model, const State& state, const FrameRotations& r, GeometricStiffness mode) {
  const AssemblyPattern pattern = build_assembly_pattern(model);
  BlockSparseMatrix K = pattern.matrix;
  K.set_zero();
  Evaluation out;
  out.gradient = VecX::Zero(model.dof_count());
  out.magnitude = VecX::Zero(model.dof_count());
  PotentialRequest rq{&out.energy, &out.gradient, &out.magnitude, &K, &pattern, mode};
  evaluate_elasticity(model, state, r, rq);
  rq.gradient_magnitude = nullptr;  // the stabilisation adds no magnitude
  evaluate_gauge_stabilization(model, state, r, rq);
  SparseMatrix S;
  K.to_sparse(S);
  out.hessian = MatX(S);
  return out;
}

Evaluation threaded(const Model& model, const FrameRotations& r, GeometricStiffness mode) {
  const AssemblyPattern pattern = build_assembly_pattern(model);
  const ParallelElasticity kernel(model, pattern);
  ElasticWorkspace work = kernel.make_workspace();
  BlockSparseMatrix K = pattern.matrix;
  K.set_zero();
  Evaluation out;
  out.gradient = VecX::Zero(model.dof_count());
  out.magnitude = VecX::Zero(model.dof_count());
  PotentialRequest rq{&out.energy, &out.gradient, &out.magnitude, &K, &pattern, mode};
  kernel.evaluate(r, rq, work);
  SparseMatrix S;
  K.to_sparse(S);
  out.hessian = MatX(S);
  return out;
}

void expect_same_physics(const Model& model, const State& state) {
  FrameRotations r;
  r.update(model, state);
  for (GeometricStiffness mode : {GeometricStiffness::Off, GeometricStiffness::Symmetric, GeometricStiffness::Full}) {
    const Evaluation a = reference(model, state, r, mode), b = threaded(model, r, mode);
    EXPECT_NEAR(a.energy, b.energy, kAgreement * std::abs(a.energy));
    EXPECT_LT(relative_difference(a.gradient, b.gradient), kAgreement);
    EXPECT_LT(relative_difference(a.magnitude, b.magnitude), kAgreement);
    EXPECT_LT(relative_difference(a.hessian, b.hessian), kAgreement) << "mode " << static_cast<int>(mode);
  }
  const AssemblyPattern pattern = build_assembly_pattern(model);
  const ParallelElasticity kernel(model, pattern);
  ElasticWorkspace work = kernel.make_workspace();
  std::mt19937 rng(5);
  VecX x(model.dof_count());
  for (int k = 0; k < x.size(); ++k) x[k] = test::random_vector(rng).x();
  for (GeometricStiffness mode : {GeometricStiffness::Off, GeometricStiffness::Symmetric}) {
    VecX ya = VecX::Zero(x.size()), yb = VecX::Zero(x.size());
    apply_elastic_hessian(model, state, r, mode, x, ya);
    apply_gauge_stabilization_hessian(model, state, r, mode, x, ya);
    kernel.apply_hessian(r, mode, x, yb, work);
    EXPECT_LT(relative_difference(ya, yb), kAgreement);
    std::vector<Mat6> da(model.frame_count(), Mat6::Zero()), db = da;
    add_elastic_hessian_diagonal(model, state, r, mode, da);
    add_gauge_stabilization_diagonal(model, state, r, mode, da);
    kernel.add_hessian_diagonal(r, mode, db, work);
    for (int i = 0; i < model.frame_count(); ++i) EXPECT_LT(relative_difference(da[i], db[i], 1e-30), kAgreement);
  }
}

TEST(ParallelElasticity, MatchesReferenceOnRandomTables) {
  std::mt19937 rng(11);
  Model model = test::random_model(rng, 5, 300, true);
  model.bodies[0].gauge_stabilization = 1e-2;  // large enough that a wrong stabilisation shows
  expect_same_physics(model, test::random_state(model, rng, 0.2, 1.0));
}

TEST(ParallelElasticity, MatchesReferenceOnShepardBeam) {
  BeamBenchmark config;
  config.points = 2000;
  config.neighbours = 6;
  config.gauge_stabilization = 1e-3;
  const Model model = make_beam_benchmark(config);
  std::mt19937 rng(3);
  expect_same_physics(model, test::random_state(model, rng, 0.05, 0.3));
}

TEST(ParallelElasticity, PointsWithTheSameNeighboursFormRunsInFrameOrder) {
  // The Shepard beam's points share neighbour sets: its stiffness is summed over runs before
  // the scatter, so MatchesReferenceOnShepardBeam covers the run accumulation.
  BeamBenchmark config;
  config.points = 2000;
  config.neighbours = 6;
  const Model model = make_beam_benchmark(config);
  const ElasticTables t = build_elastic_tables(model, build_assembly_pattern(model));
  const int runs = static_cast<int>(t.run_begin.size()) - 1;
  EXPECT_LT(4 * runs, t.point_count()) << "runs should hold several points on average";
  for (int r = 0; r < runs; ++r)
    for (int s = t.run_begin[r]; s < t.run_begin[r + 1]; ++s) {
      EXPECT_TRUE(std::equal(t.entry_frame.begin() + t.entry_offset[s], t.entry_frame.begin() + t.entry_offset[s + 1],
                             t.entry_frame.begin() + t.entry_offset[t.run_begin[r]]));
      EXPECT_TRUE(std::is_sorted(t.entry_frame.begin() + t.entry_offset[s], t.entry_frame.begin() + t.entry_offset[s + 1]));
    }
  for (int c = 0; c < t.chunk_count(); ++c)  // runs never cross a chunk
    EXPECT_EQ(t.run_begin[t.chunk_run_begin[c]], t.chunk_begin[c]);
  // Every model-local neighbour maps to the kernel entry of the same frame.
  for (int s = 0; s < t.point_count(); ++s) {
    const IntegrationTable& it = model.bodies[t.point_body[s]].points;
    for (int q = 0; q < it.end(t.point_index[s]) - it.begin(t.point_index[s]); ++q)
      EXPECT_EQ(t.entry_frame[t.entry_of_model_local[t.entry_offset[s] + q]], it.frame[it.begin(t.point_index[s]) + q]);
  }
}

TEST(ParallelElasticity, SymmetricBlockProductEqualsTheProduct) {
  std::mt19937 rng(4);
  Model model = test::random_model(rng, 5, 300, true);
  const State state = test::random_state(model, rng, 0.2, 1.0);
  FrameRotations r;
  r.update(model, state);
  const Evaluation e = threaded(model, r, GeometricStiffness::Symmetric);
  const AssemblyPattern pattern = build_assembly_pattern(model);
  BlockSparseMatrix K = pattern.matrix;
  K.set_zero();
  PotentialRequest rq{nullptr, nullptr, nullptr, &K, &pattern, GeometricStiffness::Symmetric};
  const ParallelElasticity kernel(model, pattern);
  ElasticWorkspace work = kernel.make_workspace();
  kernel.evaluate(r, rq, work);
  VecX x(model.dof_count());
  for (int k = 0; k < x.size(); ++k) x[k] = test::random_vector(rng).x();
  VecX y1, y2;
  K.multiply(x, y1);
  K.multiply_symmetric(x, y2);
  EXPECT_LT(relative_difference(y1, y2), 1e-13);
  EXPECT_LT(relative_difference(y1, VecX(e.hessian * x)), 1e-13);
}

TEST(ParallelElasticity, FusedGradientAndStiffnessEqualTheSeparatePasses) {
  BeamBenchmark config;
  config.points = 1500;
  config.gauge_stabilization = 1e-3;
  const Model model = make_beam_benchmark(config);
  std::mt19937 rng(9);
  const State state = test::random_state(model, rng, 0.05, 0.3);
  for (GeometricStiffness mode : {GeometricStiffness::Off, GeometricStiffness::Symmetric, GeometricStiffness::Full}) {
    MechanicalSystem fused(model), separate(model);
    fused.set_state(state);
    separate.set_state(state);
    VecX g1, m1, g2, m2;
    const double p1 = fused.gradient_and_stiffness(0.7, g1, &m1, mode);
    const double p2 = separate.gradient(0.7, g2, &m2);
    separate.assemble_stiffness(0.7, mode);
    EXPECT_NEAR(p1, p2, 1e-13 * std::abs(p2));
    EXPECT_LT(relative_difference(g1, g2), 1e-13);
    EXPECT_LT(relative_difference(m1, m2), 1e-13);
    SparseMatrix a, b;
    fused.stiffness().to_sparse(a);
    separate.stiffness().to_sparse(b);
    EXPECT_LT(relative_difference(MatX(a), MatX(b)), 1e-13) << "mode " << static_cast<int>(mode);
  }
}

/// Bits of the gradient and Hessian with n threads.
Evaluation with_threads(const Model& model, const FrameRotations& r, int n) {
  const int before = kernel_threads();
  set_kernel_threads(n);
  Evaluation e = threaded(model, r, GeometricStiffness::Symmetric);
  set_kernel_threads(before);
  return e;
}

TEST(ParallelElasticity, IdenticalBitsWhateverTheThreadCount) {
  BeamBenchmark config;
  config.points = 3000;
  config.gauge_stabilization = 1e-3;
  const Model model = make_beam_benchmark(config);
  std::mt19937 rng(8);
  const State state = test::random_state(model, rng, 0.05, 0.3);
  FrameRotations r;
  r.update(model, state);
  const Evaluation one = with_threads(model, r, 1);
  for (int n : {2, 3, 7}) {
    const Evaluation many = with_threads(model, r, n);
    EXPECT_EQ(one.energy, many.energy) << n << " threads";
    EXPECT_TRUE((one.gradient.array() == many.gradient.array()).all()) << n << " threads";
    EXPECT_TRUE((one.hessian.array() == many.hessian.array()).all()) << n << " threads";
  }
}

TEST(ParallelElasticity, MechanicalSystemStepMatchesReferencePath) {
  BeamBenchmark config;
  config.points = 1500;
  config.gauge_stabilization = 1e-7;
  Model model = make_beam_benchmark(config);
  model.solver.linear_solver = LinearSolverKind::Ldlt;
  model.solver.max_iterations = 20;
  model.solver.tolerance = 1e-10;
  State fast = make_rest_state(model), slow = fast;
  ImplicitEuler a(model), b(model, false);
  for (int k = 0; k < 3; ++k) {
    a.step(fast);
    b.step(slow);
  }
  EXPECT_LT(relative_difference(VecX(fast.get_flat()), VecX(slow.get_flat())), 1e-9);
}

TEST(ParallelElasticity, NoAllocationOnceWarm) {
  BeamBenchmark config;
  config.points = 2000;
  config.gauge_stabilization = 1e-7;
  const Model model = make_beam_benchmark(config);
  const AssemblyPattern pattern = build_assembly_pattern(model);
  const ParallelElasticity kernel(model, pattern);
  ElasticWorkspace work = kernel.make_workspace();
  std::mt19937 rng(4);
  FrameRotations r;
  r.update(model, test::random_state(model, rng, 0.05, 0.3));
  BlockSparseMatrix K = pattern.matrix;
  VecX g = VecX::Zero(model.dof_count()), y = g, x = VecX::Ones(model.dof_count());
  std::vector<Mat6> diag(model.frame_count(), Mat6::Zero());
  double energy = 0.0;
  PotentialRequest rq{&energy, &g, nullptr, &K, &pattern, GeometricStiffness::Symmetric};
  auto evaluate_all = [&] {
    kernel.evaluate(r, rq, work);
    kernel.apply_hessian(r, GeometricStiffness::Symmetric, x, y, work);
    kernel.add_hessian_diagonal(r, GeometricStiffness::Symmetric, diag, work);
  };
  evaluate_all();  // warm: threads and their scratch exist
  g_allocations = 0;
  g_counting = true;
  evaluate_all();
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
}

/// Allocations of `steps` steps after a warm-up step.
long allocations_per_steps(const Model& model, int steps) {
  ImplicitEuler integrator(model);
  State state = make_rest_state(model);
  integrator.step_in_place(state);
  g_allocations = 0;
  g_counting = true;
  for (int k = 0; k < steps; ++k) integrator.step_in_place(state);
  g_counting = false;
  return g_allocations.load();
}

TEST(ParallelElasticity, ImplicitEulerStepAllocatesNothingOnceWarm) {
  for (const char* solver : {"cg_assembled", "cg_matrix_free"})
    for (int newton : {1, 6}) {
      BeamBenchmark config;
      config.points = 1500;
      config.linear_solver = linear_solver_kind(solver).value();
      config.gauge_stabilization = 1e-7;  // our default model
      Model model = make_beam_benchmark(config);
      model.solver.linear_tolerance = 1e-8;  // converged solves (a CG stopped short reports why, in a string)
      model.solver.linear_max_iterations = 2000;
      model.solver.max_iterations = newton;
      model.solver.tolerance = 1e-8;
      EXPECT_EQ(allocations_per_steps(model, 3), 0) << solver << ", " << newton << " Newton iterations";
    }
}

/// A frame cantilever at the default model (enhanced-strain Poisson modes in every cell, gauge
/// stabilisation), enough points that the cells and the stabilisation run on threads
/// (kParallelWork), with the solver map `{solver}`.
Model default_model_cantilever(const std::string& solver) {
  return build_model(load_scene_from_string(
      "gravity: [0, 0, -9.81]\n"
      "bodies:\n"
      "  - name: beam\n"
      "    geometry: {box: {min: [0, 0, 0], max: [4, 1, 1]}}\n"
      "    frames: {grid: [9, 3, 3]}\n"
      "    integration: {per_cell: 3}\n"
      "    material: {law: stvk, young: 1.0e5, poisson: 0.3}\n"
      "    mass: 10\n"
      "constraints:\n"
      "  - {body: beam, region: {box: {min: [-0.01, -1, -1], max: [0.01, 2, 2]}}, fix: all}\n"
      "solver: " + solver + "\n",
      "default_model.yaml"));
}

/// The interactive mode, and Newton with CG. (Newton with the direct LDLT still allocates inside
/// Eigen's SimplicialLDLT::factorize: its permuted copy of the matrix, at every factorisation.)
TEST(ParallelElasticity, DefaultModelStepAllocatesNothingOnceWarm) {
  for (const char* solver : {"{kind: implicit_euler, dt: 0.01, mode: interactive}",
                             "{kind: implicit_euler, dt: 0.01, tolerance: 1.0e-8, linear_solver: cg_assembled, "
                             "linear_tolerance: 1.0e-10}"}) {
    const Model model = default_model_cantilever(solver);
    ASSERT_GT(model.bodies[0].strain_cells.size(), 0);
    ASSERT_GT(model.bodies[0].gauge_stabilization, 0.0);
    EXPECT_EQ(allocations_per_steps(model, 3), 0) << solver;
  }
}

/// A run of points with the same frames (a simplex of linear weights, 6 x 6 x 6 points a cell:
/// more than kStackedPoints, so the stacked product is flushed mid-run): run_stabilization equals
/// local_stabilization summed point by point, for every geometric-stiffness mode.
TEST(GaugeStabilization, RunSumEqualsThePointByPointSum) {
  const Model model = build_model(load_scene_from_string(
      "bodies:\n"
      "  - name: beam\n"
      "    geometry: {box: {min: [0, 0, 0], max: [4, 1, 1]}}\n"
      "    frames: {grid: [5, 2, 2]}\n"
      "    shape_function: linear\n"
      "    integration: {per_cell: 6}\n"
      "    material: {law: stvk, young: 1.0e5, poisson: 0.3}\n"
      "    mass: 10\n",
      "run_stabilization.yaml"));
  std::mt19937 rng(17);
  const State state = test::random_state(model, rng, 0.1, 0.8);
  FrameRotations r;
  r.update(model, state);
  const IntegrationTable& t = model.bodies[0].points;
  int begin = 0, end = 1;
  while (end < t.size() && std::equal(t.frame.begin() + t.begin(end), t.frame.begin() + t.end(end),
                                      t.frame.begin() + t.begin(begin), t.frame.begin() + t.end(begin)))
    ++end;
  ASSERT_GT(end - begin, kStackedPoints);
  const double k = 3.0;  // a stabilisation large enough to see
  for (GeometricStiffness mode : {GeometricStiffness::Off, GeometricStiffness::Symmetric, GeometricStiffness::Full}) {
    LocalStabilization local;
    const int n = t.end(begin) - t.begin(begin);
    double energy = 0.0;
    VecX gradient = VecX::Zero(6 * n);
    MatX hessian = MatX::Zero(6 * n, 6 * n);
    for (int s = begin; s < end; ++s) {
      local_stabilization(t, s, r, k, mode, true, local);
      energy += local.energy;
      gradient += local.gradient;
      hessian += local.hessian;
    }
    RunStabilizationSum sum;
    run_stabilization(t, begin, end, r, k, mode, true, local, sum);
    ASSERT_GT(energy, 0.0);
    EXPECT_NEAR(sum.energy, energy, 1e-14 * energy);
    EXPECT_LT((sum.gradient - gradient).norm(), 1e-13 * gradient.norm());
    EXPECT_LT((sum.hessian - hessian).norm(), 1e-13 * hessian.norm()) << static_cast<int>(mode);
  }
}

}  // namespace
}  // namespace fascia
