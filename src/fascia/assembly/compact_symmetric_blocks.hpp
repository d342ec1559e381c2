#pragma once
/// @file
/// A symmetric BlockSparseMatrix stored again for repeated products (conjugate gradients): the
/// blocks whose rotation rows and columns are zero, the ones between two nodes of FEM and shell
/// bodies (three translations each; their rotations are prescribed and masked), are kept as their
/// 3x3 translation part, the others as 6x6. For a body of tetrahedra that is a quarter of the
/// memory and of the arithmetic of the 6x6 product (BlockSparseMatrix::multiply_symmetric), with
/// the same result: the dropped entries are exact zeros.

#include <vector>

#include "fascia/assembly/block_sparse_matrix.hpp"
#include "fascia/math/types.hpp"

namespace fascia {

class CompactSymmetricBlocks {
 public:
  /// Copies A (symmetric), choosing each block's storage by its entries. Keeps the capacity of
  /// the last copy: no allocation when the pattern and the kinds of blocks do not change.
  void assign(const BlockSparseMatrix& A);
  /// Makes A (symmetric, alive until the next call) the matrix of the products, copied by the
  /// first multiply() after this call: a direct solver that never multiplies pays nothing. A new
  /// matrix or pattern is copied at once, so that the storage is sized at the first assembly and
  /// later steps allocate nothing.
  void refer_to(const BlockSparseMatrix& A);
  /// y = A x, threaded over block columns (no races; the result does not depend on the thread
  /// count). Not to be called from several threads at once (the first call after refer_to copies).
  void multiply(const VecX& x, VecX& y) const;
  /// Blocks kept as 3x3 and as 6x6 (the diagonal blocks are always 6x6).
  int translation_block_count() const {
    copy_if_stale();
    return static_cast<int>(m_translation.size());
  }
  int full_block_count() const {
    copy_if_stale();
    return static_cast<int>(m_full.size());
  }

 private:
  void copy_if_stale() const;

  const BlockSparseMatrix* m_source = nullptr;
  int m_source_blocks = -1;  ///< block count of the matrix last copied
  mutable bool m_stale = false;
  mutable int m_frames = 0;
  // Block column j: its 3x3 blocks [translation_offset[j], translation_offset[j + 1]) and its
  // 6x6 blocks [full_offset[j], full_offset[j + 1]), each stored transposed (the block (j, i)),
  // with the row frame i of the block (i, j).
  mutable std::vector<int> m_translation_offset, m_translation_row;
  mutable std::vector<Mat3> m_translation;
  mutable std::vector<int> m_full_offset, m_full_row;
  mutable std::vector<Mat6> m_full;
  mutable std::vector<char> m_translation_only;  ///< each source block's kind, as classified
};

}  // namespace fascia
