#include "fascia/forces/elastic_tables.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>

#include "fascia/math/rotation.hpp"
#include "fascia/model/model.hpp"

namespace fascia {

namespace {

struct PointRef {
  int body;
  int index;
};

/// Points of the handled bodies, sorted by their (sorted) neighbour frames.
std::vector<PointRef> sorted_points(const Model& model) {
  std::vector<PointRef> refs;
  std::vector<std::vector<int>> keys;
  for (int b = 0; b < static_cast<int>(model.bodies.size()); ++b) {
    if (!kernel_handles_body(model, b)) continue;
    const IntegrationTable& t = model.bodies[b].points;
    for (int s = 0; s < t.size(); ++s) {
      std::vector<int> key(t.frame.begin() + t.begin(s), t.frame.begin() + t.end(s));
      std::sort(key.begin(), key.end());
      refs.push_back({b, s});
      keys.push_back(std::move(key));
    }
  }
  std::vector<int> order(refs.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return keys[a] < keys[b]; });
  std::vector<PointRef> sorted;
  sorted.reserve(refs.size());
  for (int k : order) sorted.push_back(refs[k]);
  return sorted;
}

int law_slot(ElasticTables& t, const ConstitutiveLaw* law) {
  for (std::size_t k = 0; k < t.laws.size(); ++k)
    if (t.laws[k] == law) return static_cast<int>(k);
  t.laws.push_back(law);
  const std::optional<LameParameters> stvk = law->stvk_parameters();
  t.lambda.push_back(stvk ? stvk->lambda : std::numeric_limits<double>::quiet_NaN());
  t.mu.push_back(stvk ? stvk->mu : std::numeric_limits<double>::quiet_NaN());
  return static_cast<int>(t.laws.size()) - 1;
}

void add_point(ElasticTables& t, const Model& model, const PointRef& ref) {
  const Body& body = model.bodies[ref.body];
  const IntegrationTable& it = body.points;
  t.point_body.push_back(ref.body);
  t.point_index.push_back(ref.index);
  t.volume.push_back(it.volume[ref.index]);
  t.point_law.push_back(law_slot(t, body.law.get()));
  // Entries in increasing frame order, so that points with the same neighbour set have the same
  // entry sequence (runs, below); entry_of_model_local keeps the model's order for the
  // stabilisation, which numbers the neighbours as the IntegrationTable does.
  const int first = it.begin(ref.index), n = it.end(ref.index) - first;
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return it.frame[first + a] < it.frame[first + b]; });
  std::vector<int> kernel_local(n);
  for (int k = 0; k < n; ++k) kernel_local[order[k]] = k;
  for (int k = 0; k < n; ++k) t.entry_of_model_local.push_back(t.entry_count() + kernel_local[k]);
  for (int k = 0; k < n; ++k) {
    const int e = first + order[k];
    const int i = it.frame[e];
    const Vec3 lever = model.rest_orientation[i] * it.local[e];
    t.entry_frame.push_back(i);
    t.weight.push_back(it.weight[e]);
    t.gradient.insert(t.gradient.end(), it.gradient[e].data(), it.gradient[e].data() + 3);
    t.rest_lever.insert(t.rest_lever.end(), lever.data(), lever.data() + 3);
  }
  t.entry_offset.push_back(t.entry_count());
}

bool same_neighbours(const ElasticTables& t, int s, int q) {
  const int n = t.entry_offset[s + 1] - t.entry_offset[s];
  if (t.entry_offset[q + 1] - t.entry_offset[q] != n) return false;
  return std::equal(t.entry_frame.begin() + t.entry_offset[s], t.entry_frame.begin() + t.entry_offset[s + 1],
                    t.entry_frame.begin() + t.entry_offset[q]);
}

/// Runs of the chunk [begin, end): maximal sequences of consecutive points with the same entry frames.
void add_chunk_runs(ElasticTables& t, int begin, int end) {
  for (int s = begin; s < end; ++s)
    if (s == begin || !same_neighbours(t, s - 1, s)) t.run_begin.push_back(s);
  t.chunk_run_begin.push_back(static_cast<int>(t.run_begin.size()));
}

/// Frame and pair slots of the chunk of points [begin, end).
void add_chunk_slots(ElasticTables& t, const BlockSparseMatrix& pattern, int begin, int end) {
  add_chunk_runs(t, begin, end);
  std::map<int, int> frame_slot;  // frame -> slot
  std::map<int, int> pair_slot;   // block -> slot
  for (int s = begin; s < end; ++s) {
    const int first = t.entry_offset[s], n = t.entry_offset[s + 1] - first;
    for (int k = 0; k < n; ++k) {
      const int i = t.entry_frame[first + k];
      auto [it, added] = frame_slot.try_emplace(i, t.slot_count());
      if (added) t.slot_frame.push_back(i);
      t.entry_slot.push_back(it->second);
    }
    for (int k = 0; k < n; ++k)
      for (int l = 0; l < n; ++l) {
        const int block = pattern.block_index(t.entry_frame[first + k], t.entry_frame[first + l]);
        auto [it, added] = pair_slot.try_emplace(block, t.pair_slot_count());
        if (added) t.pair_slot_block.push_back(block);
        t.pair_table.push_back(it->second);
      }
    t.pair_table_offset.push_back(static_cast<int>(t.pair_table.size()));
  }
  t.chunk_begin.push_back(end);
  t.chunk_slot_begin.push_back(t.slot_count());
  t.chunk_pair_begin.push_back(t.pair_slot_count());
}

/// CSR inverse of `owner` (slot -> owner): for each owner its slots, in slot (= chunk) order.
void invert(const std::vector<int>& owner, int owners, std::vector<int>& offset, std::vector<int>& slots) {
  offset.assign(owners + 1, 0);
  for (int o : owner) ++offset[o + 1];
  std::partial_sum(offset.begin(), offset.end(), offset.begin());
  slots.assign(owner.size(), 0);
  std::vector<int> fill(offset.begin(), offset.end() - 1);
  for (int k = 0; k < static_cast<int>(owner.size()); ++k) slots[fill[owner[k]]++] = k;
}

}  // namespace

bool kernel_handles_body(const Model& model, int body) {
  const Body& b = model.bodies[body];
  return !b.fem && b.points.size() > 0 && b.strain_cells.size() == 0 && b.law;
}

ElasticTables build_elastic_tables(const Model& model, const AssemblyPattern& pattern, int chunk_points) {
  ElasticTables t;
  for (const PointRef& ref : sorted_points(model)) add_point(t, model, ref);
  for (int begin = 0; begin < t.point_count(); begin += chunk_points)
    add_chunk_slots(t, pattern.matrix, begin, std::min(t.point_count(), begin + chunk_points));
  t.run_begin.push_back(t.point_count());
  invert(t.slot_frame, model.frame_count(), t.frame_slot_offset, t.frame_slots);
  for (int i = 0; i < model.frame_count(); ++i) t.diagonal_block.push_back(pattern.matrix.block_index(i, i));
  invert(t.pair_slot_block, pattern.matrix.block_count(), t.block_slot_offset, t.block_slots);
  return t;
}

}  // namespace fascia
