#include "fascia/gpu/gpu_backend.hpp"

#include <chrono>
#include <stdexcept>

#include "fascia/gpu/device_api.hpp"
#include "fascia/gpu/flat_tables.hpp"

namespace fascia {

bool cuda_device_available(std::string* why) {
  try {
    return gpu::device_available(why);
  } catch (const std::exception& e) {
    if (why) *why = std::string("no CUDA device: ") + e.what();
    return false;
  }
}

struct GpuSimulation::Impl {
  const Model& model;
  gpu::FlatTables tables;
  gpu::DeviceSimulation device;
  double time = 0.0;
  int step = 0;
  std::vector<double> target_u, target_q;  // last uploaded targets of the prescribed DOF

  explicit Impl(const Model& m) : model(m), tables(gpu::build_flat_tables(m)), device(tables) {}
};

GpuSimulation::GpuSimulation(const Model& model) : m_impl(std::make_unique<Impl>(model)) {
  upload(make_rest_state(model));
}

GpuSimulation::~GpuSimulation() = default;

void GpuSimulation::upload(const State& state) {
  if (state.frame_count() != m_impl->tables.frames)
    throw std::invalid_argument("GpuSimulation::upload: the state has " + std::to_string(state.frame_count()) +
                                " frames, the model " + std::to_string(m_impl->tables.frames));
  const gpu::FlatState flat = gpu::flatten(state);
  m_impl->device.upload_state(flat.u.data(), flat.q.data(), flat.v.data());
  m_impl->time = state.time;
  m_impl->step = state.step;
}

void GpuSimulation::download(State& state) const {
  const int n = m_impl->tables.frames;
  gpu::FlatState flat;
  flat.u.resize(3 * n);
  flat.q.resize(4 * n);
  flat.v.resize(6 * n);
  m_impl->device.download_state(flat.u.data(), flat.q.data(), flat.v.data());
  gpu::unflatten(flat, state);
  state.time = m_impl->time;
  state.step = m_impl->step;
}

double GpuSimulation::gradient(VecX& g) {
  g.setZero(6 * m_impl->tables.frames);
  return m_impl->device.gradient(g.data());
}

void GpuSimulation::apply_stiffness(GeometricStiffness mode, const VecX& x, VecX& y) {
  if (mode == GeometricStiffness::Full)
    throw std::invalid_argument("GpuSimulation::apply_stiffness: mode full is not symmetric (use symmetric or off)");
  if (x.size() != 6 * m_impl->tables.frames)
    throw std::invalid_argument("GpuSimulation::apply_stiffness: x has the wrong size");
  y.setZero(x.size());
  m_impl->device.apply_stiffness(mode == GeometricStiffness::Symmetric, x.data(), y.data());
}

GpuStepTimings GpuSimulation::step(int cg_iterations) {
  const auto started = std::chrono::steady_clock::now();
  const SolverOptions& o = m_impl->model.solver;
  gpu::StepParams params;
  params.h = o.dt;
  params.alpha = o.rayleigh_mass;
  params.beta = o.rayleigh_stiffness;
  params.tolerance = o.linear_tolerance;
  const int dofs = 6 * m_impl->tables.frames;
  params.max_iterations = cg_iterations > 0 ? cg_iterations : (o.linear_max_iterations > 0 ? o.linear_max_iterations : 10 * dofs);
  params.geometric = o.geometric_stiffness == GeometricStiffness::Symmetric;
  params.diagonal_only = o.preconditioner == PreconditionerKind::Jacobi;
  if (!m_impl->model.constraints.empty()) {
    std::vector<double> tu, tq;
    gpu::prescribed_targets(m_impl->model, m_impl->time + o.dt, tu, tq);
    if (tu != m_impl->target_u || tq != m_impl->target_q) {  // upload only when the ramp moved them
      m_impl->device.set_targets(tu.data(), tq.data());
      m_impl->target_u = std::move(tu);
      m_impl->target_q = std::move(tq);
    }
  }
  GpuStepTimings timings;
  timings.cg_iterations = m_impl->device.step(params);
  m_impl->time += o.dt;
  ++m_impl->step;
  timings.total_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
  return timings;
}

int GpuSimulation::frame_count() const { return m_impl->tables.frames; }
int GpuSimulation::point_count() const { return m_impl->tables.points; }

}  // namespace fascia
