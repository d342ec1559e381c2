/// The force models evaluated on threads in item order (forces/ordered_parallel.hpp): the strain
/// cells' elasticity (forces/cell_elasticity.hpp) and the gauge stabilisation summed by runs of
/// points: the assembled Hessian against the matrix-free product and the block diagonal, which
/// still go point by point (other code, same quantity), in every symmetric geometric mode; and
/// for them and the FEM elements, identical bits whatever the thread count.

#include <gtest/gtest.h>

#include <random>

#include "fascia/assembly/assembly_pattern.hpp"
#include "fascia/forces/fem_forces.hpp"
#include "fascia/forces/frame_elasticity.hpp"
#include "fascia/forces/gauge_stabilization.hpp"
#include "fascia/forces/ordered_parallel.hpp"
#include "fascia/forces/parallel_elasticity.hpp"
#include "fascia/model/state.hpp"
#include "fascia/potentials/potential_list.hpp"
#include "fascia/scene/scene_loader.hpp"
#include "fascia/builders/build_model.hpp"
#include "util/assembled_terms.hpp"
#include "util/random_model.hpp"
#include "util/tolerance.hpp"

namespace fascia {
namespace {

using test::relative_difference;

constexpr double kAgreement = 1e-12;  // same quantity, other code and order of summation

/// A box with Poisson-mode cells (enhanced strain is the default on boxes) and a strong gauge
/// stabilisation, so that both terms weigh in the comparison; 30 cells of 216 points, enough for
/// the threaded evaluation (kParallelWork).
Model cell_model(const std::string& shape) {
  return build_model(load_scene_from_string(
      "bodies:\n"
      "  - name: block\n"
      "    geometry: {box: {min: [0, 0, 0], max: [3, 1, 1]}}\n"
      "    frames: {grid: [6, 4, 3]}\n"
      "    shape_function: " + shape + "\n"
      "    integration: {per_cell: 6}\n"
      "    gauge_stabilization: 1.0e-3\n"
      "    material: {law: stvk, young: 1.0e5, poisson: 0.35}\n"
      "    density: 1000\n",
      "cells.yaml"));
}

using Assembled = test::AssembledTerms;

Assembled assemble(const Model& model, const FrameRotations& r, GeometricStiffness mode) {
  const State unused = make_rest_state(model);
  return test::assembled_terms(model, mode, [&](const PotentialRequest& rq) {
    evaluate_elasticity(model, unused, r, rq);
    evaluate_gauge_stabilization(model, unused, r, rq);
  });
}

class CellElasticity : public ::testing::TestWithParam<const char*> {};

TEST_P(CellElasticity, AssembledHessianEqualsTheMatrixFreeProductAndDiagonal) {
  const Model model = cell_model(GetParam());
  ASSERT_FALSE(model.bodies[0].strain_cells.empty());
  ASSERT_GE(model.bodies[0].points.size(), kParallelWork);
  std::mt19937 rng(3);
  const State state = test::random_state(model, rng, 0.05, 0.3);
  FrameRotations r;
  r.update(model, state);
  VecX x(model.dof_count());
  for (int k = 0; k < x.size(); ++k) x[k] = test::random_vector(rng).x();
  for (GeometricStiffness mode : {GeometricStiffness::Off, GeometricStiffness::Symmetric}) {
    SCOPED_TRACE(static_cast<int>(mode));
    const Assembled a = assemble(model, r, mode);
    VecX y = VecX::Zero(x.size());
    apply_elastic_hessian(model, state, r, mode, x, y);
    apply_gauge_stabilization_hessian(model, state, r, mode, x, y);
    EXPECT_LT(relative_difference(VecX(a.hessian * x), y), kAgreement);
    std::vector<Mat6> diagonal(model.frame_count(), Mat6::Zero());
    add_elastic_hessian_diagonal(model, state, r, mode, diagonal);
    add_gauge_stabilization_diagonal(model, state, r, mode, diagonal);
    const MatX dense(a.hessian);
    for (int i = 0; i < model.frame_count(); ++i)
      EXPECT_LT(relative_difference(MatX(dense.block<6, 6>(6 * i, 6 * i)), MatX(diagonal[i])), kAgreement) << i;
  }
}

/// The thread-count check on the weights with fixed-size paths and one general path (Shepard);
/// MLS takes the same general path and costs minutes under the sanitizers.
class CellElasticityThreads : public ::testing::TestWithParam<const char*> {};

TEST_P(CellElasticityThreads, IdenticalBitsWhateverTheThreadCount) {
  const Model model = cell_model(GetParam());
  std::mt19937 rng(11);
  const State state = test::random_state(model, rng, 0.05, 0.3);
  FrameRotations r;
  r.update(model, state);
  const int before = kernel_threads();
  set_kernel_threads(1);
  const Assembled one = assemble(model, r, GeometricStiffness::Symmetric);
  for (int n : {2, 3, 7}) {
    set_kernel_threads(n);
    const Assembled many = assemble(model, r, GeometricStiffness::Symmetric);
    EXPECT_EQ(one.energy, many.energy) << n << " threads";
    EXPECT_TRUE((one.gradient.array() == many.gradient.array()).all()) << n << " threads";
    EXPECT_TRUE((MatX(one.hessian).array() == MatX(many.hessian).array()).all()) << n << " threads";
  }
  set_kernel_threads(before);
}

INSTANTIATE_TEST_SUITE_P(Shapes, CellElasticity, ::testing::Values("trilinear", "linear", "shepard", "mls"));
INSTANTIATE_TEST_SUITE_P(Shapes, CellElasticityThreads, ::testing::Values("trilinear", "linear", "shepard"));

/// Energy, gradient and Hessian of a body's FEM elements at a random state with n threads.
Assembled fem_with_threads(const Model& model, const State& state, int n) {
  const int before = kernel_threads();
  set_kernel_threads(n);
  const Assembled out = test::assembled_terms(model, GeometricStiffness::Symmetric,
                                              [&](const PotentialRequest& rq) { evaluate_fem_elasticity(model, state, rq); });
  set_kernel_threads(before);
  return out;
}

/// A tetrahedral block 2 x 1 x 1 of `grid` cells (6 tetrahedra each), large enough for the
/// threaded evaluation (kParallelWork).
Model fem_block(const std::string& formulation, const std::string& grid) {
  const Model model = build_model(load_scene_from_string(
      "bodies:\n"
      "  - name: block\n"
      "    model: fem_tet\n"
      "    formulation: " + formulation + "\n"
      "    geometry: {box: {min: [0, 0, 0], max: [2, 1, 1]}}\n"
      "    mesh: {grid: " + grid + "}\n"
      "    material: {law: stvk, young: 1.0e5, poisson: 0.35}\n"
      "    density: 1000\n",
      "fem.yaml"));
  EXPECT_GE(model.bodies[0].fem->mesh.element_count() * 4, kParallelWork);
  return model;
}

/// The rest state with random displacements of 0.02 at most per component.
State randomly_displaced(const Model& model, unsigned seed) {
  std::mt19937 rng(seed);
  State state = make_rest_state(model);
  for (Vec3& u : state.displacement) u = 0.02 * test::random_vector(rng);
  return state;
}

class FemThreads : public ::testing::TestWithParam<const char*> {};

TEST_P(FemThreads, IdenticalBitsWhateverTheThreadCount) {
  const Model model = fem_block(GetParam(), "[8, 4, 4]");
  const State state = randomly_displaced(model, 5);
  const Assembled one = fem_with_threads(model, state, 1);
  for (int n : {2, 3, 7}) {
    const Assembled many = fem_with_threads(model, state, n);
    EXPECT_EQ(one.energy, many.energy) << n << " threads";
    EXPECT_TRUE((one.gradient.array() == many.gradient.array()).all()) << n << " threads";
    EXPECT_TRUE((MatX(one.hessian).array() == MatX(many.hessian).array()).all()) << n << " threads";
  }
}

INSTANTIATE_TEST_SUITE_P(Formulations, FemThreads, ::testing::Values("corotational", "stvk"));

/// Many threaded Hessian evaluations on one pattern and scratch, more threads than cores: every one
/// gives the bits of the first. The threads once shared a lookup of the body's block table that
/// the first of them set (examples/liver_ligament.yaml crashed in 5 runs of 24 on a loaded
/// machine; the core dump showed a thread reading the table's pointer before it was set). This
/// loop did not meet that race here (it needs a thread preempted between two stores); it guards
/// the repeated evaluation's bits, and the threads' table is now looked up before they start.
TEST(FemThreads, EveryRepeatedEvaluationGivesTheSameBits) {
  const Model model = fem_block("corotational", "[8, 4, 3]");
  const State state = randomly_displaced(model, 9);
  const AssemblyPattern pattern = build_assembly_pattern(model);
  ForceScratch scratch;
  const auto hessian_values = [&] {
    BlockSparseMatrix K = pattern.matrix;
    K.set_zero();
    PotentialRequest rq{nullptr, nullptr, nullptr, &K, &pattern, GeometricStiffness::Symmetric};
    evaluate_fem_elasticity(model, state, rq, kAllBodies, scratch);
    SparseMatrix S;
    K.to_sparse(S);
    return VecX(Eigen::Map<const VecX>(S.valuePtr(), S.nonZeros()));
  };
  const int before = kernel_threads();
  set_kernel_threads(8);
  const VecX first = hessian_values();
  int differing = 0;
  for (int i = 0; i < 1000; ++i) differing += (hessian_values().array() != first.array()).any() ? 1 : 0;
  set_kernel_threads(before);
  EXPECT_EQ(differing, 0);
}

}  // namespace
}  // namespace fascia
