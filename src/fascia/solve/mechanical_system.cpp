#include "fascia/solve/mechanical_system.hpp"

#include "fascia/forces/fem_forces.hpp"
#include "fascia/forces/mass.hpp"
#include "fascia/solve/constraints.hpp"

namespace fascia {

MechanicalSystem::MechanicalSystem(const Model& model, bool threaded_kernels)
    : m_model(model),
      m_prescribed(prescribed_mask(model)),
      m_potentials(make_potentials(model, threaded_kernels)),
      m_pattern(assemble_pattern(model, m_potentials)),
      m_workspaces(make_workspaces(m_potentials)) {
  lock_fem_rotations(m_model, m_prescribed);  // FEM nodes: translations only
  m_stiffness = m_pattern.matrix;
  m_system_blocks = m_pattern.matrix;
  set_state(make_rest_state(model));
}

bool MechanicalSystem::assembly_pays_off(int iterations) const {
  double assemble = 0.0, product = 0.0;
  for (const Body& body : m_model.bodies) {
    const IntegrationTable& t = body.points;
    for (int s = 0; s < t.size(); ++s) {
      const double n = t.end(s) - t.begin(s);
      assemble += 700.0 * n * n;
      product += 250.0 * n;
    }
    if (body.fem) return true;  // FEM elements: no matrix-free shortcut worth taking
  }
  const double sparse_product = 72.0 * m_pattern.matrix.block_count();
  return assemble + iterations * sparse_product < iterations * product;
}

void MechanicalSystem::set_state(const State& state) {
  m_fused.valid = false;
  m_state = state;
  m_rotations.update(m_model, m_state);
}

void MechanicalSystem::evaluate_potentials(double lf, const PotentialRequest& rq, const EnergyPart* part) {
  const PotentialState state = at(lf);
  for (std::size_t k = 0; k < m_potentials.size(); ++k)
    if (!part || m_potentials[k]->part() == *part) m_potentials[k]->evaluate(state, rq, *m_workspaces[k]);
}

std::vector<PotentialEnergy> MechanicalSystem::energies(double lf) {
  return potential_energies(m_potentials, m_workspaces, at(lf));
}

double MechanicalSystem::elastic_energy() {
  double u = 0.0;
  PotentialRequest rq;
  rq.energy = &u;
  const EnergyPart internal = EnergyPart::Internal;
  evaluate_potentials(1.0, rq, &internal);
  return u;
}

double MechanicalSystem::external_energy(double lf) {
  double v = 0.0;
  PotentialRequest rq;
  rq.energy = &v;
  const EnergyPart external = EnergyPart::External;
  evaluate_potentials(lf, rq, &external);
  return v;
}

double MechanicalSystem::gradient(double lf, VecX& g, VecX* magnitude) {
  double pi = 0.0;
  g.setZero(m_model.dof_count());
  if (magnitude) magnitude->setZero(m_model.dof_count());
  PotentialRequest rq;
  rq.energy = &pi;
  rq.gradient = &g;
  rq.gradient_magnitude = magnitude;
  evaluate_potentials(lf, rq);
  return pi;
}

void MechanicalSystem::external_gradient(double lf, VecX& g) {
  g.setZero(m_model.dof_count());
  PotentialRequest rq;
  rq.gradient = &g;
  const EnergyPart external = EnergyPart::External;
  evaluate_potentials(lf, rq, &external);
}

double MechanicalSystem::gradient_and_stiffness(double lf, VecX& g, VecX* magnitude, GeometricStiffness mode) {
  double pi = 0.0;
  g.setZero(m_model.dof_count());
  if (magnitude) magnitude->setZero(m_model.dof_count());
  m_stiffness.set_zero();
  PotentialRequest rq;
  rq.energy = &pi;
  rq.gradient = &g;
  rq.gradient_magnitude = magnitude;
  rq.hessian = &m_stiffness;
  rq.pattern = &m_pattern;
  rq.geometric = mode;
  evaluate_potentials(lf, rq);
  m_fused = {true, lf, mode};
  return pi;
}

void MechanicalSystem::assemble_stiffness(double lf, GeometricStiffness mode) {
  m_fused.valid = false;
  m_stiffness.set_zero();
  PotentialRequest rq;
  rq.hessian = &m_stiffness;
  rq.pattern = &m_pattern;
  rq.geometric = mode;
  evaluate_potentials(lf, rq);
}

void MechanicalSystem::freeze_stiffness(double lf) {
  const GeometricStiffness mode = GeometricStiffness::Symmetric;
  if (!(m_fused.valid && m_fused.lf == lf && m_fused.mode == mode)) {
    assemble_stiffness(lf, mode);
    m_fused = {true, lf, mode};  // m_stiffness is the current state's
  }
  m_frozen = m_stiffness;  // assignment: no allocation once it has the pattern
}

void MechanicalSystem::apply_stiffness(double lf, GeometricStiffness mode, const VecX& x, VecX& y) {
  y.setZero(x.size());
  const PotentialState state = at(lf);
  for (std::size_t k = 0; k < m_potentials.size(); ++k) m_potentials[k]->apply_hessian(state, mode, x, y, *m_workspaces[k]);
}

void MechanicalSystem::add_stiffness_diagonal_blocks(double lf, GeometricStiffness mode, std::vector<Mat6>& blocks) {
  const PotentialState state = at(lf);
  for (std::size_t k = 0; k < m_potentials.size(); ++k)
    m_potentials[k]->add_hessian_diagonal(state, mode, blocks, *m_workspaces[k]);
}

void MechanicalSystem::assemble_mass() {
  if (m_model.solver.mass_matrix == MassMatrixKind::Consistent) {
    if (m_consistent_mass.frame_count() == 0) m_consistent_mass = m_pattern.matrix;
    consistent_mass(m_model, m_rotations, m_pattern, m_consistent_mass);
  } else {
    lumped_mass(m_model, m_rotations, m_lumped_mass);
  }
}

void MechanicalSystem::apply_mass(const VecX& x, VecX& y) const {
  if (m_model.solver.mass_matrix == MassMatrixKind::Consistent) {
    m_consistent_mass.multiply(x, y);
    return;
  }
  y.resize(x.size());
  for (std::size_t i = 0; i < m_lumped_mass.size(); ++i)
    y.segment<6>(6 * i).noalias() = m_lumped_mass[i] * x.segment<6>(6 * i);
}

void MechanicalSystem::mask_blocks(BlockSparseMatrix& A) const {
  const std::vector<char>& m = m_prescribed;
  A.for_each_block([&](int i, int j, Mat6& block) {
    for (int a = 0; a < 6; ++a)
      if (m[6 * i + a]) block.row(a).setZero();
    for (int b = 0; b < 6; ++b)
      if (m[6 * j + b]) block.col(b).setZero();
    if (i == j)
      for (int a = 0; a < 6; ++a)
        if (m[6 * i + a]) block(a, a) = 1.0;
  });
}

const LinearSystem& MechanicalSystem::linear_system(double c_mass, double c_stiffness, double c_frozen, double lf,
                                                    GeometricStiffness mode, bool assembled, bool compressed) {
  m_system.matrix = nullptr;
  m_system.symmetric_blocks = nullptr;
  m_system.apply = nullptr;
  if (assembled) {
    if (!(m_fused.valid && m_fused.lf == lf && m_fused.mode == mode)) assemble_stiffness(lf, mode);
    m_system_blocks.scale_and_add(0.0, c_stiffness, m_stiffness);
    if (c_frozen != 0.0) m_system_blocks.scale_and_add(1.0, c_frozen, m_frozen);
    if (c_mass != 0.0) {
      if (m_model.solver.mass_matrix == MassMatrixKind::Consistent) {
        for (int k = 0; k < m_system_blocks.block_count(); ++k)
          m_system_blocks.block(k) += c_mass * m_consistent_mass.block(k);
      } else {
        for (int i = 0; i < m_model.frame_count(); ++i)
          m_system_blocks.block(m_system_blocks.block_index(i, i)) += c_mass * m_lumped_mass[i];
      }
    }
    mask_blocks(m_system_blocks);
    if (compressed || mode == GeometricStiffness::Full) {
      m_system_blocks.to_sparse(m_system_matrix);
      m_system.matrix = &m_system_matrix;
    }
    if (mode != GeometricStiffness::Full) {
      m_compact_system.refer_to(m_system_blocks);
      m_system.symmetric_blocks = &m_compact_system;
    }
    m_system_blocks.diagonal_blocks(m_system.block_diagonal);
    return m_system;
  }
  // Matrix-free: y = A x with prescribed DOF as identity.
  std::vector<Mat6>& diag = m_system.block_diagonal;
  diag.assign(m_model.frame_count(), Mat6::Zero());
  add_stiffness_diagonal_blocks(lf, mode, diag);
  for (int i = 0; i < m_model.frame_count(); ++i) {
    diag[i] *= c_stiffness;
    if (c_frozen != 0.0) diag[i] += c_frozen * m_frozen.block(m_frozen.block_index(i, i));
    if (c_mass != 0.0) {
      if (m_model.solver.mass_matrix == MassMatrixKind::Consistent)
        diag[i] += c_mass * m_consistent_mass.block(m_consistent_mass.block_index(i, i));
      else
        diag[i] += c_mass * m_lumped_mass[i];
    }
    for (int a = 0; a < 6; ++a)
      if (m_prescribed[6 * i + a]) {
        diag[i].row(a).setZero();
        diag[i].col(a).setZero();
        diag[i](a, a) = 1.0;
      }
  }
  m_free = FreeSystem{c_mass, c_stiffness, c_frozen, lf, mode};
  m_system.apply = [this](const VecX& x, VecX& y) { apply_free_system(x, y); };  // fits std::function's buffer
  return m_system;
}

void MechanicalSystem::apply_free_system(const VecX& x, VecX& y) {
  VecX& xf = m_work_x;
  xf = x;
  zero_prescribed(m_prescribed, xf);
  apply_stiffness(m_free.lf, m_free.mode, xf, y);
  y *= m_free.c_stiffness;
  if (m_free.c_frozen != 0.0) {
    apply_frozen_stiffness(xf, m_work_y);
    y += m_free.c_frozen * m_work_y;
  }
  if (m_free.c_mass != 0.0) {
    if (m_model.solver.mass_matrix == MassMatrixKind::Consistent) {
      m_consistent_mass.multiply(xf, m_work_y);
      y += m_free.c_mass * m_work_y;
    } else {
      for (std::size_t i = 0; i < m_lumped_mass.size(); ++i)
        y.segment<6>(6 * i).noalias() += m_free.c_mass * (m_lumped_mass[i] * xf.segment<6>(6 * i));
    }
  }
  for (std::size_t k = 0; k < m_prescribed.size(); ++k)
    if (m_prescribed[k]) y[static_cast<Eigen::Index>(k)] = x[static_cast<Eigen::Index>(k)];
}

}  // namespace fascia
