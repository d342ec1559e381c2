#include "fascia/forces/element_colouring.hpp"

#include <algorithm>
#include <cstddef>
#include <stdexcept>

namespace fascia {

namespace {

int element_count(const std::vector<int>& frames, int per_element) {
  if (per_element <= 0 || frames.size() % static_cast<std::size_t>(per_element) != 0)
    throw std::invalid_argument("colour_element_runs: the frame list is not a whole number of elements");
  return static_cast<int>(frames.size() / static_cast<std::size_t>(per_element));
}

/// Calls fn(frame) for every frame of every element of run r.
template <class Fn>
void for_each_run_frame(const ElementColouring& c, const std::vector<int>& frames, int per_element, int run, Fn&& fn) {
  for (int i = c.run_begin(run); i < c.run_end(run); ++i) {
    const std::size_t first = static_cast<std::size_t>(c.element(i)) * static_cast<std::size_t>(per_element);
    for (std::size_t k = first; k < first + static_cast<std::size_t>(per_element); ++k) fn(frames[k]);
  }
}

bool is_permutation_of(const std::vector<int>& order, int count) {
  if (static_cast<int>(order.size()) != count) return false;
  std::vector<char> seen(static_cast<std::size_t>(count), 0);
  for (int e : order) {
    if (e < 0 || e >= count || seen[static_cast<std::size_t>(e)]) return false;
    seen[static_cast<std::size_t>(e)] = 1;
  }
  return true;
}

/// The smallest colour not in `used` (sorted, duplicates allowed).
int smallest_free_colour(const std::vector<int>& used) {
  int c = 0;
  for (int u : used) {
    if (u == c) ++c;
    else if (u > c) break;
  }
  return c;
}

/// Runs grouped by colour, each colour in run order.
void group_by_colour(const std::vector<int>& colour_of, int colours, ElementColouring& out) {
  out.offset.assign(static_cast<std::size_t>(colours) + 1, 0);
  for (int c : colour_of) ++out.offset[static_cast<std::size_t>(c) + 1];
  for (std::size_t c = 0; c < static_cast<std::size_t>(colours); ++c) out.offset[c + 1] += out.offset[c];
  out.runs.resize(colour_of.size());
  std::vector<int> next(out.offset.begin(), out.offset.end() - 1);
  for (std::size_t r = 0; r < colour_of.size(); ++r)
    out.runs[static_cast<std::size_t>(next[static_cast<std::size_t>(colour_of[r])]++)] = static_cast<int>(r);
}

}  // namespace

ElementColouring colour_element_runs(const std::vector<int>& frames, int per_element, int frame_count,
                                     int run_length, std::vector<int> order) {
  if (run_length < 1) throw std::invalid_argument("colour_element_runs: a run needs at least one element");
  ElementColouring out;
  out.elements = element_count(frames, per_element);
  out.run_length = run_length;
  if (order.empty()) {
    order.resize(static_cast<std::size_t>(out.elements));
    for (int e = 0; e < out.elements; ++e) order[static_cast<std::size_t>(e)] = e;
  }
  if (!is_permutation_of(order, out.elements))
    throw std::invalid_argument("colour_element_runs: the order is not a permutation of the elements");
  out.order = std::move(order);
  const int runs = (out.elements + run_length - 1) / run_length;
  std::vector<int> colour_of(static_cast<std::size_t>(runs), 0);
  std::vector<std::vector<int>> taken(static_cast<std::size_t>(frame_count));  // colours of the runs at each frame
  std::vector<int> used;
  int colours = 0;
  for (int r = 0; r < runs; ++r) {
    used.clear();
    for_each_run_frame(out, frames, per_element, r, [&](int f) {
      const std::vector<int>& t = taken.at(static_cast<std::size_t>(f));
      used.insert(used.end(), t.begin(), t.end());
    });
    std::sort(used.begin(), used.end());
    const int c = smallest_free_colour(used);
    colour_of[static_cast<std::size_t>(r)] = c;
    colours = std::max(colours, c + 1);
    for_each_run_frame(out, frames, per_element, r, [&](int f) {
      std::vector<int>& t = taken[static_cast<std::size_t>(f)];
      if (t.empty() || t.back() != c) t.push_back(c);
    });
  }
  group_by_colour(colour_of, colours, out);
  return out;
}

bool is_valid_colouring(const ElementColouring& colouring, const std::vector<int>& frames, int per_element,
                        int frame_count) {
  const int count = element_count(frames, per_element);
  if (colouring.elements != count || colouring.run_length < 1 || !is_permutation_of(colouring.order, count)) return false;
  const int runs = (count + colouring.run_length - 1) / colouring.run_length;
  const std::vector<int>& offset = colouring.offset;
  if (static_cast<int>(colouring.runs.size()) != runs || offset.empty() || offset.front() != 0 || offset.back() != runs)
    return false;
  std::vector<char> seen(static_cast<std::size_t>(runs), 0);
  std::vector<int> run_at(static_cast<std::size_t>(frame_count), -1);     // the last run that used a frame
  std::vector<int> colour_at(static_cast<std::size_t>(frame_count), -1);  // and its colour
  for (int c = 0; c < colouring.colours(); ++c)
    for (int i = offset[static_cast<std::size_t>(c)]; i < offset[static_cast<std::size_t>(c) + 1]; ++i) {
      const int r = colouring.runs[static_cast<std::size_t>(i)];
      if (r < 0 || r >= runs || seen[static_cast<std::size_t>(r)]) return false;
      seen[static_cast<std::size_t>(r)] = 1;
      bool valid = true;
      for_each_run_frame(colouring, frames, per_element, r, [&](int frame) {
        if (frame < 0 || frame >= frame_count) {
          valid = false;
          return;
        }
        if (colour_at[static_cast<std::size_t>(frame)] == c && run_at[static_cast<std::size_t>(frame)] != r) valid = false;
        colour_at[static_cast<std::size_t>(frame)] = c;
        run_at[static_cast<std::size_t>(frame)] = r;
      });
      if (!valid) return false;
    }
  return true;
}

}  // namespace fascia
