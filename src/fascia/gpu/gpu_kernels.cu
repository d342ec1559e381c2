// The kernels of the CUDA backend (SPEC figure 14) and their launches. Each kernel is a thin
// wrapper around a __host__ __device__ function of device_math.hpp, which the CPU tests check
// against forces/frame_elasticity (flat_tables.cpp runs the same sequence on the CPU).
//
// Passes: (a) per frame: R, C, D from the quaternions; (b) per integration point: stress and
// per-entry partial forces into a buffer; (c) per frame (one block): a fixed-order block
// reduction of its entries' partials through the indirection table. No atomics anywhere, so
// results do not depend on scheduling. CG scalars stay on the device; an `active` flag stops
// the iteration on the device (tolerance met or non-positive curvature) without host syncs.

#include <cuda_runtime.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "fascia/gpu/device_api.hpp"

namespace fascia::gpu {

namespace {

void check(cudaError_t err, const char* what, const char* file, int line) {
  if (err != cudaSuccess)
    throw std::runtime_error(std::string("CUDA error in ") + what + " (" + file + ":" + std::to_string(line) +
                             "): " + cudaGetErrorString(err));
}
#define FASCIA_CUDA_CHECK(call) check((call), #call, __FILE__, __LINE__)
#define FASCIA_CUDA_LAUNCHED(name) check(cudaGetLastError(), "launch of " name, __FILE__, __LINE__)

template <class T>
class DeviceArray {
 public:
  DeviceArray() = default;
  DeviceArray(const DeviceArray&) = delete;
  DeviceArray& operator=(const DeviceArray&) = delete;
  ~DeviceArray() {
    if (m_ptr) cudaFree(m_ptr);
  }
  void allocate(std::size_t count) {
    m_count = count;
    if (count > 0) FASCIA_CUDA_CHECK(cudaMalloc(reinterpret_cast<void**>(&m_ptr), count * sizeof(T)));
  }
  void upload(const T* data, std::size_t count) {
    if (m_count == 0) allocate(count);
    if (count > 0) FASCIA_CUDA_CHECK(cudaMemcpy(m_ptr, data, count * sizeof(T), cudaMemcpyHostToDevice));
  }
  void upload(const std::vector<T>& v) { upload(v.data(), v.size()); }
  void download(T* data, std::size_t count) const {
    if (count > 0) FASCIA_CUDA_CHECK(cudaMemcpy(data, m_ptr, count * sizeof(T), cudaMemcpyDeviceToHost));
  }
  T* get() const { return m_ptr; }

 private:
  T* m_ptr = nullptr;
  std::size_t m_count = 0;
};

constexpr int kThreads = 128;        // per-item kernels
constexpr int kReduceThreads = 256;  // per-frame block reductions and dot products
constexpr int kDotBlocks = 120;      // first stage of the dot products

int grid_for(int n) { return n > 0 ? (n + kThreads - 1) / kThreads : 1; }

// ------------------------------------------------------------------ per item

__global__ void k_frames(int n, const double* q, const double* rest_q, double* R, double* Rrest, double* C,
                         double* D) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i < n) frame_rotations(i, q, rest_q, R, Rrest, C, D);
}

__global__ void k_mass(TableView t, FrameView f, double* M) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i < t.frames) lumped_mass_block(t, f, i, M + 36 * i);
}

__global__ void k_stress(TableView t, FrameView f, double* F, double* S, double* P, double* energy,
                         double* partial) {
  const int s = blockIdx.x * blockDim.x + threadIdx.x;
  if (s < t.points) point_stress_and_forces(t, f, s, F, S, P, energy, partial);
}

__global__ void k_hessian_points(TableView t, FrameView f, const double* F, const double* S, const double* P,
                                 bool geometric, const double* x, const unsigned char* mask, double* partial,
                                 const int* active) {
  if (active && !active[0]) return;
  const int s = blockIdx.x * blockDim.x + threadIdx.x;
  if (s < t.points) point_hessian_partials(t, f, s, F, S, P, geometric, x, mask, partial);
}

__global__ void k_diagonal_points(TableView t, FrameView f, const double* F, const double* S, const double* P,
                                  bool geometric, double* partial) {
  const int s = blockIdx.x * blockDim.x + threadIdx.x;
  if (s < t.points) point_diagonal_partials(t, f, s, F, S, P, geometric, partial);
}

__global__ void k_prescribe(TableView t, const double* u0, const double* q0, const double* target_u,
                            const double* target_q, double h, double* v) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i < t.frames) prescribed_frame_velocity(t, i, u0, q0, target_u, target_q, h, v);
}

__global__ void k_advance(int n, const double* u0, const double* q0, const double* v, double h, double* u,
                          double* q) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i < n) advance_frame(i, u0, q0, v, h, u, q);
}

__global__ void k_residual(TableView t, const double* v, const double* v0, const double* grad, const double* Kv,
                           const double* M, double h, double alpha, double beta, double* b) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= t.frames) return;
  residual_frame(t, i, v, v0, grad + 6 * i, Kv + 6 * i, M + 36 * i, h, alpha, beta, b);
  for (int k = 0; k < 6; ++k) b[6 * i + k] = -b[6 * i + k];  // right-hand side -r
}

__global__ void k_precondition(int frames, const double* inverse, const double* r, double* z, const int* active) {
  if (active && !active[0]) return;
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i < frames) block_apply(inverse + 36 * i, r + 6 * i, z + 6 * i);
}

// ------------------------------------------------------------------ per frame: block reductions

/// Sum over frame blockIdx.x's entries of partial[W e + c], c < W, in a fixed order (each
/// thread a fixed strided subset, then a shared-memory tree): the result lands in out[W] of
/// shared memory, valid for all threads after the call.
template <int W>
__device__ void reduce_frame_block(const TableView& t, int i, const double* partial, double* out) {
  __shared__ double sh[kReduceThreads];
  double acc[W];
  for (int c = 0; c < W; ++c) acc[c] = 0.0;
  for (int j = t.slot_offset[i] + threadIdx.x; j < t.slot_offset[i + 1]; j += blockDim.x) {
    const double* p = partial + static_cast<long long>(W) * t.slots[j];
    for (int c = 0; c < W; ++c) acc[c] += p[c];
  }
  for (int c = 0; c < W; ++c) {
    sh[threadIdx.x] = acc[c];
    __syncthreads();
    for (int width = blockDim.x / 2; width > 0; width >>= 1) {
      if (threadIdx.x < width) sh[threadIdx.x] += sh[threadIdx.x + width];
      __syncthreads();
    }
    if (threadIdx.x == 0) out[c] = sh[0];
    __syncthreads();
  }
}

__global__ void k_reduce_gradient(TableView t, FrameView f, const double* partial, double* g, double* ext_energy) {
  __shared__ double out[6];
  const int i = blockIdx.x;
  reduce_frame_block<6>(t, i, partial, out);
  if (threadIdx.x != 0) return;
  for (int k = 0; k < 6; ++k) g[6 * i + k] = out[k];
  ext_energy[i] = external_frame_gradient(t, f, i, g + 6 * i);
}

/// y = K x + K_ext x (unmasked).
__global__ void k_reduce_product(TableView t, FrameView f, bool geometric, const double* partial, const double* x,
                                 double* y) {
  __shared__ double out[6];
  const int i = blockIdx.x;
  reduce_frame_block<6>(t, i, partial, out);
  if (threadIdx.x != 0) return;
  double ext[6];
  external_stiffness_apply(t, f, i, geometric, x + 6 * i, ext);
  for (int k = 0; k < 6; ++k) y[6 * i + k] = out[k] + ext[k];
}

/// y = (c_M M + c_K K) x, masked.
__global__ void k_reduce_system(TableView t, FrameView f, bool geometric, const double* partial, const double* x,
                                const double* M, double c_mass, double c_stiffness, double* y, const int* active) {
  if (!active[0]) return;
  __shared__ double out[6];
  const int i = blockIdx.x;
  reduce_frame_block<6>(t, i, partial, out);
  if (threadIdx.x != 0) return;
  system_frame(t, f, i, geometric, x, out, M + 36 * i, c_mass, c_stiffness, y);
}

__global__ void k_reduce_preconditioner(TableView t, FrameView f, bool geometric, const double* partial,
                                        const double* M, double c_mass, double c_stiffness, bool diagonal_only,
                                        double* inverse) {
  __shared__ double out[36];
  const int i = blockIdx.x;
  reduce_frame_block<36>(t, i, partial, out);
  if (threadIdx.x != 0) return;
  preconditioner_frame(t, f, i, geometric, out, M + 36 * i, c_mass, c_stiffness, diagonal_only, inverse + 36 * i);
}

// ------------------------------------------------------------------ dot products (two stages, deterministic)

__device__ void block_sum(double value, double* result) {
  __shared__ double sh[kReduceThreads];
  sh[threadIdx.x] = value;
  __syncthreads();
  for (int width = blockDim.x / 2; width > 0; width >>= 1) {
    if (threadIdx.x < width) sh[threadIdx.x] += sh[threadIdx.x + width];
    __syncthreads();
  }
  if (threadIdx.x == 0) *result = sh[0];
}

/// partials[block] = sum of a[k] b[k] (b null: a[k]) over the block's fixed grid-stride subset.
__global__ void k_dot_stage1(const double* a, const double* b, int n, double* partials, const int* active) {
  if (active && !active[0]) return;
  double s = 0.0;
  for (int k = blockIdx.x * blockDim.x + threadIdx.x; k < n; k += gridDim.x * blockDim.x) s += b ? a[k] * b[k] : a[k];
  block_sum(s, partials + blockIdx.x);
}

__global__ void k_dot_stage2(const double* partials, int count, double* out, const int* active) {
  if (active && !active[0]) return;
  double s = 0.0;
  for (int k = threadIdx.x; k < count; k += blockDim.x) s += partials[k];
  block_sum(s, out);
}

// ------------------------------------------------------------------ CG scalars and vector updates

enum Scalar { kRZ = 0, kRR, kPAP, kAlpha, kRZNew, kBB, kBeta, kScalarCount };
enum Flag { kActive = 0, kIterations, kCurvature, kFlagCount };

__global__ void k_cg_start(int* flags) {
  flags[kActive] = 1;
  flags[kIterations] = 0;
  flags[kCurvature] = 0;
}

__global__ void k_cg_check(const double* sc, int* flags, double tolerance) {
  if (flags[kActive] && sqrt(sc[kRR]) <= tolerance * sqrt(sc[kBB])) flags[kActive] = 0;
}

__global__ void k_cg_alpha(double* sc, int* flags) {
  if (!flags[kActive]) return;
  const double pAp = sc[kPAP];
  if (!(pAp > 0.0)) {
    flags[kActive] = 0;
    flags[kCurvature] = 1;
    return;
  }
  sc[kAlpha] = sc[kRZ] / pAp;
}

__global__ void k_cg_update_xr(int n, double* x, double* r, const double* p, const double* Ap, const double* sc,
                               const int* flags) {
  if (!flags[kActive]) return;
  const int k = blockIdx.x * blockDim.x + threadIdx.x;
  if (k >= n) return;
  const double a = sc[kAlpha];
  x[k] += a * p[k];
  r[k] -= a * Ap[k];
}

__global__ void k_cg_beta(double* sc, int* flags) {
  if (!flags[kActive]) return;
  sc[kBeta] = sc[kRZNew] / sc[kRZ];
  sc[kRZ] = sc[kRZNew];
  flags[kIterations] += 1;
}

__global__ void k_cg_update_p(int n, double* p, const double* z, const double* sc, const int* flags) {
  if (!flags[kActive]) return;
  const int k = blockIdx.x * blockDim.x + threadIdx.x;
  if (k < n) p[k] = z[k] + sc[kBeta] * p[k];
}

__global__ void k_add(int n, double* y, const double* x) {
  const int k = blockIdx.x * blockDim.x + threadIdx.x;
  if (k < n) y[k] += x[k];
}

}  // namespace

bool device_available(std::string* why) {
  int count = 0;
  const cudaError_t err = cudaGetDeviceCount(&count);
  if (err != cudaSuccess) {
    if (why) *why = std::string("no CUDA device: cudaGetDeviceCount failed: ") + cudaGetErrorString(err);
    cudaGetLastError();  // clear the sticky error state of the runtime
    return false;
  }
  if (count == 0) {
    if (why) *why = "no CUDA device: cudaGetDeviceCount reports 0 devices";
    return false;
  }
  return true;
}

struct DeviceSimulation::Impl {
  int frames = 0, points = 0, entries = 0;
  // tables
  DeviceArray<int> entry_frame, point_offset, slot_offset, slots;
  DeviceArray<double> weight, gradient, rest_lever, volume, lambda, mu, rest_quat, mass, first_moment, inertia,
      frame_force;
  DeviceArray<unsigned char> prescribed;
  TableView view;
  // state and targets
  DeviceArray<double> u, q, v, target_u, target_q;
  // frames of the evaluated configuration
  DeviceArray<double> eval_u, eval_q, R, Rrest, C, D;
  // per point, per entry
  DeviceArray<double> F, S, P, energy, partial;
  // per frame / per DOF work
  DeviceArray<double> M, inverse, vw, grad, Kv, b, x, r, z, p, Ap, ext_energy, host_io;
  DeviceArray<double> dot_partials, scalars;
  DeviceArray<int> flags;

  FrameView frame_view(const double* displacement) const {
    return FrameView{displacement, R.get(), Rrest.get(), C.get(), D.get()};
  }

  void evaluate_frames(const double* quat) {
    k_frames<<<grid_for(frames), kThreads>>>(frames, quat, rest_quat.get(), R.get(), Rrest.get(), C.get(), D.get());
    FASCIA_CUDA_LAUNCHED("k_frames");
  }

  void evaluate_stresses(const FrameView& f) {
    k_stress<<<grid_for(points), kThreads>>>(view, f, F.get(), S.get(), P.get(), energy.get(), partial.get());
    FASCIA_CUDA_LAUNCHED("k_stress");
  }

  /// out[0] = sum a b (b null: sum a) over n values.
  void dot(const double* a, const double* bb, int n, double* out, const int* active) {
    const int blocks = std::max(1, std::min(kDotBlocks, (n + kReduceThreads - 1) / kReduceThreads));
    k_dot_stage1<<<blocks, kReduceThreads>>>(a, bb, n, dot_partials.get(), active);
    FASCIA_CUDA_LAUNCHED("k_dot_stage1");
    k_dot_stage2<<<1, kReduceThreads>>>(dot_partials.get(), blocks, out, active);
    FASCIA_CUDA_LAUNCHED("k_dot_stage2");
  }

  /// Per-point pass of K x (x masked by `mask` when given).
  void hessian_points(const FrameView& f, bool geometric, const double* xx, const unsigned char* mask,
                      const int* active) {
    k_hessian_points<<<grid_for(points), kThreads>>>(view, f, F.get(), S.get(), P.get(), geometric, xx, mask,
                                                     partial.get(), active);
    FASCIA_CUDA_LAUNCHED("k_hessian_points");
  }
};

DeviceSimulation::DeviceSimulation(const FlatTables& t) : m_impl(new Impl) {
  try {
    std::string why;
    if (!device_available(&why)) throw std::runtime_error("CUDA backend: " + why);
    Impl& m = *m_impl;
    m.frames = t.frames;
    m.points = t.points;
    m.entries = t.entries;
    m.entry_frame.upload(t.entry_frame);
    m.point_offset.upload(t.point_offset);
    m.slot_offset.upload(t.slot_offset);
    m.slots.upload(t.slots);
    m.weight.upload(t.weight);
    m.gradient.upload(t.gradient);
    m.rest_lever.upload(t.rest_lever);
    m.volume.upload(t.volume);
    m.lambda.upload(t.lambda);
    m.mu.upload(t.mu);
    m.rest_quat.upload(t.rest_quat);
    m.mass.upload(t.mass);
    m.first_moment.upload(t.first_moment);
    m.inertia.upload(t.inertia);
    m.frame_force.upload(t.frame_force);
    m.prescribed.upload(t.prescribed);
    m.view = t.view();  // host pointers replaced by device ones below
    m.view.entry_frame = m.entry_frame.get();
    m.view.weight = m.weight.get();
    m.view.gradient = m.gradient.get();
    m.view.rest_lever = m.rest_lever.get();
    m.view.point_offset = m.point_offset.get();
    m.view.volume = m.volume.get();
    m.view.lambda = m.lambda.get();
    m.view.mu = m.mu.get();
    m.view.slot_offset = m.slot_offset.get();
    m.view.slots = m.slots.get();
    m.view.rest_quat = m.rest_quat.get();
    m.view.mass = m.mass.get();
    m.view.first_moment = m.first_moment.get();
    m.view.inertia = m.inertia.get();
    m.view.frame_force = m.frame_force.get();
    m.view.prescribed = m.prescribed.get();
    const std::size_t n = static_cast<std::size_t>(t.frames), p = static_cast<std::size_t>(t.points);
    m.u.allocate(3 * n);
    m.q.allocate(4 * n);
    m.v.allocate(6 * n);
    m.target_u.allocate(3 * n);
    m.target_q.allocate(4 * n);
    FASCIA_CUDA_CHECK(cudaMemset(m.target_u.get(), 0, 3 * n * sizeof(double)));
    FASCIA_CUDA_CHECK(cudaMemset(m.target_q.get(), 0, 4 * n * sizeof(double)));
    m.eval_u.allocate(3 * n);
    m.eval_q.allocate(4 * n);
    m.R.allocate(9 * n);
    m.Rrest.allocate(9 * n);
    m.C.allocate(9 * n);
    m.D.allocate(9 * n);
    m.F.allocate(9 * p);
    m.S.allocate(9 * p);
    m.P.allocate(9 * p);
    m.energy.allocate(p);
    m.partial.allocate(36 * static_cast<std::size_t>(t.entries));
    for (DeviceArray<double>* a : {&m.vw, &m.grad, &m.Kv, &m.b, &m.x, &m.r, &m.z, &m.p, &m.Ap, &m.host_io})
      a->allocate(6 * n);
    m.M.allocate(36 * n);
    m.inverse.allocate(36 * n);
    m.ext_energy.allocate(n);
    m.dot_partials.allocate(kDotBlocks);
    m.scalars.allocate(kScalarCount);
    m.flags.allocate(kFlagCount);
  } catch (...) {
    delete m_impl;
    throw;
  }
}

DeviceSimulation::~DeviceSimulation() { delete m_impl; }

void DeviceSimulation::upload_state(const double* u, const double* q, const double* v) {
  const std::size_t n = m_impl->frames;
  m_impl->u.upload(u, 3 * n);
  m_impl->q.upload(q, 4 * n);
  m_impl->v.upload(v, 6 * n);
}

void DeviceSimulation::download_state(double* u, double* q, double* v) const {
  const std::size_t n = m_impl->frames;
  m_impl->u.download(u, 3 * n);
  m_impl->q.download(q, 4 * n);
  m_impl->v.download(v, 6 * n);
}

void DeviceSimulation::set_targets(const double* target_u, const double* target_q) {
  const std::size_t n = m_impl->frames;
  m_impl->target_u.upload(target_u, 3 * n);
  m_impl->target_q.upload(target_q, 4 * n);
}

double DeviceSimulation::gradient(double* g) {
  Impl& m = *m_impl;
  m.evaluate_frames(m.q.get());
  const FrameView f = m.frame_view(m.u.get());
  m.evaluate_stresses(f);
  if (m.frames > 0) {
    k_reduce_gradient<<<m.frames, kReduceThreads>>>(m.view, f, m.partial.get(), m.grad.get(), m.ext_energy.get());
    FASCIA_CUDA_LAUNCHED("k_reduce_gradient");
  }
  m.dot(m.energy.get(), nullptr, m.points, m.scalars.get(), nullptr);
  m.dot(m.ext_energy.get(), nullptr, m.frames, m.scalars.get() + 1, nullptr);
  double energies[2] = {0.0, 0.0};
  m.scalars.download(energies, 2);
  m.grad.download(g, 6 * static_cast<std::size_t>(m.frames));
  return energies[0] + energies[1];
}

void DeviceSimulation::apply_stiffness(bool geometric, const double* xh, double* y) {
  Impl& m = *m_impl;
  const std::size_t dofs = 6 * static_cast<std::size_t>(m.frames);
  m.host_io.upload(xh, dofs);
  m.evaluate_frames(m.q.get());
  const FrameView f = m.frame_view(m.u.get());
  m.evaluate_stresses(f);
  m.hessian_points(f, geometric, m.host_io.get(), nullptr, nullptr);
  if (m.frames > 0) {
    k_reduce_product<<<m.frames, kReduceThreads>>>(m.view, f, geometric, m.partial.get(), m.host_io.get(),
                                                   m.Ap.get());
    FASCIA_CUDA_LAUNCHED("k_reduce_product");
  }
  m.Ap.download(y, dofs);
}

int DeviceSimulation::step(const StepParams& o) {
  Impl& m = *m_impl;
  const int n = m.frames, dofs = 6 * n;
  if (n == 0) return 0;
  const double h = o.h;
  const double c_mass = 1.0 + h * o.alpha, c_stiffness = h * o.beta + h * h;
  const std::size_t bytes = static_cast<std::size_t>(dofs) * sizeof(double);

  // Mass blocks at the start of the step.
  m.evaluate_frames(m.q.get());
  k_mass<<<grid_for(n), kThreads>>>(m.view, m.frame_view(m.u.get()), m.M.get());
  FASCIA_CUDA_LAUNCHED("k_mass");
  // v: the start velocity with the prescribed DOF driven to their targets; trial state q0 (+) h v.
  FASCIA_CUDA_CHECK(cudaMemcpy(m.vw.get(), m.v.get(), bytes, cudaMemcpyDeviceToDevice));
  k_prescribe<<<grid_for(n), kThreads>>>(m.view, m.u.get(), m.q.get(), m.target_u.get(), m.target_q.get(), h,
                                         m.vw.get());
  FASCIA_CUDA_LAUNCHED("k_prescribe");
  k_advance<<<grid_for(n), kThreads>>>(n, m.u.get(), m.q.get(), m.vw.get(), h, m.eval_u.get(), m.eval_q.get());
  FASCIA_CUDA_LAUNCHED("k_advance");
  m.evaluate_frames(m.eval_q.get());
  const FrameView f = m.frame_view(m.eval_u.get());
  m.evaluate_stresses(f);
  k_reduce_gradient<<<n, kReduceThreads>>>(m.view, f, m.partial.get(), m.grad.get(), m.ext_energy.get());
  FASCIA_CUDA_LAUNCHED("k_reduce_gradient");
  if (o.beta != 0.0) {  // Rayleigh stiffness damping: K v with the symmetric stiffness
    m.hessian_points(f, true, m.vw.get(), nullptr, nullptr);
    k_reduce_product<<<n, kReduceThreads>>>(m.view, f, true, m.partial.get(), m.vw.get(), m.Kv.get());
    FASCIA_CUDA_LAUNCHED("k_reduce_product");
  }
  k_residual<<<grid_for(n), kThreads>>>(m.view, m.vw.get(), m.v.get(), m.grad.get(), m.Kv.get(), m.M.get(), h,
                                        o.alpha, o.beta, m.b.get());
  FASCIA_CUDA_LAUNCHED("k_residual");

  // Block-Jacobi preconditioner.
  k_diagonal_points<<<grid_for(m.points), kThreads>>>(m.view, f, m.F.get(), m.S.get(), m.P.get(), o.geometric,
                                                      m.partial.get());
  FASCIA_CUDA_LAUNCHED("k_diagonal_points");
  k_reduce_preconditioner<<<n, kReduceThreads>>>(m.view, f, o.geometric, m.partial.get(), m.M.get(), c_mass,
                                                 c_stiffness, o.diagonal_only, m.inverse.get());
  FASCIA_CUDA_LAUNCHED("k_reduce_preconditioner");

  // Preconditioned CG from x = 0 (conjugate_gradient.cpp), every scalar on the device.
  double* sc = m.scalars.get();
  int* flags = m.flags.get();
  FASCIA_CUDA_CHECK(cudaMemset(m.x.get(), 0, bytes));
  FASCIA_CUDA_CHECK(cudaMemcpy(m.r.get(), m.b.get(), bytes, cudaMemcpyDeviceToDevice));
  k_precondition<<<grid_for(n), kThreads>>>(n, m.inverse.get(), m.r.get(), m.z.get(), nullptr);
  FASCIA_CUDA_LAUNCHED("k_precondition");
  FASCIA_CUDA_CHECK(cudaMemcpy(m.p.get(), m.z.get(), bytes, cudaMemcpyDeviceToDevice));
  m.dot(m.r.get(), m.z.get(), dofs, sc + kRZ, nullptr);
  m.dot(m.b.get(), m.b.get(), dofs, sc + kBB, nullptr);
  k_cg_start<<<1, 1>>>(flags);
  FASCIA_CUDA_LAUNCHED("k_cg_start");
  const int vec_grid = grid_for(dofs);
  for (int k = 0; k < o.max_iterations; ++k) {
    m.dot(m.r.get(), m.r.get(), dofs, sc + kRR, flags);
    k_cg_check<<<1, 1>>>(sc, flags, o.tolerance);
    m.hessian_points(f, o.geometric, m.p.get(), m.view.prescribed, flags);
    k_reduce_system<<<n, kReduceThreads>>>(m.view, f, o.geometric, m.partial.get(), m.p.get(), m.M.get(), c_mass,
                                           c_stiffness, m.Ap.get(), flags);
    m.dot(m.p.get(), m.Ap.get(), dofs, sc + kPAP, flags);
    k_cg_alpha<<<1, 1>>>(sc, flags);
    k_cg_update_xr<<<vec_grid, kThreads>>>(dofs, m.x.get(), m.r.get(), m.p.get(), m.Ap.get(), sc, flags);
    k_precondition<<<grid_for(n), kThreads>>>(n, m.inverse.get(), m.r.get(), m.z.get(), flags);
    m.dot(m.r.get(), m.z.get(), dofs, sc + kRZNew, flags);
    k_cg_beta<<<1, 1>>>(sc, flags);
    k_cg_update_p<<<vec_grid, kThreads>>>(dofs, m.p.get(), m.z.get(), sc, flags);
    FASCIA_CUDA_LAUNCHED("CG iteration kernels");
  }

  // v += dv; the new state q0 (+) h v.
  k_add<<<vec_grid, kThreads>>>(dofs, m.vw.get(), m.x.get());
  FASCIA_CUDA_LAUNCHED("k_add");
  k_advance<<<grid_for(n), kThreads>>>(n, m.u.get(), m.q.get(), m.vw.get(), h, m.u.get(), m.q.get());
  FASCIA_CUDA_LAUNCHED("k_advance");
  FASCIA_CUDA_CHECK(cudaMemcpy(m.v.get(), m.vw.get(), bytes, cudaMemcpyDeviceToDevice));
  int host_flags[kFlagCount] = {0, 0, 0};
  m.flags.download(host_flags, kFlagCount);  // waits for the step
  FASCIA_CUDA_CHECK(cudaDeviceSynchronize());
  return host_flags[kIterations];
}

}  // namespace fascia::gpu
