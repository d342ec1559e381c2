#pragma once
/// @file
/// The one assembler of the system matrices' sparse pattern: the potentials (potential.hpp)
/// declare their stencils to a PatternBuilder, which makes a block of every pair of frames that
/// share a stencil and gives every stencil set its block table. Built once per model.

#include <functional>
#include <utility>
#include <vector>

#include "fascia/assembly/block_sparse_matrix.hpp"
#include "fascia/assembly/stencils.hpp"

namespace fascia {

class AssemblyPattern {
 public:
  /// The pattern (zero blocks) of the stiffness and consistent mass; every diagonal block is in it.
  BlockSparseMatrix matrix;

  /// The block table of the stencils declared under `key`; std::logic_error naming the key if
  /// none were (a potential that adds a Hessian it did not declare).
  const StencilBlocks& blocks(StencilKey key) const;
  bool has(StencilKey key) const;

 private:
  friend class PatternBuilder;
  std::vector<std::pair<StencilKey, StencilBlocks>> m_tables;  // sorted by key
};

/// The block tables of one kind of stencil, body by body, for a loop that walks the stencils of
/// several bodies in turn: looks a body's table up when the body changes. It changes itself on
/// that lookup, so it belongs to one thread: code on threads looks the table up before them.
class BodyStencilBlocks {
 public:
  /// `pattern` may be null when no Hessian is assembled (of() is then never called).
  BodyStencilBlocks(const AssemblyPattern* pattern, StencilKind kind) : m_pattern(pattern), m_kind(kind) {}

  /// The block indices of stencil s of body b (StencilBlocks::of).
  const int* of(int b, int s) {
    if (b != m_body) {
      m_table = &m_pattern->blocks({m_kind, b});
      m_body = b;
    }
    return m_table->of(s);
  }

 private:
  const AssemblyPattern* m_pattern;
  StencilKind m_kind;
  int m_body = -1;
  const StencilBlocks* m_table = nullptr;
};

class PatternBuilder {
 public:
  explicit PatternBuilder(int frame_count) : m_frames(frame_count) {}

  /// Declares the stencils of `key`. `make` is called only the first time a key is declared:
  /// potentials that share a key share its stencils (they must be the same).
  void declare(StencilKey key, const std::function<StencilTable()>& make);
  /// The pattern of every declared stencil, with their block tables.
  AssemblyPattern build() const;

 private:
  int m_frames;
  std::vector<std::pair<StencilKey, StencilTable>> m_tables;
};

}  // namespace fascia
