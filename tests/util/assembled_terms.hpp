#pragma once
/// @file
/// The energy, gradient and assembled Hessian of force functions on a model's assembly pattern:
/// what the threaded-evaluation tests compare between thread counts and against other code.

#include "fascia/assembly/assembly_pattern.hpp"
#include "fascia/assembly/block_sparse_matrix.hpp"
#include "fascia/model/model.hpp"
#include "fascia/potentials/potential_list.hpp"

namespace fascia::test {

struct AssembledTerms {
  double energy = 0.0;
  VecX gradient;
  SparseMatrix hessian;
};

/// Calls evaluate(request) with a request for the energy, the gradient and the Hessian in `mode`
/// on the model's pattern, and returns what it added.
template <class Evaluate>
AssembledTerms assembled_terms(const Model& model, GeometricStiffness mode, Evaluate&& evaluate) {
  const AssemblyPattern pattern = build_assembly_pattern(model);
  BlockSparseMatrix K = pattern.matrix;
  K.set_zero();
  AssembledTerms out;
  out.gradient = VecX::Zero(model.dof_count());
  PotentialRequest rq{&out.energy, &out.gradient, nullptr, &K, &pattern, mode};
  evaluate(rq);
  K.to_sparse(out.hessian);
  return out;
}

}  // namespace fascia::test
