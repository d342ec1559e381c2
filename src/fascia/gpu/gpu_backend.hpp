#pragma once
/// @file
/// The CUDA backend's public interface (docs/architecture.md, "CUDA backend"): a model's flat
/// tables uploaded once, the state resident on the device, and on the device the elastic
/// gradient, the matrix-free stiffness product and one linearised implicit Euler step with a
/// block-Jacobi preconditioned CG (SPEC figure 14). Double precision throughout.
///
/// Plain C++ (pimpl): no CUDA type appears here. Available when the library fascia_cuda is built
/// (CMake option FASCIA_CUDA; the compile definition FASCIA_HAVE_CUDA is then set for users).
///
/// Supported models (others are rejected by the constructor with std::invalid_argument, see
/// gpu::check_supported): frame-based bodies with StVK, no enhanced-strain cells, no gauge
/// stabilisation, gravity and region (frame) loads but no point loads, lumped mass,
/// geometric stiffness off or symmetric, any constraints.

#include <memory>
#include <string>

#include "fascia/model/model.hpp"
#include "fascia/model/state.hpp"

namespace fascia {

/// True when a CUDA device can be used; otherwise `why` (if given) starts with "no CUDA device".
/// Never throws, also without a driver.
bool cuda_device_available(std::string* why = nullptr);

struct GpuStepTimings {
  double total_ms = 0.0;  ///< wall time of the step, host to host (includes waiting for the device)
  int cg_iterations = 0;  ///< CG iterations done (fewer than asked when the tolerance was met)
};

class GpuSimulation {
 public:
  /// Builds and uploads the tables and uploads the rest state. Throws std::invalid_argument
  /// for an unsupported model and std::runtime_error (with the CUDA call and its error string)
  /// when no device can be used. The model must outlive the simulation.
  explicit GpuSimulation(const Model& model);
  ~GpuSimulation();
  GpuSimulation(const GpuSimulation&) = delete;
  GpuSimulation& operator=(const GpuSimulation&) = delete;

  /// Copies a state to the device (positions, orientations, velocities, time).
  void upload(const State& state);
  /// Copies the resident state back (time and step as advanced by step()).
  void download(State& state) const;
  /// Gradient of the potential (elasticity plus gravity and frame loads) at the resident state;
  /// returns the potential.
  double gradient(VecX& g);
  /// y = K x at the resident state (elastic plus load stiffness); mode Off or Symmetric.
  void apply_stiffness(GeometricStiffness mode, const VecX& x, VecX& y);
  /// One linearised implicit Euler step with the model's solver options (dt, Rayleigh factors,
  /// geometric stiffness, preconditioner, linear_tolerance), as ImplicitEuler with
  /// max_iterations 1 and linear_solver cg_matrix_free. cg_iterations > 0 overrides
  /// linear_max_iterations (0 there: 10 x DOF). The new state stays on the device.
  GpuStepTimings step(int cg_iterations = 0);

  int frame_count() const;
  int point_count() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace fascia
