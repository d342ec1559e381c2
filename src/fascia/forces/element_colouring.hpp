#pragma once
/// @file
/// Runs of consecutive elements (in the mesh's order, or in an order given for locality) split into colours such that no two runs of a colour share a
/// frame: the runs of one colour add their elements' gradients and Hessian blocks on threads,
/// without a race and without a buffer of results, each run in element order (the locality of
/// the mesh's numbering is kept). Every sum is formed in the same order whatever the number of
/// threads: colour by colour, run by run, element by element.
///
/// Greedy colouring in run order: each run takes the smallest colour that no earlier run sharing
/// one of its frames has. A mesh numbered along its length has its runs conflict with a few
/// neighbouring runs only, so a few colours hold many runs each.

#include <vector>

namespace fascia {

struct ElementColouring {
  int elements = 0;            ///< elements coloured
  int run_length = 1;          ///< elements a run (the last run may be shorter)
  std::vector<int> order;      ///< the element at each position (a permutation; runs are of positions)
  std::vector<int> runs;       ///< run indices, colour by colour, each colour in increasing order
  std::vector<int> offset{0};  ///< colour c holds runs[offset[c], offset[c + 1])
  int colours() const { return static_cast<int>(offset.size()) - 1; }
  int run_begin(int run) const { return run * run_length; }
  int run_end(int run) const { return run * run_length + run_length < elements ? run * run_length + run_length : elements; }
  int element(int position) const { return order[static_cast<std::size_t>(position)]; }
};

/// Colours the runs of `run_length` consecutive positions of `order` (a permutation of the
/// elements; empty: element order) of the elements whose frames are
/// `frames[e * per_element + a]` (a < per_element), frame indices in [0, frame_count). Throws
/// std::invalid_argument for a frame list that is not whole elements, a run length below 1 or an
/// order that is not a permutation.
ElementColouring colour_element_runs(const std::vector<int>& frames, int per_element, int frame_count,
                                     int run_length, std::vector<int> order = {});

/// Whether `order` is a permutation, every run appears once and no two runs of a colour share a
/// frame.
bool is_valid_colouring(const ElementColouring& colouring, const std::vector<int>& frames, int per_element,
                        int frame_count);

}  // namespace fascia
