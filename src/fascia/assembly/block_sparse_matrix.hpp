#pragma once
/// @file
/// A symmetric-pattern sparse matrix of 6x6 frame blocks. The pattern (which frame pairs
/// interact) is built once from the model; each Newton iteration zeroes the blocks, adds
/// contributions and refills an Eigen sparse matrix of the same pattern without reallocating.

#include <Eigen/SparseCore>
#include <utility>
#include <vector>

#include "fascia/math/types.hpp"

namespace fascia {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

/// Below this many blocks (~0.3 MFLOP a 6x6 product) a block product is cheaper than waking the
/// threads (BlockSparseMatrix::multiply_symmetric, CompactSymmetricBlocks::multiply).
inline constexpr int kThreadedProductBlocks = 4096;

class BlockSparseMatrix {
 public:
  /// Pattern with the given (i, j) frame pairs, their transposes and every diagonal block.
  void build_pattern(int frame_count, std::vector<std::pair<int, int>> pairs);

  int frame_count() const { return m_frames; }
  int block_count() const { return static_cast<int>(m_blocks.size()); }
  /// Index of column j's first block (its blocks are consecutive, rows ascending).
  int column_begin(int j) const { return m_column_offset[j]; }
  /// Index of block (i, j), or -1 if it is not in the pattern.
  int block_index(int i, int j) const;
  Mat6& block(int index) { return m_blocks[index]; }
  const Mat6& block(int index) const { return m_blocks[index]; }
  /// Adds to block (i, j); throws std::out_of_range if it is not in the pattern.
  void add(int i, int j, const Mat6& value);
  void set_zero();

  /// Calls fn(i, j, block) for every block (i, j) of the pattern.
  template <class Fn>
  void for_each_block(Fn&& fn) {
    for (int j = 0; j < m_frames; ++j)
      for (int k = m_column_offset[j]; k < m_column_offset[j + 1]; ++k) fn(m_row[k], j, m_blocks[k]);
  }
  /// The same, read only, column by column (rows ascending within a column).
  template <class Fn>
  void for_each_block(Fn&& fn) const {
    for (int j = 0; j < m_frames; ++j) for_each_block_of_column(j, fn);
  }
  /// fn(i, j, block) for every block (i, j) of column j, rows ascending.
  template <class Fn>
  void for_each_block_of_column(int j, Fn&& fn) const {
    for (int k = m_column_offset[j]; k < m_column_offset[j + 1]; ++k) fn(m_row[k], j, m_blocks[k]);
  }
  /// this = a * this + b * other (same pattern).
  void scale_and_add(double a, double b, const BlockSparseMatrix& other);

  /// y = A x.
  void multiply(const VecX& x, VecX& y) const;
  /// y = A x for a symmetric A, as y = A^T x: each block row of y gathers the blocks of one
  /// column, so the frames are threaded without races (OpenMP) and the result does not depend
  /// on the thread count.
  void multiply_symmetric(const VecX& x, VecX& y) const;
  /// The 6x6 diagonal blocks.
  std::vector<Mat6> diagonal_blocks() const;
  /// The same into `out` (no allocation when it has the size already).
  void diagonal_blocks(std::vector<Mat6>& out) const;
  /// Fills `out` (allocated on the first call, refilled in place afterwards).
  void to_sparse(SparseMatrix& out) const;

 private:
  int m_frames = 0;
  std::vector<int> m_column_offset;  ///< blocks of column j: [offset[j], offset[j+1])
  std::vector<int> m_row;            ///< row frame of each block, sorted within a column
  std::vector<Mat6> m_blocks;
};

}  // namespace fascia
