#pragma once
/// @file
/// How a model is solved: the solver kind, Newton's and the time stepping's settings, the linear
/// solver. Typed values only; the scene loader turns the file's words into them
/// (docs/scene-format.md, `solver:`), and `to_string` gives the same words back for messages
/// and summary.json.

#include <optional>
#include <string>
#include <string_view>

#include "fascia/assembly/geometric_stiffness.hpp"

namespace fascia {

enum class SolverKind { Static, ImplicitEuler };

/// `Converged` (default): every step solved by Newton to the tolerance. `Interactive` (implicit
/// Euler only): one linearised step with the material stiffness, its system solved by CG
/// preconditioned with a reused factorisation and warm-started from the last step.
enum class SolverMode { Converged, Interactive };

/// The linear solvers of solve/linear_solver.hpp:
/// - Cholmod, Ldlt, Lu: sparse direct. Cholmod: CHOLMOD's Cholesky (supernodal or simplicial by
///   size), Eigen's LDLT for an indefinite matrix (solve/cholmod_factor.hpp); Ldlt: Eigen's
///   simplicial LDLT alone;
/// - Cg (storage chosen for the problem size), CgAssembled, CgMatrixFree: preconditioned CG;
/// - LdltReused: CG preconditioned by the Cholmod factorisation of an earlier matrix (ReusedFactorCg).
enum class LinearSolverKind { Ldlt, Lu, Cg, CgAssembled, CgMatrixFree, LdltReused, Cholmod };

enum class PreconditionerKind { Jacobi, BlockJacobi };

enum class MassMatrixKind { Lumped, Consistent };

struct SolverOptions {
  SolverKind kind = SolverKind::Static;
  SolverMode mode = SolverMode::Converged;
  int load_steps = 1;               ///< static
  double tolerance = 1e-10;         ///< relative residual of Newton
  int max_iterations = 50;          ///< Newton iterations per step (implicit Euler: 1 = linearised)
  double dt = 0.01;                 ///< implicit Euler time step (s)
  int steps = 100;                  ///< implicit Euler steps
  double rayleigh_mass = 0.0;       ///< alpha in D = alpha M + beta K
  double rayleigh_stiffness = 0.0;  ///< beta
  LinearSolverKind linear_solver = LinearSolverKind::Cholmod;
  PreconditionerKind preconditioner = PreconditionerKind::BlockJacobi;
  double linear_tolerance = 1e-12;  ///< relative residual of the linear solve
  int linear_max_iterations = 0;    ///< CG iterations; 0 = automatic
  GeometricStiffness geometric_stiffness = GeometricStiffness::Symmetric;
  MassMatrixKind mass_matrix = MassMatrixKind::Lumped;
  int output_every = 1;             ///< write output every n steps
  /// Implicit Euler: 0 = Newton (a new system matrix at every iteration); k >= 1 = modified
  /// Newton: the matrix of the first iteration of every k-th step is reused until the next one.
  int refactor_every = 0;
  /// Static: start each load step from the tangent predictor (the linearised response to the
  /// step's prescribed motions), when it has the lower energy; false: from the prescribed motions alone.
  bool tangent_predictor = true;
  /// Implicit Euler, linearised: the linear solve starts from the last step's update (set by
  /// mode: interactive).
  bool warm_start = false;
};

/// The settings of `mode: interactive` (SolverMode::Interactive), applied before a scene's own
/// keys: one linearised step with the material stiffness, `ldlt_reused` to 1e-8 within 25
/// iterations, warm-started.
void use_interactive_defaults(SolverOptions& options);

/// Why these options cannot run together (empty when they can): `geometric_stiffness: full` is
/// not symmetric and runs on LU only, so it needs the direct solver. Checked once for a scene
/// (the loader, with the file's line) and for a model built in code (the solvers).
std::string solver_options_conflict(const SolverOptions& options);

/// The scene file's word for each value ("ldlt", "cg_assembled", ...), and back.
const char* to_string(SolverKind kind);
const char* to_string(SolverMode mode);
const char* to_string(LinearSolverKind kind);
const char* to_string(PreconditionerKind kind);
const char* to_string(GeometricStiffness mode);
const char* to_string(MassMatrixKind kind);
std::optional<LinearSolverKind> linear_solver_kind(std::string_view name);

}  // namespace fascia
