#include "fascia/model/solver_options.hpp"

#include "fascia/math/enum_names.hpp"

namespace fascia {

namespace {

constexpr EnumNames<LinearSolverKind, 7> kLinearSolverNames = {{
    {LinearSolverKind::Ldlt, "ldlt"},
    {LinearSolverKind::Lu, "lu"},
    {LinearSolverKind::Cg, "cg"},
    {LinearSolverKind::CgAssembled, "cg_assembled"},
    {LinearSolverKind::CgMatrixFree, "cg_matrix_free"},
    {LinearSolverKind::LdltReused, "ldlt_reused"},
    {LinearSolverKind::Cholmod, "cholmod"},
}};

}  // namespace

void use_interactive_defaults(SolverOptions& options) {
  options.max_iterations = 1;
  options.geometric_stiffness = GeometricStiffness::Off;
  options.linear_solver = LinearSolverKind::LdltReused;
  options.linear_tolerance = 1e-8;
  options.linear_max_iterations = 25;
  options.warm_start = true;
}

std::string solver_options_conflict(const SolverOptions& options) {
  const LinearSolverKind k = options.linear_solver;
  if (options.geometric_stiffness == GeometricStiffness::Full && k != LinearSolverKind::Ldlt &&
      k != LinearSolverKind::Cholmod && k != LinearSolverKind::Lu)
    return "geometric_stiffness: full is not symmetric and needs a direct linear_solver (cholmod or ldlt, run as LU)";
  return {};
}

const char* to_string(SolverKind kind) { return kind == SolverKind::Static ? "static" : "implicit_euler"; }

const char* to_string(SolverMode mode) { return mode == SolverMode::Interactive ? "interactive" : "converged"; }

const char* to_string(LinearSolverKind kind) { return name_in(kLinearSolverNames, kind); }

const char* to_string(PreconditionerKind kind) {
  return kind == PreconditionerKind::Jacobi ? "jacobi" : "block_jacobi";
}

const char* to_string(GeometricStiffness mode) {
  switch (mode) {
    case GeometricStiffness::Off: return "off";
    case GeometricStiffness::Full: return "full";
    case GeometricStiffness::Symmetric: return "symmetric";
  }
  return "unknown";
}

const char* to_string(MassMatrixKind kind) { return kind == MassMatrixKind::Consistent ? "consistent" : "lumped"; }

std::optional<LinearSolverKind> linear_solver_kind(std::string_view name) {
  return value_in(kLinearSolverNames, name);
}

}  // namespace fascia
