#pragma once
/// @file
/// Threaded, allocation-free evaluation of the frame elasticity (energy, gradient, assembled
/// Hessian, matrix-free Hessian product and its block diagonal) for the bodies the flat tables
/// cover (forces/elastic_tables.hpp: frame bodies without enhanced-strain cells). Same results as
/// forces/frame_elasticity.hpp to rounding, and identical bit for bit whatever the number of
/// threads: each chunk of points writes its own slots, a second pass sums them per frame or per
/// block in chunk order (the paper's figure 14 scheme). OpenMP threads over chunks, frames and
/// blocks; the workspace is allocated once.

#include <vector>

#include "fascia/forces/elastic_tables.hpp"
#include "fascia/forces/frame_elasticity.hpp"

namespace fascia {

struct PointScratch;
template <int N>
struct RunMatrices;
namespace kernel {
struct FrameState;
}

class ParallelElasticity {
 public:
  ParallelElasticity(const Model& model, const AssemblyPattern& pattern);

  const ElasticTables& tables() const { return m_tables; }
  /// Which bodies this evaluator covers (the others go through frame_elasticity.hpp).
  const std::vector<char>& covered_bodies() const { return m_covered; }

  /// Adds energy, gradient, magnitude and Hessian (per the request) of the covered bodies.
  void evaluate(const FrameRotations& rotations, const PotentialRequest& request);
  /// y += K x over the covered bodies (modes Off and Symmetric).
  void apply_hessian(const FrameRotations& rotations, GeometricStiffness mode, const VecX& x, VecX& y);
  /// Adds the 6x6 diagonal blocks of K of the covered bodies.
  void add_hessian_diagonal(const FrameRotations& rotations, GeometricStiffness mode, std::vector<Mat6>& blocks);

 private:
  template <class PointFn>
  void for_each_chunk(PointFn&& point);
  void reduce_frames(const std::vector<Vec6>& partial, VecX& out) const;
  /// The points [begin, end) of one run (same neighbours): forces into the chunk's slots, the
  /// summed stiffness into `run` and then into the pair slots. Returns their energy.
  template <int N>
  double evaluate_run(int begin, int end, const FrameRotations& r, const kernel::FrameState& fs,
                      const PotentialRequest& rq, PointScratch& scratch, RunMatrices<N>& run);
  template <int N>
  double evaluate_fixed_run(int begin, int end, const FrameRotations& r, const kernel::FrameState& fs,
                            const PotentialRequest& rq, PointScratch& scratch);
  /// evaluate_run with fixed-size matrices for small neighbour counts, dynamic ones otherwise.
  double evaluate_any_run(int begin, int end, const FrameRotations& r, const kernel::FrameState& fs,
                          const PotentialRequest& rq, PointScratch& scratch);
  /// The gauge stabilisation of point s (forces/gauge_stabilization.hpp): gradient into the
  /// chunk's slots, Hessian into the run's stiffness.
  template <int N>
  void add_point_stabilization(int s, const FrameRotations& r, double stiffness, GeometricStiffness mode,
                               const PotentialRequest& rq, PointScratch& scratch, RunMatrices<N>& run);

  const Model& m_model;
  ElasticTables m_tables;
  std::vector<char> m_covered;
  std::vector<double> m_stabilization;  ///< per body: kappa mu of its gauge stabilisation (0: none)
  // workspace
  std::vector<double> m_chunk_energy;
  std::vector<Vec6> m_frame_partial;
  std::vector<Vec6> m_magnitude_partial;
  std::vector<Mat6> m_pair_partial;
};

/// Threads used by the kernels (OpenMP's count; 1 without OpenMP).
int kernel_threads();
/// Sets the threads used by the kernels (n <= 0: leaves OpenMP's default, OMP_NUM_THREADS or all cores).
void set_kernel_threads(int n);

}  // namespace fascia
