#include "fascia/assembly/assembly_pattern.hpp"

#include <algorithm>
#include <stdexcept>

namespace fascia {

std::string describe(StencilKey key) {
  const char* kind = key.kind == StencilKind::IntegrationPoints ? "integration points"
                     : key.kind == StencilKind::StrainCells     ? "strain cells"
                     : key.kind == StencilKind::Elements        ? "elements"
                     : key.kind == StencilKind::InterfacePoints ? "interface points"
                                                                : "grab springs";
  return std::string(kind) + " of body " + std::to_string(key.body);
}

namespace {

auto find_key(auto& tables, StencilKey key) {
  return std::lower_bound(tables.begin(), tables.end(), key, [](const auto& entry, StencilKey k) { return entry.first < k; });
}

/// Every pair (i < j) of distinct frames that share a stencil of `t`.
void add_pairs(const StencilTable& t, std::vector<std::pair<int, int>>& pairs) {
  for (int s = 0; s < t.size(); ++s)
    for (int k = t.offset[s]; k < t.offset[s + 1]; ++k)
      for (int l = t.offset[s]; l < t.offset[s + 1]; ++l)
        if (t.frame[k] < t.frame[l]) pairs.emplace_back(t.frame[k], t.frame[l]);
}

StencilBlocks block_table(const StencilTable& t, const BlockSparseMatrix& matrix) {
  StencilBlocks b;
  b.offset.reserve(t.offset.size());
  for (int s = 0; s < t.size(); ++s) {
    for (int k = t.offset[s]; k < t.offset[s + 1]; ++k)
      for (int l = t.offset[s]; l < t.offset[s + 1]; ++l) b.block.push_back(matrix.block_index(t.frame[k], t.frame[l]));
    b.offset.push_back(static_cast<int>(b.block.size()));
  }
  return b;
}

}  // namespace

bool AssemblyPattern::has(StencilKey key) const {
  const auto it = find_key(m_tables, key);
  return it != m_tables.end() && it->first == key;
}

const StencilBlocks& AssemblyPattern::blocks(StencilKey key) const {
  const auto it = find_key(m_tables, key);
  if (it == m_tables.end() || it->first != key)
    throw std::logic_error("assembly pattern: no stencils were declared for the " + describe(key));
  return it->second;
}

void PatternBuilder::declare(StencilKey key, const std::function<StencilTable()>& make) {
  const auto it = find_key(m_tables, key);
  if (it != m_tables.end() && it->first == key) return;
  StencilTable table = make();
  for (int f : table.frame)
    if (f < 0 || f >= m_frames)
      throw std::logic_error("assembly pattern: the " + describe(key) + " name frame " + std::to_string(f) + " of " +
                             std::to_string(m_frames));
  m_tables.emplace(it, key, std::move(table));
}

AssemblyPattern PatternBuilder::build() const {
  AssemblyPattern p;
  std::vector<std::pair<int, int>> pairs;
  for (const auto& [key, table] : m_tables) add_pairs(table, pairs);
  p.matrix.build_pattern(m_frames, std::move(pairs));
  for (const auto& [key, table] : m_tables) p.m_tables.emplace_back(key, block_table(table, p.matrix));
  return p;
}

}  // namespace fascia
