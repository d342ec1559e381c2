#pragma once
/// @file
/// Host side of the CUDA backend: the flat structure-of-arrays tables of SPEC figure 14, built
/// once from a Model (per entry, per point, per frame, and the frame -> entry indirection used
/// by the deterministic per-frame reductions), plus a CPU execution of the backend's algorithm
/// with the very per-item functions of device_math.hpp that the kernels run. Plain C++ (Eigen),
/// built whether or not CUDA is available, so that the scheme is tested on any machine.

#include <string>
#include <vector>

#include "fascia/gpu/flat_layout.hpp"
#include "fascia/model/model.hpp"
#include "fascia/model/state.hpp"

namespace fascia::gpu {

/// Throws std::invalid_argument naming the first feature of `model` the backend does not
/// support: FEM bodies, laws other than StVK, enhanced-strain cells, gauge stabilisation,
/// point loads, the consistent mass, geometric stiffness `full`.
void check_supported(const Model& model);

/// Builds the tables (after check_supported). The indirection lists, for frame i, the entries
/// whose frame is i in ascending entry order, so every reduction sums in a fixed order.
FlatTables build_flat_tables(const Model& model);

/// Flat state: displacement (3 per frame), orientation (w, x, y, z) and velocity (6 per frame).
struct FlatState {
  std::vector<double> u, q, v;
};
FlatState flatten(const State& state);
/// Writes u, q, v back (time and step are left alone).
void unflatten(const FlatState& flat, State& state);

/// Targets of the prescribed DOF at the end of a step ending at `time_end`
/// (implicit_euler.cpp prescribed_velocities): target_u (3 per frame, meaningful on prescribed
/// translations) and target_q (4 per frame, all zero where the orientation is not prescribed).
void prescribed_targets(const Model& model, double time_end, std::vector<double>& target_u,
                        std::vector<double>& target_q);

/// The backend's algorithm run on the CPU with the device_math functions, loop for loop as the
/// kernels of gpu_backend.cu run it (reference for the device and documentation of the scheme).
class FlatReference {
 public:
  explicit FlatReference(const Model& model);
  void set_state(const State& state);
  void get_state(State& state) const;
  /// Gradient of the potential (elasticity plus external loads) at the state; returns it.
  double gradient(VecX& g);
  /// y = K x (elastic plus external load stiffness), modes Off or Symmetric.
  void apply_stiffness(GeometricStiffness mode, const VecX& x, VecX& y);
  /// One linearised implicit Euler step; cg_iterations <= 0: the model's linear_max_iterations
  /// (0 there: 10 x DOF). Returns the CG iterations done.
  int step(int cg_iterations);

 private:
  void update_frames(const std::vector<double>& u, const std::vector<double>& q);
  void stresses();
  void hessian_product(bool geometric, const double* x, const unsigned char* mask, double* y);

  const Model& m_model;
  FlatTables m_tables;
  TableView m_view;
  FlatState m_state;
  double m_time = 0.0;
  std::vector<double> m_u, m_R, m_Rrest, m_C, m_D;  // frames of the evaluated state
  std::vector<double> m_F, m_S, m_P, m_energy, m_partial;
  FrameView frame_view() const;
};

}  // namespace fascia::gpu
