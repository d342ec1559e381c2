#pragma once
/// @file
/// Threaded, allocation-free evaluation of the frame elasticity (energy, gradient, assembled
/// Hessian, matrix-free Hessian product and its block diagonal) for the bodies the flat tables
/// cover (forces/elastic_tables.hpp: frame bodies without enhanced-strain cells). Same results as
/// forces/frame_elasticity.hpp to rounding (both evaluate a point with forces/point_kernel.hpp), and identical bit for bit whatever the number of
/// threads: each chunk of points writes its own slots, a second pass sums them per frame or per
/// block in chunk order (the paper's figure 14 scheme). OpenMP threads over chunks, frames and
/// blocks. The evaluator is immutable once built; its evaluations write only into the workspace
/// that the caller passes (made once by make_workspace, so that a time loop does not allocate).

#include <memory>
#include <vector>

#include "fascia/forces/elastic_tables.hpp"
#include "fascia/forces/frame_elasticity.hpp"

namespace fascia {

struct PointScratch;
template <int N>
struct RunMatrices;
namespace kernel {
struct FrameStates;
}

/// The storage of ParallelElasticity's evaluations: each chunk's partial sums (its frame and pair
/// slots, its energy) and one scratch per OpenMP thread.
struct ElasticWorkspace {
  ElasticWorkspace();
  ElasticWorkspace(ElasticWorkspace&&) noexcept;
  ElasticWorkspace& operator=(ElasticWorkspace&&) noexcept;
  ~ElasticWorkspace();

  std::vector<double> chunk_energy;
  std::vector<Vec6> frame_partial;
  std::vector<Vec6> magnitude_partial;
  std::vector<Mat6> pair_partial;
  std::vector<std::unique_ptr<PointScratch>> threads;  ///< index: omp_get_thread_num()
};

class ParallelElasticity {
 public:
  ParallelElasticity(const Model& model, const AssemblyPattern& pattern);

  /// The storage its evaluations write, sized for these tables and the current thread count (a
  /// later, larger thread count adds scratch once).
  ElasticWorkspace make_workspace() const;

  const ElasticTables& tables() const { return m_tables; }
  /// Which bodies this evaluator covers (the others go through frame_elasticity.hpp).
  const std::vector<char>& covered_bodies() const { return m_covered; }

  /// Adds energy, gradient, magnitude and Hessian (per the request) of the covered bodies.
  void evaluate(const FrameRotations& rotations, const PotentialRequest& request, ElasticWorkspace& work) const;
  /// y += K x over the covered bodies (modes Off and Symmetric).
  void apply_hessian(const FrameRotations& rotations, GeometricStiffness mode, const VecX& x, VecX& y,
                     ElasticWorkspace& work) const;
  /// Adds the 6x6 diagonal blocks of K of the covered bodies.
  void add_hessian_diagonal(const FrameRotations& rotations, GeometricStiffness mode, std::vector<Mat6>& blocks,
                            ElasticWorkspace& work) const;

 private:
  template <class PointFn>
  void for_each_chunk(ElasticWorkspace& work, PointFn&& point) const;
  /// Sizes a thread's scratch for these tables (once: it keeps its storage).
  void prepare_scratch(PointScratch& scratch) const;
  void reduce_frames(const std::vector<Vec6>& partial, VecX& out) const;
  /// The points [begin, end) of one run (same neighbours): forces into the chunk's slots, the
  /// summed stiffness into `run` and then into the pair slots. Returns their energy.
  template <int N>
  double evaluate_run(int begin, int end, const FrameRotations& r, const kernel::FrameStates& fs,
                      const PotentialRequest& rq, PointScratch& scratch, RunMatrices<N>& run,
                      ElasticWorkspace& work) const;
  template <int N>
  double evaluate_fixed_run(int begin, int end, const FrameRotations& r, const kernel::FrameStates& fs,
                            const PotentialRequest& rq, PointScratch& scratch, ElasticWorkspace& work) const;
  /// evaluate_run with fixed-size matrices for small neighbour counts, dynamic ones otherwise.
  double evaluate_any_run(int begin, int end, const FrameRotations& r, const kernel::FrameStates& fs,
                          const PotentialRequest& rq, PointScratch& scratch, ElasticWorkspace& work) const;
  /// The gauge stabilisation of point s (forces/gauge_stabilization.hpp): gradient into the
  /// chunk's slots, Hessian into the run's stiffness.
  template <int N>
  void add_point_stabilization(int s, const FrameRotations& r, double stiffness, GeometricStiffness mode,
                               const PotentialRequest& rq, PointScratch& scratch, RunMatrices<N>& run,
                               ElasticWorkspace& work) const;
  /// The same for the points [begin, end) of a run, of one body: summed by run_stabilization when
  /// they are one range of the body's table, point by point otherwise.
  template <int N>
  void add_run_stabilization(int begin, int end, const FrameRotations& r, double stiffness, GeometricStiffness mode,
                             const PotentialRequest& rq, PointScratch& scratch, RunMatrices<N>& run,
                             ElasticWorkspace& work) const;

  const Model& m_model;
  ElasticTables m_tables;
  std::vector<char> m_covered;
  /// Per kernel point: it continues the last point's range of its body's table (the runs whose
  /// stabilisation run_stabilization sums at once).
  std::vector<char> m_continues_table_range;
  std::vector<double> m_stabilization;  ///< per body: kappa mu of its gauge stabilisation (0: none)
  int m_max_neighbours = 0;
  std::vector<char> m_neighbour_counts;  ///< [n]: some stabilised point has n neighbours
};

/// Threads used by the kernels (OpenMP's count; 1 without OpenMP).
int kernel_threads();
/// Sets the threads used by the kernels (n <= 0: leaves OpenMP's default, OMP_NUM_THREADS or all cores).
void set_kernel_threads(int n);

}  // namespace fascia
