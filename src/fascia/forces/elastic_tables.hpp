#pragma once
/// @file
/// Flat tables of the integration points for the threaded elasticity kernel
/// (forces/parallel_elasticity.hpp), built once from a Model and its assembly pattern.
///
/// Structure of arrays (forces/point_kernel.hpp reads them): per point its volume and law; per neighbour entry its frame, weight
/// \f$w_{is}\f$, rest gradient \f$g_{is}\f$ and rest lever \f$\bar R_i \bar l_{is} = \bar p_s - \bar x_i\f$
/// (the lever arm of a state is \f$a_{is} = C_i \bar R_i \bar l_{is}\f$, so \f$\bar l\f$ itself is not
/// needed). Points are sorted by their neighbour sets, so that points sharing frames are adjacent.
///
/// Race-free, deterministic accumulation (the paper's scheme of figure 14, by chunks): the points
/// are cut into fixed chunks of consecutive points. Each chunk writes its partial forces into its
/// own slots, one per frame it touches, and its partial stiffness into one slot per frame pair it
/// touches; a second pass sums, for each frame (each block), the slots of the chunks that touch it
/// through an indirection table, in chunk order. The chunking does not depend on the number of
/// threads, so the results are identical bit for bit whatever the thread count.

#include <memory>
#include <vector>

#include "fascia/assembly/assembly_pattern.hpp"
#include "fascia/forces/point_kernel.hpp"
#include "fascia/material/constitutive_law.hpp"

namespace fascia {

struct Model;

/// Points per chunk: large enough that a chunk's slots are few relative to its points, small
/// enough for load balance.
inline constexpr int kElasticChunkPoints = 128;

struct ElasticTables {
  // --- points, in kernel order ---
  std::vector<int> point_body;   ///< model body of each point
  std::vector<int> point_index;  ///< index of the point in its body's IntegrationTable
  std::vector<double> volume;
  std::vector<int> point_law;    ///< index into `laws`
  /// Distinct laws; an StVK law's Lamé constants are in `lambda` / `mu` (other laws: NaN there,
  /// evaluated through the ConstitutiveLaw interface).
  std::vector<const ConstitutiveLaw*> laws;
  std::vector<double> lambda, mu;
  std::vector<int> entry_offset = {0};  ///< entries of point s: [entry_offset[s], entry_offset[s + 1])

  // --- neighbour entries (SoA) ---
  std::vector<int> entry_frame;
  std::vector<double> weight;
  std::vector<double> gradient;    ///< rest gradient of the weight, 3 per entry
  std::vector<double> rest_lever;  ///< rest lever \f$\bar p_s - \bar x_i\f$, 3 per entry
  std::vector<int> entry_slot;     ///< frame slot of the entry in its chunk (global slot index)
  /// A point's entries are in increasing frame order; entry_of_model_local[entry_offset[s] + k]
  /// is the entry of its k-th neighbour in the model's IntegrationTable order.
  std::vector<int> entry_of_model_local;

  // --- chunks ---
  std::vector<int> chunk_begin = {0};  ///< points of chunk c: [chunk_begin[c], chunk_begin[c + 1])
  std::vector<int> chunk_slot_begin = {0};  ///< frame slots of chunk c
  std::vector<int> slot_frame;              ///< frame of each slot
  /// Runs: maximal sequences of consecutive points of one chunk with the same neighbour frames
  /// (hence the same pair slots), so that their stiffness is summed before it is scattered. Run r
  /// is the points [run_begin[r], run_begin[r + 1]); the runs of chunk c are
  /// [chunk_run_begin[c], chunk_run_begin[c + 1]).
  std::vector<int> run_begin;
  std::vector<int> chunk_run_begin = {0};
  std::vector<int> chunk_pair_begin = {0};  ///< pair slots of chunk c
  std::vector<int> pair_slot_block;         ///< block (in the pattern) of each pair slot
  /// Per point, its n x n table of pair slots (entry k * n + l: pair (k, l)), at pair_table_offset.
  std::vector<int> pair_table_offset = {0};
  std::vector<int> pair_table;

  // --- reductions ---
  std::vector<int> frame_slot_offset;  ///< slots of frame i: frame_slots[frame_slot_offset[i] ...]
  std::vector<int> frame_slots;
  std::vector<int> block_slot_offset;  ///< pair slots of block b
  std::vector<int> block_slots;
  std::vector<int> diagonal_block;     ///< block index of (i, i) per frame

  int point_count() const { return static_cast<int>(volume.size()); }
  int entry_count() const { return static_cast<int>(entry_frame.size()); }
  int chunk_count() const { return static_cast<int>(chunk_begin.size()) - 1; }
  int slot_count() const { return static_cast<int>(slot_frame.size()); }
  int pair_slot_count() const { return static_cast<int>(pair_slot_block.size()); }
  bool empty() const { return volume.empty(); }
  /// The tables as forces/point_kernel.hpp reads them.
  kernel::PointTables view() const {
    return {entry_offset.data(), entry_frame.data(), weight.data(), gradient.data(), rest_lever.data(), volume.data()};
  }
};

/// True if the kernel handles this body: a frame body whose points carry no enhanced-strain cells.
bool kernel_handles_body(const Model& model, int body);

/// Builds the tables of every body the kernel handles.
ElasticTables build_elastic_tables(const Model& model, const AssemblyPattern& pattern,
                                   int chunk_points = kElasticChunkPoints);

}  // namespace fascia
