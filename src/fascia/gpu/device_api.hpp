#pragma once
/// @file
/// The boundary between the host code (gpu_backend.cpp, Eigen and the Model) and the kernels
/// (gpu_kernels.cu, compiled by nvcc without Eigen): plain arrays in, plain arrays out.

#include <string>

#include "fascia/gpu/flat_layout.hpp"

namespace fascia::gpu {

/// True when a CUDA device can be used; otherwise `why` (if given) says why not.
bool device_available(std::string* why);

/// Device copies of the tables, the resident state and the work buffers of one model.
class DeviceSimulation {
 public:
  /// Uploads the tables (once) and allocates every buffer. Throws std::runtime_error naming the
  /// failed CUDA call and its error string.
  explicit DeviceSimulation(const FlatTables& tables);
  ~DeviceSimulation();
  DeviceSimulation(const DeviceSimulation&) = delete;
  DeviceSimulation& operator=(const DeviceSimulation&) = delete;

  /// u: 3 per frame, q: 4 per frame (w, x, y, z), v: 6 per frame.
  void upload_state(const double* u, const double* q, const double* v);
  void download_state(double* u, double* q, double* v) const;
  /// Targets of the prescribed DOF (prescribed_targets): 3 and 4 per frame.
  void set_targets(const double* target_u, const double* target_q);
  /// Gradient (6 per frame) of elasticity plus external loads at the resident state; returns the potential.
  double gradient(double* g);
  /// y = K x at the resident state (elastic plus external load stiffness); geometric: Symmetric, else Off.
  void apply_stiffness(bool geometric, const double* x, double* y);
  /// One linearised implicit Euler step on the device; the new state stays resident. Returns
  /// the CG iterations done (waits for the device).
  int step(const StepParams& params);

 private:
  struct Impl;
  Impl* m_impl;
};

}  // namespace fascia::gpu
