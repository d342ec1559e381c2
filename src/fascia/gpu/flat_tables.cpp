#include "fascia/gpu/flat_tables.hpp"

#include <cmath>
#include <stdexcept>

#include "fascia/solve/constraints.hpp"

namespace fascia::gpu {

void check_supported(const Model& model) {
  auto fail = [](const std::string& why) {
    throw std::invalid_argument("CUDA backend: " + why);
  };
  for (const Body& body : model.bodies) {
    if (body.fem) fail("body '" + body.name + "' is an FEM body (only frame-based bodies are supported)");
    if (!body.law || !body.law->stvk_parameters())
      fail("body '" + body.name + "' does not use the StVK law");
    if (body.strain_cells.size() > 0)
      fail("body '" + body.name + "' has enhanced-strain cells (set enhanced_strain: false)");
    if (body.gauge_stabilization != 0.0)
      fail("body '" + body.name + "' has gauge stabilisation " + std::to_string(body.gauge_stabilization) +
           " (set gauge_stabilization: 0)");
  }
  if (!model.point_forces.empty()) fail("point loads are not supported (region loads are)");
  if (model.solver.mass_matrix != MassMatrixKind::Lumped) fail("only the lumped mass matrix is supported");
  if (model.solver.geometric_stiffness == GeometricStiffness::Full)
    fail("geometric_stiffness full is not symmetric: use symmetric or off");
  if (model.frame_inertia.size() != static_cast<std::size_t>(model.frame_count()))
    fail("the model has no frame inertia (compute_frame_inertia)");
}

FlatTables build_flat_tables(const Model& model) {
  check_supported(model);
  FlatTables t;
  t.frames = model.frame_count();
  for (const Body& body : model.bodies) {
    const IntegrationTable& p = body.points;
    const LameParameters law = *body.law->stvk_parameters();
    for (int s = 0; s < p.size(); ++s) {
      for (int e = p.begin(s); e < p.end(s); ++e) {
        if (p.frame[e] < 0 || p.frame[e] >= t.frames)
          throw std::invalid_argument("CUDA backend: body '" + body.name + "' has an entry with frame " +
                                      std::to_string(p.frame[e]) + " out of range");
        t.entry_frame.push_back(p.frame[e]);
        t.weight.push_back(p.weight[e]);
        const Vec3 rest_lever = model.rest_orientation[p.frame[e]] * p.local[e];
        for (int k = 0; k < 3; ++k) {
          t.gradient.push_back(p.gradient[e][k]);
          t.rest_lever.push_back(rest_lever[k]);
        }
      }
      t.point_offset.push_back(static_cast<int>(t.entry_frame.size()));
      t.volume.push_back(p.volume[s]);
      t.lambda.push_back(law.lambda);
      t.mu.push_back(law.mu);
    }
  }
  t.points = static_cast<int>(t.volume.size());
  t.entries = static_cast<int>(t.entry_frame.size());
  // Indirection frame -> entries, by a counting sort (ascending entries within a frame).
  t.slot_offset.assign(t.frames + 1, 0);
  for (int f : t.entry_frame) ++t.slot_offset[f + 1];
  for (int i = 0; i < t.frames; ++i) t.slot_offset[i + 1] += t.slot_offset[i];
  t.slots.resize(t.entries);
  std::vector<int> next(t.slot_offset.begin(), t.slot_offset.end() - 1);
  for (int e = 0; e < t.entries; ++e) t.slots[next[t.entry_frame[e]]++] = e;

  for (int i = 0; i < t.frames; ++i) {
    const Quat& q = model.rest_orientation[i];
    t.rest_quat.insert(t.rest_quat.end(), {q.w(), q.x(), q.y(), q.z()});
    const FrameInertia& fi = model.frame_inertia[i];
    t.mass.push_back(fi.mass);
    for (int k = 0; k < 3; ++k) t.first_moment.push_back(fi.first_moment[k]);
    for (int k = 0; k < 9; ++k) t.inertia.push_back(fi.inertia.data()[k]);  // column-major
  }
  t.frame_force.assign(3 * t.frames, 0.0);
  for (const FrameForce& ff : model.frame_forces)
    for (int k = 0; k < 3; ++k) t.frame_force[3 * ff.frame + k] += ff.force[k];
  const std::vector<char> mask = prescribed_mask(model);
  t.prescribed.assign(mask.begin(), mask.end());
  for (int k = 0; k < 3; ++k) t.gravity[k] = model.gravity[k];
  return t;
}

FlatState flatten(const State& state) {
  FlatState f;
  const int n = state.frame_count();
  f.u.resize(3 * n);
  f.q.resize(4 * n);
  f.v.assign(6 * n, 0.0);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) f.u[3 * i + k] = state.displacement[i][k];
    const Quat& q = state.orientation[i];
    f.q[4 * i] = q.w();
    f.q[4 * i + 1] = q.x();
    f.q[4 * i + 2] = q.y();
    f.q[4 * i + 3] = q.z();
  }
  if (state.velocity.size() == 6 * n)
    for (int k = 0; k < 6 * n; ++k) f.v[k] = state.velocity[k];
  return f;
}

void unflatten(const FlatState& f, State& state) {
  const int n = static_cast<int>(f.u.size() / 3);
  state.displacement.resize(n);
  state.orientation.resize(n);
  state.velocity.resize(6 * n);
  for (int i = 0; i < n; ++i) {
    state.displacement[i] = Vec3(f.u[3 * i], f.u[3 * i + 1], f.u[3 * i + 2]);
    state.orientation[i] = Quat(f.q[4 * i], f.q[4 * i + 1], f.q[4 * i + 2], f.q[4 * i + 3]);
  }
  for (int k = 0; k < 6 * n; ++k) state.velocity[k] = f.v[k];
}

void prescribed_targets(const Model& model, double time_end, std::vector<double>& target_u,
                        std::vector<double>& target_q) {
  State target = make_rest_state(model);
  for (Quat& q : target.orientation) q.coeffs().setZero();  // sentinel: orientation not prescribed
  apply_prescribed(model, dynamic_ramp(model, time_end, model.solver.steps * model.solver.dt), target);
  const int n = model.frame_count();
  target_u.resize(3 * n);
  target_q.resize(4 * n);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) target_u[3 * i + k] = target.displacement[i][k];
    const Quat& q = target.orientation[i];
    target_q[4 * i] = q.w();
    target_q[4 * i + 1] = q.x();
    target_q[4 * i + 2] = q.y();
    target_q[4 * i + 3] = q.z();
  }
}

// ------------------------------------------------------------------------------ FlatReference

FlatReference::FlatReference(const Model& model) : m_model(model), m_tables(build_flat_tables(model)) {
  m_view = m_tables.view();
  const int n = m_tables.frames, p = m_tables.points;
  m_R.resize(9 * n);
  m_Rrest.resize(9 * n);
  m_C.resize(9 * n);
  m_D.resize(9 * n);
  m_F.resize(9 * p);
  m_S.resize(9 * p);
  m_P.resize(9 * p);
  m_energy.resize(p);
  m_partial.resize(36 * static_cast<std::size_t>(m_tables.entries));
  set_state(make_rest_state(model));
}

FrameView FlatReference::frame_view() const {
  return FrameView{m_u.data(), m_R.data(), m_Rrest.data(), m_C.data(), m_D.data()};
}

void FlatReference::set_state(const State& state) {
  if (state.frame_count() != m_tables.frames) throw std::invalid_argument("FlatReference: state size mismatch");
  m_state = flatten(state);
  m_time = state.time;
}

void FlatReference::get_state(State& state) const {
  unflatten(m_state, state);
  state.time = m_time;
}

void FlatReference::update_frames(const std::vector<double>& u, const std::vector<double>& q) {
  m_u = u;
  for (int i = 0; i < m_tables.frames; ++i)
    frame_rotations(i, q.data(), m_view.rest_quat, m_R.data(), m_Rrest.data(), m_C.data(), m_D.data());
}

void FlatReference::stresses() {
  const FrameView f = frame_view();
  for (int s = 0; s < m_tables.points; ++s)
    point_stress_and_forces(m_view, f, s, m_F.data(), m_S.data(), m_P.data(), m_energy.data(), m_partial.data());
}

void FlatReference::hessian_product(bool geometric, const double* x, const unsigned char* mask, double* y) {
  const FrameView f = frame_view();
  for (int s = 0; s < m_tables.points; ++s)
    point_hessian_partials(m_view, f, s, m_F.data(), m_S.data(), m_P.data(), geometric, x, mask, m_partial.data());
  for (int i = 0; i < m_tables.frames; ++i) reduce_frame(m_view, i, m_partial.data(), 6, y + 6 * i);
}

double FlatReference::gradient(VecX& g) {
  update_frames(m_state.u, m_state.q);
  stresses();
  g.setZero(6 * m_tables.frames);
  const FrameView f = frame_view();
  double energy = 0.0;
  for (int s = 0; s < m_tables.points; ++s) energy += m_energy[s];
  for (int i = 0; i < m_tables.frames; ++i) {
    reduce_frame(m_view, i, m_partial.data(), 6, g.data() + 6 * i);
    energy += external_frame_gradient(m_view, f, i, g.data() + 6 * i);
  }
  return energy;
}

void FlatReference::apply_stiffness(GeometricStiffness mode, const VecX& x, VecX& y) {
  if (mode == GeometricStiffness::Full) throw std::invalid_argument("CUDA backend: stiffness mode full is not symmetric");
  const bool geometric = mode == GeometricStiffness::Symmetric;
  update_frames(m_state.u, m_state.q);
  stresses();
  y.setZero(x.size());
  hessian_product(geometric, x.data(), nullptr, y.data());
  const FrameView f = frame_view();
  for (int i = 0; i < m_tables.frames; ++i) {
    double ext[6];
    external_stiffness_apply(m_view, f, i, geometric, x.data() + 6 * i, ext);
    for (int k = 0; k < 6; ++k) y[6 * i + k] += ext[k];
  }
}

namespace {
double dot(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) s += a[k] * b[k];
  return s;
}
}  // namespace

int FlatReference::step(int cg_iterations) {
  const SolverOptions& o = m_model.solver;
  const double h = o.dt, alpha = o.rayleigh_mass, beta = o.rayleigh_stiffness;
  const double c_mass = 1.0 + h * alpha, c_stiffness = h * beta + h * h;
  const bool geometric = o.geometric_stiffness == GeometricStiffness::Symmetric;
  const bool diagonal_only = o.preconditioner == PreconditionerKind::Jacobi;
  const int n = m_tables.frames, dofs = 6 * n;
  const int max_it = cg_iterations > 0 ? cg_iterations : (o.linear_max_iterations > 0 ? o.linear_max_iterations : 10 * dofs);
  const std::vector<double> u0 = m_state.u, q0 = m_state.q, v0 = m_state.v;

  // Mass at the start of the step.
  update_frames(u0, q0);
  std::vector<double> mass(36 * n);
  {
    const FrameView f = frame_view();
    for (int i = 0; i < n; ++i) lumped_mass_block(m_view, f, i, mass.data() + 36 * i);
  }
  // Velocities of the prescribed DOF, then the trial state q0 (+) h v.
  std::vector<double> tu, tq, v = v0;
  prescribed_targets(m_model, m_time + h, tu, tq);
  for (int i = 0; i < n; ++i) prescribed_frame_velocity(m_view, i, u0.data(), q0.data(), tu.data(), tq.data(), h, v.data());
  std::vector<double> u1(3 * n), q1(4 * n);
  for (int i = 0; i < n; ++i) advance_frame(i, u0.data(), q0.data(), v.data(), h, u1.data(), q1.data());
  update_frames(u1, q1);
  stresses();
  const FrameView f = frame_view();
  std::vector<double> grad(dofs, 0.0), Kv(dofs, 0.0);
  for (int i = 0; i < n; ++i) {
    reduce_frame(m_view, i, m_partial.data(), 6, grad.data() + 6 * i);
    external_frame_gradient(m_view, f, i, grad.data() + 6 * i);
  }
  if (beta != 0.0) {
    hessian_product(true, v.data(), nullptr, Kv.data());
    for (int i = 0; i < n; ++i) {
      double ext[6];
      external_stiffness_apply(m_view, f, i, true, v.data() + 6 * i, ext);
      for (int k = 0; k < 6; ++k) Kv[6 * i + k] += ext[k];
    }
  }
  std::vector<double> r(dofs), b(dofs);
  for (int i = 0; i < n; ++i)
    residual_frame(m_view, i, v.data(), v0.data(), grad.data() + 6 * i, Kv.data() + 6 * i, mass.data() + 36 * i, h,
                   alpha, beta, r.data());
  for (int k = 0; k < dofs; ++k) b[k] = -r[k];

  // Block-Jacobi preconditioner of (c_M M + c_K K).
  for (int s = 0; s < m_tables.points; ++s)
    point_diagonal_partials(m_view, f, s, m_F.data(), m_S.data(), m_P.data(), geometric, m_partial.data());
  std::vector<double> inverse(36 * n);
  for (int i = 0; i < n; ++i) {
    double K_diag[36];
    reduce_frame(m_view, i, m_partial.data(), 36, K_diag);
    preconditioner_frame(m_view, f, i, geometric, K_diag, mass.data() + 36 * i, c_mass, c_stiffness, diagonal_only,
                         inverse.data() + 36 * i);
  }
  auto apply_system = [&](const std::vector<double>& x, std::vector<double>& y) {
    std::vector<double> Kx(dofs);
    hessian_product(geometric, x.data(), m_view.prescribed, Kx.data());
    for (int i = 0; i < n; ++i)
      system_frame(m_view, f, i, geometric, x.data(), Kx.data() + 6 * i, mass.data() + 36 * i, c_mass, c_stiffness,
                   y.data());
  };
  auto precondition = [&](const std::vector<double>& rr, std::vector<double>& z) {
    for (int i = 0; i < n; ++i) block_apply(inverse.data() + 36 * i, rr.data() + 6 * i, z.data() + 6 * i);
  };

  // Preconditioned CG from x = 0 (conjugate_gradient.cpp).
  std::vector<double> x(dofs, 0.0), z(dofs), p(dofs), Ap(dofs);
  const double b_norm = std::sqrt(dot(b, b));
  r = b;
  precondition(r, z);
  p = z;
  double rz = dot(r, z);
  int k = 0;
  for (; k < max_it; ++k) {
    if (std::sqrt(dot(r, r)) <= o.linear_tolerance * b_norm) break;
    apply_system(p, Ap);
    const double pAp = dot(p, Ap);
    if (!(pAp > 0.0)) break;
    const double a = rz / pAp;
    for (int j = 0; j < dofs; ++j) {
      x[j] += a * p[j];
      r[j] -= a * Ap[j];
    }
    precondition(r, z);
    const double rz_new = dot(r, z);
    const double ratio = rz_new / rz;
    for (int j = 0; j < dofs; ++j) p[j] = z[j] + ratio * p[j];
    rz = rz_new;
  }

  for (int j = 0; j < dofs; ++j) v[j] += x[j];
  for (int i = 0; i < n; ++i) advance_frame(i, u0.data(), q0.data(), v.data(), h, m_state.u.data(), m_state.q.data());
  m_state.v = v;
  m_time += h;
  return k;
}

}  // namespace fascia::gpu
