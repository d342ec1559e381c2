#pragma once
/// @file
/// A sparse Cholesky factorisation by CHOLMOD (SuiteSparse), with Eigen's factorisation interface
/// (`analyzePattern`, `factorize`, `info`, `solve`, `vectorD`), so that `DirectSolver` (the scaling,
/// the shift, the refinement and the pivot count of direct_solver.hpp) runs on it unchanged.
///
/// CHOLMOD chooses between a supernodal \f$L L^T\f$ (dense blocks through BLAS: the fast one for
/// the fill of coupled organ systems, where a tissue point couples every frame in its support) and
/// a simplicial \f$L D L^T\f$, by its own rule (flops per nonzero of L, `Common->supernodal =
/// CHOLMOD_AUTO`). A supernodal \f$L L^T\f$ exists only for a positive definite matrix: when it
/// stops at a non-positive pivot, the matrix is factorised again by Eigen's SimplicialLDLT, which
/// gives the inertia count (the negative pivots that the saddle-point report needs) and a solution
/// for indefinite systems. After an indefinite matrix the next factorisation goes to the LDLT
/// first, and back to CHOLMOD once a matrix has no negative pivot.
///
/// The pivots reported by `vectorD` are \f$D_{jj}\f$ of the \f$L D L^T\f$ (CHOLMOD's or Eigen's),
/// or \f$L_{jj}^2\f$ of a supernodal \f$L L^T\f$: the same numbers, since
/// \f$L D L^T = (L D^{1/2})(L D^{1/2})^T\f$.

#include <Eigen/SparseCholesky>
#include <memory>

#include "fascia/assembly/block_sparse_matrix.hpp"  // SparseMatrix
#include "fascia/math/types.hpp"

namespace fascia {

/// Eigen's simplicial LDLT as every direct solver here uses it: the lower triangle, AMD ordering.
using SimplicialLdlt = Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, Eigen::AMDOrdering<int>>;

class CholmodFactor {
 public:
  CholmodFactor();
  ~CholmodFactor();
  CholmodFactor(const CholmodFactor&) = delete;
  CholmodFactor& operator=(const CholmodFactor&) = delete;

  /// Symbolic analysis (fill-reducing ordering, supernodes) of the lower triangle of `a`.
  void analyzePattern(const SparseMatrix& a);
  /// Numeric factorisation of the lower triangle of `a` (the pattern of the last analysis).
  void factorize(const SparseMatrix& a);
  Eigen::ComputationInfo info() const { return m_info; }
  /// x = A^{-1} b with the last factor; the result lives until the next call.
  const VecX& solve(const VecX& b);
  /// The pivots of the last factorisation (see the file comment).
  const VecX& vectorD() const { return m_pivots; }
  /// True if the last factorisation was CHOLMOD's supernodal one; false for simplicial ones.
  bool supernodal() const;
  /// True if the last factorisation was Eigen's LDLT (the matrix was not positive definite).
  bool used_ldlt() const { return m_use_ldlt; }

 private:
  /// Tries CHOLMOD's factorisation; true if it succeeded (a positive definite matrix, or a
  /// simplicial LDLT without zero pivot).
  bool factorize_with_cholmod(const SparseMatrix& a);
  void factorize_with_ldlt(const SparseMatrix& a);
  void read_cholmod_pivots();

  struct Cholmod;  ///< CHOLMOD's objects, kept out of this header
  std::unique_ptr<Cholmod> m_cholmod;
  SimplicialLdlt m_ldlt;
  bool m_ldlt_analyzed = false;
  bool m_use_ldlt = false;
  bool m_prefer_ldlt = false;  ///< the last matrix was indefinite: try the LDLT first
  Eigen::ComputationInfo m_info = Eigen::InvalidInput;
  VecX m_pivots;
  VecX m_solution;
};

}  // namespace fascia
