#include "fascia/assembly/block_sparse_matrix.hpp"

#include <algorithm>
#include <stdexcept>

namespace fascia {

void BlockSparseMatrix::build_pattern(int frame_count, std::vector<std::pair<int, int>> pairs) {
  m_frames = frame_count;
  const std::size_t given = pairs.size();
  pairs.reserve(2 * given + frame_count);
  for (std::size_t k = 0; k < given; ++k) pairs.emplace_back(pairs[k].second, pairs[k].first);
  for (int i = 0; i < frame_count; ++i) pairs.emplace_back(i, i);
  // Sort by column then row, and drop duplicates.
  std::sort(pairs.begin(), pairs.end(), [](const auto& a, const auto& b) {
    return a.second != b.second ? a.second < b.second : a.first < b.first;
  });
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  m_column_offset.assign(frame_count + 1, 0);
  m_row.resize(pairs.size());
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    m_row[k] = pairs[k].first;
    ++m_column_offset[pairs[k].second + 1];
  }
  for (int j = 0; j < frame_count; ++j) m_column_offset[j + 1] += m_column_offset[j];
  m_blocks.assign(pairs.size(), Mat6::Zero());
}

int BlockSparseMatrix::block_index(int i, int j) const {
  const auto first = m_row.begin() + m_column_offset[j];
  const auto last = m_row.begin() + m_column_offset[j + 1];
  const auto it = std::lower_bound(first, last, i);
  return (it != last && *it == i) ? static_cast<int>(it - m_row.begin()) : -1;
}

void BlockSparseMatrix::add(int i, int j, const Mat6& value) {
  const int index = block_index(i, j);
  if (index < 0) throw std::out_of_range("BlockSparseMatrix::add: block not in the pattern");
  m_blocks[index] += value;
}

void BlockSparseMatrix::set_zero() {
  const int n = block_count();
#pragma omp parallel for schedule(static) if (n >= kThreadedProductBlocks)
  for (int k = 0; k < n; ++k) m_blocks[static_cast<std::size_t>(k)].setZero();
}

void BlockSparseMatrix::scale_and_add(double a, double b, const BlockSparseMatrix& other) {
  if (other.m_blocks.size() != m_blocks.size())
    throw std::invalid_argument("BlockSparseMatrix::scale_and_add: patterns differ");
  const int n = block_count();
#pragma omp parallel for schedule(static) if (n >= kThreadedProductBlocks)
  for (int k = 0; k < n; ++k)
    m_blocks[static_cast<std::size_t>(k)] = a * m_blocks[static_cast<std::size_t>(k)] + b * other.m_blocks[static_cast<std::size_t>(k)];
}

void BlockSparseMatrix::multiply(const VecX& x, VecX& y) const {
  y.setZero(6 * m_frames);
  for (int j = 0; j < m_frames; ++j) {
    const Vec6 xj = x.segment<6>(6 * j);
    for (int k = m_column_offset[j]; k < m_column_offset[j + 1]; ++k)
      y.segment<6>(6 * m_row[k]).noalias() += m_blocks[k] * xj;
  }
}

void BlockSparseMatrix::multiply_symmetric(const VecX& x, VecX& y) const {
  y.resize(6 * m_frames);
#pragma omp parallel for schedule(static) if (block_count() >= kThreadedProductBlocks)
  for (int j = 0; j < m_frames; ++j) {
    Vec6 yj = Vec6::Zero();
    for (int k = m_column_offset[j]; k < m_column_offset[j + 1]; ++k)
      yj.noalias() += m_blocks[k].transpose() * x.segment<6>(6 * m_row[k]);
    y.segment<6>(6 * j) = yj;
  }
}

std::vector<Mat6> BlockSparseMatrix::diagonal_blocks() const {
  std::vector<Mat6> d;
  diagonal_blocks(d);
  return d;
}

void BlockSparseMatrix::diagonal_blocks(std::vector<Mat6>& d) const {
  d.resize(m_frames);
  for (int j = 0; j < m_frames; ++j) d[j] = m_blocks[block_index(j, j)];
}

void BlockSparseMatrix::to_sparse(SparseMatrix& out) const {
  const int n = 6 * m_frames;
  const bool same_pattern = out.rows() == n && out.cols() == n && out.isCompressed() &&
                            out.nonZeros() == 36 * static_cast<Eigen::Index>(m_blocks.size());
  if (!same_pattern) {
    out.resize(n, n);
    out.resizeNonZeros(36 * static_cast<Eigen::Index>(m_blocks.size()));
    int* outer = out.outerIndexPtr();
    int* inner = out.innerIndexPtr();
    int nz = 0;
    for (int j = 0; j < m_frames; ++j) {
      for (int b = 0; b < 6; ++b) {
        outer[6 * j + b] = nz;
        for (int k = m_column_offset[j]; k < m_column_offset[j + 1]; ++k)
          for (int a = 0; a < 6; ++a) inner[nz++] = 6 * m_row[k] + a;
      }
    }
    outer[n] = nz;
  }
  double* values = out.valuePtr();
  int nz = 0;
  for (int j = 0; j < m_frames; ++j)
    for (int b = 0; b < 6; ++b)
      for (int k = m_column_offset[j]; k < m_column_offset[j + 1]; ++k)
        for (int a = 0; a < 6; ++a) values[nz++] = m_blocks[k](a, b);
}

}  // namespace fascia
