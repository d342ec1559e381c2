/// @file
/// The colouring of element runs (forces/element_colouring.hpp) that the FEM terms are summed by
/// on threads: runs of a colour share no frame and every run appears once, for meshes numbered
/// in order and shuffled and for every run length; the check itself rejects a colouring with a
/// shared frame; and the FEM terms of a body large enough for the threaded path equal the
/// element-by-element matrix-free product and the finite differences of the energy.

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <tuple>

#include "fascia/assembly/assembly_pattern.hpp"
#include "fascia/builders/body_builder.hpp"
#include "fascia/builders/build_model.hpp"
#include "fascia/forces/element_colouring.hpp"
#include "fascia/forces/fem_forces.hpp"
#include "fascia/forces/ordered_parallel.hpp"
#include "fascia/geometry/grid_mesh.hpp"
#include "fascia/math/rotation.hpp"
#include "fascia/model/state.hpp"
#include "fascia/potentials/potential_list.hpp"
#include "fascia/scene/scene_loader.hpp"
#include "util/assembled_terms.hpp"
#include "util/random_model.hpp"
#include "util/tolerance.hpp"

namespace fascia {
namespace {

/// The node lists of a tetrahedral grid, element after element, and its node count.
std::vector<int> tet_grid_frames(const std::array<int, 3>& cells, int& nodes) {
  BoxShape box;
  box.min = Vec3::Zero();
  box.max = Vec3(2, 1, 1);
  const VolumeMesh mesh = grid_mesh(box, cells, ElementKind::Tet4);
  std::vector<int> frames;
  for (int e = 0; e < mesh.element_count(); ++e)
    for (int a = 0; a < 4; ++a) frames.push_back(mesh.element(e)[a]);
  nodes = mesh.node_count();
  return frames;
}

/// The same elements in a random order (an unstructured mesh's numbering).
std::vector<int> shuffled_elements(const std::vector<int>& frames, int per_element, unsigned seed) {
  std::vector<int> order(frames.size() / static_cast<std::size_t>(per_element));
  for (std::size_t e = 0; e < order.size(); ++e) order[e] = static_cast<int>(e);
  std::mt19937 rng(seed);
  std::shuffle(order.begin(), order.end(), rng);
  std::vector<int> out;
  for (int e : order)
    for (int a = 0; a < per_element; ++a) out.push_back(frames[static_cast<std::size_t>(e * per_element + a)]);
  return out;
}

TEST(ElementColouring, RunsOfAColourShareNoFrame) {
  int nodes = 0;
  const std::vector<int> ordered = tet_grid_frames({8, 4, 4}, nodes);
  for (const std::vector<int>& frames : {ordered, shuffled_elements(ordered, 4, 3)})
    for (int run : {1, 7, 128, 100000}) {
      SCOPED_TRACE(run);
      const ElementColouring c = colour_element_runs(frames, 4, nodes, run);
      EXPECT_TRUE(is_valid_colouring(c, frames, 4, nodes));
      EXPECT_EQ(c.elements, static_cast<int>(frames.size() / 4));
      // Each colour's runs in increasing order, and the runs cover every element once.
      int covered = 0;
      for (int k = 0; k < c.colours(); ++k) {
        EXPECT_LT(c.offset[k], c.offset[k + 1]) << "an empty colour";
        EXPECT_TRUE(std::is_sorted(c.runs.begin() + c.offset[k], c.runs.begin() + c.offset[k + 1]));
        for (int i = c.offset[k]; i < c.offset[k + 1]; ++i) covered += c.run_end(c.runs[i]) - c.run_begin(c.runs[i]);
      }
      EXPECT_EQ(covered, c.elements);
    }
}

TEST(ElementColouring, RunsOfAGivenOrderShareNoFrame) {
  int nodes = 0;
  const std::vector<int> frames = tet_grid_frames({6, 3, 3}, nodes);
  const int count = static_cast<int>(frames.size() / 4);
  std::vector<int> reversed(static_cast<std::size_t>(count));
  for (int e = 0; e < count; ++e) reversed[static_cast<std::size_t>(e)] = count - 1 - e;
  const ElementColouring c = colour_element_runs(frames, 4, nodes, 16, reversed);
  EXPECT_TRUE(is_valid_colouring(c, frames, 4, nodes));
  EXPECT_EQ(c.element(c.run_begin(0)), count - 1);  // run 0 starts at the order's first element
  std::vector<int> repeated = reversed;
  repeated[1] = repeated[0];
  EXPECT_THROW(colour_element_runs(frames, 4, nodes, 16, repeated), std::invalid_argument);
  ElementColouring tampered = c;  // a valid colouring of another order is not valid for this one
  std::swap(tampered.order[0], tampered.order[static_cast<std::size_t>(count) / 2]);
  EXPECT_FALSE(is_valid_colouring(tampered, frames, 4, nodes));
}

TEST(ElementColouring, SingleElementsNeedAsManyColoursAsTheBusiestFrameHasElements) {
  int nodes = 0;
  const std::vector<int> frames = tet_grid_frames({4, 4, 4}, nodes);
  std::vector<int> elements_at(static_cast<std::size_t>(nodes), 0);
  for (int f : frames) ++elements_at[static_cast<std::size_t>(f)];
  const int busiest = *std::max_element(elements_at.begin(), elements_at.end());
  const ElementColouring c = colour_element_runs(frames, 4, nodes, 1);
  EXPECT_GE(c.colours(), busiest);  // the elements at that frame all differ
  EXPECT_LE(c.colours(), 3 * (busiest - 1) + 1);  // greedy: a tet meets at most 4 (busiest - 1) others
}

TEST(ElementColouring, TheCheckRejectsASharedFrameAndAMissingRun) {
  int nodes = 0;
  const std::vector<int> frames = tet_grid_frames({4, 2, 2}, nodes);
  ElementColouring c = colour_element_runs(frames, 4, nodes, 4);
  ASSERT_GE(c.colours(), 2);
  ElementColouring merged = c;  // the first two colours as one: neighbouring runs in it
  merged.offset.erase(merged.offset.begin() + 1);
  std::sort(merged.runs.begin(), merged.runs.begin() + merged.offset[1]);
  EXPECT_FALSE(is_valid_colouring(merged, frames, 4, nodes));
  ElementColouring missing = c;
  missing.runs.pop_back();
  --missing.offset.back();
  EXPECT_FALSE(is_valid_colouring(missing, frames, 4, nodes));
  EXPECT_THROW(colour_element_runs(frames, 4, nodes, 0), std::invalid_argument);
  EXPECT_THROW(colour_element_runs({0, 1, 2}, 4, nodes, 1), std::invalid_argument);
}

using FemTerms = test::AssembledTerms;

FemTerms fem_terms(const Model& model, const State& state, GeometricStiffness mode) {
  return test::assembled_terms(model, mode, [&](const PotentialRequest& rq) { evaluate_fem_elasticity(model, state, rq); });
}

/// A box of `model` elements on a 12 x 6 x 4 grid; `shuffled`: its elements in a random order (a
/// mesher's numbering, which the terms colour as slices along the box's length).
Model fem_block(const std::string& model, bool shuffled) {
  const std::string yaml =
      "bodies:\n"
      "  - name: block\n"
      "    model: " + model + "\n"
      "    geometry: {box: {min: [0, 0, 0], max: [2, 1, 1]}}\n"
      "    mesh: {grid: [12, 6, 4]}\n"
      "    material: {law: stvk, young: 1.0e5, poisson: 0.35}\n"
      "    density: 1000\n";
  Model built = build_model(load_scene_from_string(yaml, "fem.yaml"));
  if (!shuffled) return built;
  const FemBody& fem = *built.bodies[0].fem;
  VolumeMesh mesh = fem.mesh;
  const int n = fem.nodes_per_element();
  mesh.connectivity = shuffled_elements(fem.mesh.connectivity, n, 17);
  BoxShape box;
  box.min = Vec3::Zero();
  box.max = Vec3(2, 1, 1);
  Model out;
  add_fem_body(out, "block", box, make_fem_body(mesh, fem.formulation, fem.law, fem.density));
  return out;
}

class ColouredFemTerms : public ::testing::TestWithParam<std::tuple<const char*, bool>> {};

/// A body numbered so that runs conflict with their neighbours (the box grid), or shuffled, under a
/// large rotation and stretch: the threaded sums against the matrix-free product, which goes element
/// by element in element order, and against central differences of the energy and gradient.
TEST_P(ColouredFemTerms, EqualTheElementOrderProductAndTheFiniteDifferences) {
  const Model model = fem_block(std::get<0>(GetParam()), std::get<1>(GetParam()));
  const FemBody& fem = *model.bodies[0].fem;
  ASSERT_GE(fem.mesh.element_count() * fem.nodes_per_element(), kParallelWork);
  std::mt19937 rng(8);
  State state = make_rest_state(model);
  const Mat3 Q = quat_from_rotation_vector(Vec3(0.4, -0.9, 0.3)).toRotationMatrix();
  for (int i = 0; i < model.frame_count(); ++i)
    state.displacement[i] = Q * (1.05 * model.rest_position[i]) - model.rest_position[i] + 0.01 * test::random_vector(rng);
  VecX dx = VecX::Zero(model.dof_count());
  for (int i = 0; i < model.frame_count(); ++i) dx.segment<3>(6 * i) = test::random_vector(rng);
  for (GeometricStiffness mode : {GeometricStiffness::Off, GeometricStiffness::Symmetric}) {
    SCOPED_TRACE(static_cast<int>(mode));
    const FemTerms t = fem_terms(model, state, mode);
    VecX y = VecX::Zero(model.dof_count());
    apply_fem_hessian(model, state, mode, dx, y);
    EXPECT_LT(test::relative_difference(VecX(t.hessian * dx), y), 1e-12);
  }
  // Central differences along dx: energy against the gradient, gradient against the Hessian.
  const double h = 1e-6;
  State plus = state, minus = state;
  for (int i = 0; i < model.frame_count(); ++i) {
    plus.displacement[i] += h * dx.segment<3>(6 * i);
    minus.displacement[i] -= h * dx.segment<3>(6 * i);
  }
  const FemTerms at = fem_terms(model, state, GeometricStiffness::Symmetric);
  const FemTerms p = fem_terms(model, plus, GeometricStiffness::Symmetric);
  const FemTerms m = fem_terms(model, minus, GeometricStiffness::Symmetric);
  const double slope = at.gradient.dot(dx);
  EXPECT_NEAR((p.energy - m.energy) / (2 * h), slope, test::kFiniteDifferenceTolerance * std::abs(slope));
  EXPECT_LT(test::relative_difference(VecX((p.gradient - m.gradient) / (2 * h)), VecX(at.hessian * dx)),
            test::kFiniteDifferenceTolerance);
}

INSTANTIATE_TEST_SUITE_P(Models, ColouredFemTerms,
                         ::testing::Combine(::testing::Values("fem_tet", "fem_hex"), ::testing::Bool()));

}  // namespace
}  // namespace fascia
