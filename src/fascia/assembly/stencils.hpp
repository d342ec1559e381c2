#pragma once
/// @file
/// Stencils: the groups of frames that one unit of a potential couples (an integration point and
/// its neighbour frames, a strain cell, an FEM or shell element, an interface pair to come). Every
/// pair of frames of a stencil is a block of the system matrices; a potential adds the local
/// Hessian of stencil s through its block table, which the assembler builds once
/// (assembly_pattern.hpp), so that assembly is a plain add without searching.

#include <compare>
#include <string>
#include <vector>

namespace fascia {

/// What a body's stencil set is made of. Potentials of one body that use the same kind share one
/// table (the frame elasticity, the gauge stabilisation and the consistent mass all work on the
/// integration points).
/// InterfacePoints: the quadrature points of a tissue's interface with its organs, each coupling
/// the tissue's frames and the organ's that skin it (body = the tissue).
/// GrabSprings: the material points that interactive springs pull (Model::grabs; body 0 holds
/// all of them).
enum class StencilKind { IntegrationPoints, StrainCells, Elements, InterfacePoints, GrabSprings };

struct StencilKey {
  StencilKind kind = StencilKind::IntegrationPoints;
  int body = 0;  ///< index in Model::bodies
  friend auto operator<=>(const StencilKey&, const StencilKey&) = default;
};

/// "integration points of body 2", for messages.
std::string describe(StencilKey key);

/// The frames of each stencil: stencil s couples frame[offset[s], offset[s + 1]).
struct StencilTable {
  std::vector<int> offset = {0};
  std::vector<int> frame;

  int size() const { return static_cast<int>(offset.size()) - 1; }
  int frames_of(int s) const { return offset[s + 1] - offset[s]; }
  /// Appends one stencil with frames [first, last).
  template <class It>
  void add(It first, It last) {
    frame.insert(frame.end(), first, last);
    offset.push_back(static_cast<int>(frame.size()));
  }
};

/// The block index of every ordered pair of frames of each stencil: with n = frames_of(s),
/// of(s)[k * n + l] is the block of (frame k, frame l) of stencil s.
struct StencilBlocks {
  std::vector<int> offset = {0};
  std::vector<int> block;

  const int* of(int s) const { return block.data() + offset[s]; }
};

}  // namespace fascia
