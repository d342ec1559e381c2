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

class ParallelElasticity {
 public:
  ParallelElasticity(const Model& model, const AssemblyPattern& pattern);

  const ElasticTables& tables() const { return m_tables; }
  /// Which bodies this evaluator covers (the others go through frame_elasticity.hpp).
  const std::vector<char>& covered_bodies() const { return m_covered; }

  /// Adds energy, gradient, magnitude and Hessian (per the request) of the covered bodies.
  void evaluate(const FrameRotations& rotations, const ElasticRequest& request);
  /// y += K x over the covered bodies (modes Off and Symmetric).
  void apply_hessian(const FrameRotations& rotations, GeometricStiffness mode, const VecX& x, VecX& y);
  /// Adds the 6x6 diagonal blocks of K of the covered bodies.
  void add_hessian_diagonal(const FrameRotations& rotations, GeometricStiffness mode, std::vector<Mat6>& blocks);

 private:
  template <class PointFn>
  void for_each_chunk(PointFn&& point);
  void reduce_frames(const std::vector<Vec6>& partial, VecX& out) const;

  const Model& m_model;
  ElasticTables m_tables;
  std::vector<char> m_covered;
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
