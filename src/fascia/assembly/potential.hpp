#pragma once
/// @file
/// The one shape of every force model. A potential is a term of the total potential energy
/// \f$\Pi(q) = \sum_p \Pi_p(q)\f$ that Newton minimises: the frame elasticity of a body (with its
/// Poisson modes), its gauge stabilisation, an FEM or a shell body's elements, the external loads,
/// and the coupling terms to come. Each declares its stencils (the frames its units couple, for
/// the one sparse pattern: assembly_pattern.hpp) and gives its energy, gradient and Hessian
/// (assembled through its stencils' block tables, applied to a vector, or its diagonal blocks).
/// The MechanicalSystem (solve/mechanical_system.hpp) is a list of potentials, and the energies that
/// summary.json reports come from the same list. How to add one: docs/architecture.md.
///
/// A potential evaluates all its stencils in one call rather than one call a stencil: the threaded
/// kernel of the frame bodies batches runs of points and sums per frame in a fixed order, which a
/// per-stencil call could not do (docs/architecture.md, "Potentials").

#include <memory>
#include <string_view>
#include <vector>

#include "fascia/assembly/assembly_pattern.hpp"
#include "fascia/assembly/geometric_stiffness.hpp"
#include "fascia/math/types.hpp"

namespace fascia {

struct Model;
struct State;
struct FrameRotations;

/// The force functions of forces/, fem/ and shell/ evaluate one body, or every body with this.
inline constexpr int kAllBodies = -1;
/// Whether body b is evaluated when `only` is asked for (a body index or kAllBodies).
inline bool selects(int only, std::size_t b) { return only == kAllBodies || static_cast<std::size_t>(only) == b; }

/// Where a potential is evaluated: the model, the state, the frames' rotations of that state
/// (forces/frame_kinematics.hpp), and the load factor that scales the external loads.
struct PotentialState {
  const Model& model;
  const State& state;
  const FrameRotations& rotations;
  double load_factor = 1.0;
};

/// What to evaluate. Outputs are added to (not overwritten); a null output is not computed.
struct PotentialRequest {
  double* energy = nullptr;  ///< += the energy
  VecX* gradient = nullptr;  ///< += its gradient (size 6 N)
  /// += |per-unit contributions| of the gradient, entry-wise: the scale of the internal forces,
  /// from which the round-off floor of the residual follows.
  VecX* gradient_magnitude = nullptr;
  BlockSparseMatrix* hessian = nullptr;      ///< += its Hessian blocks, in `pattern`'s layout
  const AssemblyPattern* pattern = nullptr;  ///< required with hessian
  GeometricStiffness geometric = GeometricStiffness::Symmetric;
};

/// Whether a term is internal (elastic: summary.json's energy.elastic) or the potential of the
/// external loads (gravity, forces, pressure).
enum class EnergyPart { Internal, External };

/// The scratch storage of a potential's evaluations (work arrays, per-thread buffers, partial
/// sums), made once by the potential (make_workspace) and owned by whoever evaluates it, who passes
/// it to every call. A potential is immutable once bound, like the Model; all the storage that an
/// evaluation writes is in its caller's hands (the mjModel / mjData split of MuJoCo), so that two
/// systems can evaluate one potential, each with its own workspace, and nothing is `mutable`.
/// A potential that needs no storage keeps this empty base.
class PotentialWorkspace {
 public:
  virtual ~PotentialWorkspace() = default;
};

class Potential {
 public:
  virtual ~Potential() = default;

  /// The term's name in summary.json: frame_elasticity, gauge_stabilization, fem_elasticity,
  /// shell_elasticity, external_loads (frame_elasticity_threaded: the threaded kernel's several
  /// bodies, on the solvers' path only; the energies reported come from the reference path).
  virtual std::string_view name() const = 0;
  /// The body it belongs to (index in Model::bodies), or -1 for a term over several bodies.
  virtual int body() const = 0;
  virtual EnergyPart part() const { return EnergyPart::Internal; }

  /// Declares the stencils whose blocks the Hessian fills (none: diagonal blocks only).
  virtual void declare_stencils(PatternBuilder& pattern) const = 0;
  /// Called once the pattern is built, before any evaluation (a potential may build tables on it).
  virtual void bind(const AssemblyPattern& /*pattern*/) {}

  /// The storage its evaluations need (after bind): passed back to every call below.
  virtual std::unique_ptr<PotentialWorkspace> make_workspace() const { return std::make_unique<PotentialWorkspace>(); }

  virtual void evaluate(const PotentialState& at, const PotentialRequest& request, PotentialWorkspace& work) const = 0;
  /// y += H x without assembly (mode Off or Symmetric).
  virtual void apply_hessian(const PotentialState& at, GeometricStiffness mode, const VecX& x, VecX& y,
                             PotentialWorkspace& work) const = 0;
  /// Adds the 6x6 diagonal blocks of H (block-Jacobi preconditioning).
  virtual void add_hessian_diagonal(const PotentialState& at, GeometricStiffness mode, std::vector<Mat6>& blocks,
                                    PotentialWorkspace& work) const = 0;
};

/// The workspace that potential `W`'s make_workspace made, in its own methods.
template <class W>
W& workspace_of(PotentialWorkspace& work) {
  return static_cast<W&>(work);
}

}  // namespace fascia
