#pragma once
/// @file
/// Shared check: the matrix-free elastic Hessian product and its block diagonal equal the
/// assembled Hessian, for the material-only and the symmetric geometric stiffness.

#include <gtest/gtest.h>

#include <vector>

#include "fascia/potentials/potential_list.hpp"
#include "fascia/forces/frame_elasticity.hpp"
#include "fascia/forces/frame_kinematics.hpp"
#include "util/tolerance.hpp"

namespace fascia::test {

inline void expect_matrix_free_matches_assembled(const Model& model, const State& state) {
  FrameRotations r;
  r.update(model, state);
  for (GeometricStiffness mode : {GeometricStiffness::Off, GeometricStiffness::Symmetric}) {
    AssemblyPattern pattern = build_assembly_pattern(model);
    pattern.matrix.set_zero();
    PotentialRequest rq;
    rq.hessian = &pattern.matrix;
    rq.pattern = &pattern;
    rq.geometric = mode;
    evaluate_elasticity(model, state, r, rq);
    SparseMatrix Ks;
    pattern.matrix.to_sparse(Ks);
    const MatX K(Ks);
    const VecX x = VecX::Random(model.dof_count());
    VecX y = VecX::Zero(model.dof_count());
    apply_elastic_hessian(model, state, r, mode, x, y);
    ASSERT_GT(y.norm(), 0.0);
    EXPECT_LT(relative_difference(y, K * x), 1e-13);
    std::vector<Mat6> blocks(model.frame_count(), Mat6::Zero());
    add_elastic_hessian_diagonal(model, state, r, mode, blocks);
    for (int i = 0; i < model.frame_count(); ++i)
      EXPECT_LT(relative_difference(blocks[i], K.block<6, 6>(6 * i, 6 * i)), 1e-13);
  }
}

}  // namespace fascia::test
