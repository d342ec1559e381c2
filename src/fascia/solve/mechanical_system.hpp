#pragma once
/// @file
/// The mechanical system the integrators drive: the total potential
/// \f$\Pi(q) = U(q) + V_{ext}(q; \lambda)\f$ (elasticity of every body, gravity and loads scaled by
/// the load factor \f$\lambda\f$), its gradient, its tangent stiffness (assembled into a fixed
/// block pattern, or applied matrix-free), the mass matrix, and the linear systems
/// \f$(c_M M + c_K K)\,\Delta = b\f$ with prescribed DOF eliminated (identity rows and columns).
/// \f$\Pi\f$ is the sum of the model's potentials (potentials/potential_list.hpp), evaluated in
/// their list's order for every quantity. The system is the mutable side of a simulation (MuJoCo's
/// mjData): it owns the state, the matrices and the potentials' workspaces, so that the model and
/// the potentials stay immutable; its evaluations are therefore not const.

#include <memory>
#include <vector>

#include "fascia/assembly/assembly_pattern.hpp"
#include "fascia/forces/frame_kinematics.hpp"
#include "fascia/model/model.hpp"
#include "fascia/model/state.hpp"
#include "fascia/potentials/potential_list.hpp"
#include "fascia/solve/linear_solver.hpp"

namespace fascia {

class MechanicalSystem {
 public:
  /// With `threaded_kernels`, the frame bodies without enhanced-strain cells are evaluated by
  /// the threaded kernel (forces/parallel_elasticity.hpp); otherwise everything goes through the
  /// reference path (forces/frame_elasticity.hpp). Both give the same results to rounding.
  /// The model must outlive the system.
  explicit MechanicalSystem(const Model& model, bool threaded_kernels = true);

  const Model& model() const { return m_model; }
  const std::vector<char>& prescribed() const { return m_prescribed; }

  /// Evaluates the frame rotations of `state`; every other call refers to this state.
  void set_state(const State& state);
  const State& state() const { return m_state; }
  const FrameRotations& rotations() const { return m_rotations; }

  /// The potentials \f$\Pi\f$ sums.
  const PotentialList& potentials() const { return m_potentials; }
  /// The energy of each potential at load factor lf; they add up to gradient()'s \f$\Pi\f$.
  std::vector<PotentialEnergy> energies(double lf);
  /// Internal energy: the sum of the internal potentials (elasticity, Poisson modes, gauge
  /// stabilisation, FEM and shell elements).
  double elastic_energy();
  /// The sparse block pattern of the model (frames that share an integration point or element).
  const AssemblyPattern& pattern() const { return m_pattern; }
  /// \f$V_{ext}\f$ at load factor lf (zero at rest).
  double external_energy(double lf);
  /// \f$\nabla \Pi\f$ (size 6 N); returns \f$\Pi\f$. With `magnitude`, also the entry-wise sum of
  /// the absolute values of the internal-force contributions (see roundoff_floor).
  double gradient(double lf, VecX& g, VecX* magnitude = nullptr);
  /// \f$\nabla V_{ext}\f$ alone (minus the external generalised force).
  void external_gradient(double lf, VecX& g);

  /// Assembles \f$K\f$ with the given geometric-stiffness mode into stiffness().
  void assemble_stiffness(double lf, GeometricStiffness mode);
  /// gradient() and assemble_stiffness() in one pass over the integration points (F and the
  /// stress of each point are computed once for both). Until the next set_state, linear_system()
  /// with the same lf and mode uses this stiffness instead of assembling it again.
  double gradient_and_stiffness(double lf, VecX& g, VecX* magnitude, GeometricStiffness mode);
  const BlockSparseMatrix& stiffness() const { return m_stiffness; }
  /// \f$y = K x\f$ without assembly, symmetric (or material-only with Off) mode.
  void apply_stiffness(double lf, GeometricStiffness mode, const VecX& x, VecX& y);

  /// Evaluates the mass matrix (lumped or consistent, per the model) at the current state.
  void assemble_mass();
  /// \f$y = M x\f$ with the last assembled mass.
  void apply_mass(const VecX& x, VecX& y) const;

  /// True if assembling K once and running `iterations` CG products on it costs less than
  /// `iterations` matrix-free products (a flop count: per point, n^2 pair blocks of ~700 flops
  /// to assemble, against ~250 flops per neighbour per product; sparse products 72 flops a block).
  bool assembly_pays_off(int iterations) const;

  /// Prepares the masked system \f$A = c_M M + c_K K + c_F K_{frozen}\f$ for `solver` (assembled if
  /// the solver needs it, matrix-free otherwise: then K is applied at the current state with
  /// `mode`; \f$K_{frozen}\f$ is freeze_stiffness()'s, needed only where c_F is not 0). `compressed`:
  /// the assembled system also as a compressed sparse matrix (`LinearSystem::matrix`, for a
  /// factorisation); without it only the blocks are set, unless `mode` is Full (whose
  /// unsymmetric products need the matrix).
  const LinearSystem& linear_system(double c_mass, double c_stiffness, double c_frozen, double lf,
                                    GeometricStiffness mode, bool assembled, bool compressed = true);

  /// Keeps a copy of \f$K\f$ at the current state (load factor lf, symmetric geometric
  /// stiffness): the stiffness of Rayleigh damping, frozen over a time step so that the damping
  /// force is linear in the velocity and its tangent exact (implicit_euler.hpp).
  void freeze_stiffness(double lf);
  /// y = K_frozen x (freeze_stiffness).
  void apply_frozen_stiffness(const VecX& x, VecX& y) const { m_frozen.multiply_symmetric(x, y); }

 private:
  void add_stiffness_diagonal_blocks(double lf, GeometricStiffness mode, std::vector<Mat6>& blocks);
  void mask_blocks(BlockSparseMatrix& A) const;
  PotentialState at(double lf) const { return {m_model, m_state, m_rotations, lf}; }
  /// Every potential of `part` (all of them when null) at load factor lf, per the request.
  void evaluate_potentials(double lf, const PotentialRequest& rq, const EnergyPart* part = nullptr);
  /// y = A x of the matrix-free system prepared by linear_system (its coefficients in m_free).
  void apply_free_system(const VecX& x, VecX& y);

  const Model& m_model;
  std::vector<char> m_prescribed;
  PotentialList m_potentials;
  AssemblyPattern m_pattern;
  PotentialWorkspaces m_workspaces;  ///< one per potential, made on the pattern
  BlockSparseMatrix m_stiffness;
  BlockSparseMatrix m_frozen;  ///< freeze_stiffness()
  BlockSparseMatrix m_consistent_mass;
  std::vector<Mat6> m_lumped_mass;
  BlockSparseMatrix m_system_blocks;
  CompactSymmetricBlocks m_compact_system;  ///< the same for products, when symmetric
  SparseMatrix m_system_matrix;
  LinearSystem m_system;
  State m_state;
  FrameRotations m_rotations;
  /// Set by gradient_and_stiffness: m_stiffness is that of the current state at (lf, mode).
  struct FusedStiffness {
    bool valid = false;
    double lf = 0.0;
    GeometricStiffness mode = GeometricStiffness::Symmetric;
  } m_fused;
  // Work storage kept between calls, so that a time loop does not allocate.
  VecX m_work_x, m_work_y;
  struct FreeSystem {
    double c_mass = 0.0, c_stiffness = 1.0, c_frozen = 0.0, lf = 1.0;
    GeometricStiffness mode = GeometricStiffness::Symmetric;
  } m_free;
};

}  // namespace fascia
