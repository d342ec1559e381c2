#include "fascia/assembly/compact_symmetric_blocks.hpp"

namespace fascia {

namespace {

/// True if the block's rotation rows and columns (3 to 5) are all zero.
bool is_translation_only(const Mat6& b) {
  return b.bottomRows<3>().isZero(0.0) && b.topRightCorner<3, 3>().isZero(0.0);
}

}  // namespace

void CompactSymmetricBlocks::assign(const BlockSparseMatrix& A) {
  refer_to(A);
  copy_if_stale();
}

void CompactSymmetricBlocks::refer_to(const BlockSparseMatrix& A) {
  const bool new_matrix = &A != m_source || A.block_count() != m_source_blocks;
  m_source = &A;
  m_source_blocks = A.block_count();
  m_stale = true;
  if (new_matrix) copy_if_stale();
}

void CompactSymmetricBlocks::copy_if_stale() const {
  if (!m_stale) return;
  m_stale = false;
  const BlockSparseMatrix& A = *m_source;
  m_frames = A.frame_count();
  const bool threaded = A.block_count() >= kThreadedProductBlocks;
  // Each block classified once (a 3x3 copy for an off-diagonal block without rotation terms),
  // each column's count of both kinds, their offsets, then the copies: the columns on threads,
  // each writing its own range.
  m_translation_offset.assign(m_frames + 1, 0);
  m_full_offset.assign(m_frames + 1, 0);
  m_translation_only.resize(static_cast<std::size_t>(A.block_count()));
#pragma omp parallel for schedule(static) if (threaded)
  for (int j = 0; j < m_frames; ++j) {
    int k = A.column_begin(j);
    A.for_each_block_of_column(j, [&](int i, int, const Mat6& b) {
      const bool translation = i != j && is_translation_only(b);
      m_translation_only[static_cast<std::size_t>(k++)] = translation;
      ++(translation ? m_translation_offset : m_full_offset)[j + 1];
    });
  }
  for (int j = 0; j < m_frames; ++j) {
    m_translation_offset[j + 1] += m_translation_offset[j];
    m_full_offset[j + 1] += m_full_offset[j];
  }
  m_translation_row.resize(m_translation_offset[m_frames]);
  m_translation.resize(m_translation_offset[m_frames]);
  m_full_row.resize(m_full_offset[m_frames]);
  m_full.resize(m_full_offset[m_frames]);
#pragma omp parallel for schedule(static) if (threaded)
  for (int j = 0; j < m_frames; ++j) {
    int t = m_translation_offset[j], f = m_full_offset[j], k = A.column_begin(j);
    A.for_each_block_of_column(j, [&](int i, int, const Mat6& b) {
      if (m_translation_only[static_cast<std::size_t>(k++)]) {
        m_translation_row[t] = i;
        m_translation[t++] = b.topLeftCorner<3, 3>().transpose();
      } else {
        m_full_row[f] = i;
        m_full[f++] = b.transpose();
      }
    });
  }
}

void CompactSymmetricBlocks::multiply(const VecX& x, VecX& y) const {
  copy_if_stale();
  y.resize(6 * m_frames);
  const auto blocks = static_cast<int>(m_translation.size() + m_full.size());
#pragma omp parallel for schedule(static) if (blocks >= kThreadedProductBlocks)
  for (int j = 0; j < m_frames; ++j) {
    Vec6 yj = Vec6::Zero();
    for (int k = m_full_offset[j]; k < m_full_offset[j + 1]; ++k)
      yj.noalias() += m_full[k] * x.segment<6>(6 * m_full_row[k]);
    Vec3 tj = Vec3::Zero();
    for (int k = m_translation_offset[j]; k < m_translation_offset[j + 1]; ++k)
      tj.noalias() += m_translation[k] * x.segment<3>(6 * m_translation_row[k]);
    yj.head<3>() += tj;
    y.segment<6>(6 * j) = yj;
  }
}

}  // namespace fascia
