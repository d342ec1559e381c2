#pragma once
/// @file
/// The sparse pattern of the model's system matrices (stiffness, consistent mass), built once:
/// two frames interact when they share an integration point. For each point the block index of
/// every pair of its neighbours is stored, so that assembly is a plain add without searching.

#include <vector>

#include "fascia/solve/block_sparse_matrix.hpp"

namespace fascia {

struct Model;

struct AssemblyPattern {
  BlockSparseMatrix matrix;
  /// Per body, per integration point s: offset of its K x K pair table in `pair_block`
  /// (K = number of neighbours of s); entry k * K + l is the block of (frame k, frame l).
  std::vector<std::vector<int>> pair_offset;
  std::vector<std::vector<int>> pair_block;
};

AssemblyPattern build_assembly_pattern(const Model& model);

}  // namespace fascia
