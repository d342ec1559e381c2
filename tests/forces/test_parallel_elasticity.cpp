/// The threaded kernel (forces/parallel_elasticity.hpp) against the reference path
/// (forces/frame_elasticity.hpp): energy, gradient, assembled Hessian in every geometric mode,
/// matrix-free product and block diagonal, on random tables and on a shape-function beam;
/// identical bits whatever the thread count; no allocation once warm.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <random>

#include "fascia/forces/parallel_elasticity.hpp"
#include "fascia/sim/benchmark_scenes.hpp"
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
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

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
  ElasticRequest rq{&out.energy, &out.gradient, &out.magnitude, &K, &pattern, mode};
  evaluate_elasticity(model, state, r, rq);
  SparseMatrix S;
  K.to_sparse(S);
  out.hessian = MatX(S);
  return out;
}

Evaluation threaded(const Model& model, const FrameRotations& r, GeometricStiffness mode) {
  const AssemblyPattern pattern = build_assembly_pattern(model);
  ParallelElasticity kernel(model, pattern);
  BlockSparseMatrix K = pattern.matrix;
  K.set_zero();
  Evaluation out;
  out.gradient = VecX::Zero(model.dof_count());
  out.magnitude = VecX::Zero(model.dof_count());
  ElasticRequest rq{&out.energy, &out.gradient, &out.magnitude, &K, &pattern, mode};
  kernel.evaluate(r, rq);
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
  ParallelElasticity kernel(model, pattern);
  std::mt19937 rng(5);
  VecX x(model.dof_count());
  for (int k = 0; k < x.size(); ++k) x[k] = test::random_vector(rng).x();
  for (GeometricStiffness mode : {GeometricStiffness::Off, GeometricStiffness::Symmetric}) {
    VecX ya = VecX::Zero(x.size()), yb = VecX::Zero(x.size());
    apply_elastic_hessian(model, state, r, mode, x, ya);
    kernel.apply_hessian(r, mode, x, yb);
    EXPECT_LT(relative_difference(ya, yb), kAgreement);
    std::vector<Mat6> da(model.frame_count(), Mat6::Zero()), db = da;
    add_elastic_hessian_diagonal(model, state, r, mode, da);
    kernel.add_hessian_diagonal(r, mode, db);
    for (int i = 0; i < model.frame_count(); ++i) EXPECT_LT(relative_difference(da[i], db[i], 1e-30), kAgreement);
  }
}

TEST(ParallelElasticity, MatchesReferenceOnRandomTables) {
  std::mt19937 rng(11);
  const Model model = test::random_model(rng, 5, 300, true);
  expect_same_physics(model, test::random_state(model, rng, 0.2, 1.0));
}

TEST(ParallelElasticity, MatchesReferenceOnShepardBeam) {
  BeamBenchmark config;
  config.points = 2000;
  config.neighbours = 6;
  const Model model = make_beam_benchmark(config);
  std::mt19937 rng(3);
  expect_same_physics(model, test::random_state(model, rng, 0.05, 0.3));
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
  model.solver.linear_solver = "ldlt";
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
  const Model model = make_beam_benchmark(config);
  const AssemblyPattern pattern = build_assembly_pattern(model);
  ParallelElasticity kernel(model, pattern);
  std::mt19937 rng(4);
  FrameRotations r;
  r.update(model, test::random_state(model, rng, 0.05, 0.3));
  BlockSparseMatrix K = pattern.matrix;
  VecX g = VecX::Zero(model.dof_count()), y = g, x = VecX::Ones(model.dof_count());
  std::vector<Mat6> diag(model.frame_count(), Mat6::Zero());
  double energy = 0.0;
  ElasticRequest rq{&energy, &g, nullptr, &K, &pattern, GeometricStiffness::Symmetric};
  auto evaluate_all = [&] {
    kernel.evaluate(r, rq);
    kernel.apply_hessian(r, GeometricStiffness::Symmetric, x, y);
    kernel.add_hessian_diagonal(r, GeometricStiffness::Symmetric, diag);
  };
  evaluate_all();  // warm: threads and their scratch exist
  g_allocations = 0;
  g_counting = true;
  evaluate_all();
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
}

}  // namespace
}  // namespace fascia
