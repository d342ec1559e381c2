#pragma once
/// @file
/// The flat tables of the CUDA backend as host vectors (no Eigen, no CUDA: included by both
/// the host code and gpu_kernels.cu).

#include <vector>

#include "fascia/gpu/device_math.hpp"

namespace fascia::gpu {

/// The flat tables; every body's integration points are concatenated (global entry indices).
struct FlatTables {
  int frames = 0;
  int points = 0;
  int entries = 0;
  std::vector<int> entry_frame;
  std::vector<double> weight, gradient, rest_lever;  // gradient, rest_lever (Rrest l-bar): 3 per entry
  std::vector<int> point_offset = {0};
  std::vector<double> volume, lambda, mu;
  std::vector<int> slot_offset, slots;
  std::vector<double> rest_quat;  // 4 per frame, (w, x, y, z)
  std::vector<double> mass, first_moment, inertia, frame_force;
  std::vector<unsigned char> prescribed;
  double gravity[3] = {0.0, 0.0, 0.0};

  /// Raw pointers into these vectors.
  TableView view() const {
    TableView v;
    v.frames = frames;
    v.points = points;
    v.entries = entries;
    v.entry_frame = entry_frame.data();
    v.weight = weight.data();
    v.gradient = gradient.data();
    v.rest_lever = rest_lever.data();
    v.point_offset = point_offset.data();
    v.volume = volume.data();
    v.lambda = lambda.data();
    v.mu = mu.data();
    v.slot_offset = slot_offset.data();
    v.slots = slots.data();
    v.rest_quat = rest_quat.data();
    v.mass = mass.data();
    v.first_moment = first_moment.data();
    v.inertia = inertia.data();
    v.frame_force = frame_force.data();
    v.prescribed = prescribed.data();
    for (int k = 0; k < 3; ++k) v.gravity[k] = gravity[k];
    return v;
  }
};

/// Parameters of one linearised implicit Euler step (from the model's SolverOptions).
struct StepParams {
  double h = 0.01;
  double alpha = 0.0;        ///< Rayleigh mass factor
  double beta = 0.0;         ///< Rayleigh stiffness factor
  double tolerance = 1e-12;  ///< CG relative residual
  int max_iterations = 60;   ///< CG iterations at most
  bool geometric = true;     ///< stiffness mode Symmetric (false: Off)
  bool diagonal_only = false;  ///< preconditioner jacobi instead of block_jacobi
};

}  // namespace fascia::gpu
