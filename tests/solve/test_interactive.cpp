// The interactive configuration (`solver: {kind: implicit_euler, mode: interactive}`) and the
// solver it uses, `ldlt_reused`: CG preconditioned by the factorisation of an earlier matrix.
// Each faster path is checked against the reference path: ldlt_reused against ldlt, the
// interactive step against the linearised ldlt step (its rest state against the static
// equilibrium: tests/solve/test_dynamics.cpp, DampedCantilever.SettlesToStaticEquilibrium).
#include <gtest/gtest.h>

#include <iostream>

#include "fascia/solve/implicit_euler.hpp"
#include "fascia/solve/reused_factor_cg.hpp"
#include "solve/solve_test_support.hpp"

namespace fascia {
namespace {

using test::model_from_yaml;
using test::probe;
using test::relative_error;

/// ldlt_reused and the interactive mode solve every system to a relative residual of 1e-8:
/// states that go through a dozen such solves agree to about this.
constexpr double kReusedSolveTolerance = 1e-7;

/// A symmetric positive definite tridiagonal matrix, (mass + s * stiffness of a chain).
SparseMatrix chain_matrix(int n, double stiffness, double wobble) {
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < n; ++i) {
    const double k = stiffness * (1.0 + wobble * std::sin(0.37 * i));
    t.emplace_back(i, i, 1.0 + 2.0 * k);
    if (i + 1 < n) {
      t.emplace_back(i, i + 1, -k);
      t.emplace_back(i + 1, i, -k);
    }
  }
  SparseMatrix A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

LinearSolverOptions reused_options() {
  LinearSolverOptions o;
  o.kind = LinearSolverKind::LdltReused;
  o.tolerance = 1e-10;
  o.max_iterations = 10;
  return o;
}

TEST(ReusedFactorCg, SolvesADriftingMatrixToTheToleranceWithOneFactorisation) {
  const int n = 120;
  const VecX b = VecX::LinSpaced(n, -1.0, 2.0);
  SparseMatrix A = chain_matrix(n, 50.0, 0.0);
  LinearSystem system;
  system.matrix = &A;
  const std::unique_ptr<LinearSolver> solver = make_linear_solver(reused_options());
  for (int step = 0; step < 8; ++step) {
    A = chain_matrix(n, 50.0, 0.003 * step);  // 2 % from the factorised one by the end
    solver->factorize(system);
    VecX x = VecX::Zero(n);
    const LinearSolveReport r = solver->solve(b, x);
    ASSERT_TRUE(r.success) << r.message;
    const VecX exact = Eigen::SimplicialLDLT<SparseMatrix>(A).solve(b);
    EXPECT_LT((x - exact).norm(), 1e-8 * exact.norm()) << "step " << step;
    EXPECT_LE((A * x - b).norm(), 10 * 1e-10 * b.norm()) << "step " << step;
    if (step > 0) {
      EXPECT_GT(r.iterations, 0) << "solved by CG, not by a new factor";
    }
  }
  EXPECT_EQ(solver->factorizations(), 1);
}

TEST(ReusedFactorCg, FactorisesAgainWhenTheMatrixHasChangedTooMuch) {
  const int n = 120;
  const VecX b = VecX::Ones(n);
  SparseMatrix A = chain_matrix(n, 1.0, 0.0);
  LinearSystem system;
  system.matrix = &A;
  const std::unique_ptr<LinearSolver> solver = make_linear_solver(reused_options());
  solver->factorize(system);
  VecX x = VecX::Zero(n);
  ASSERT_TRUE(solver->solve(b, x).success);
  A = chain_matrix(n, 1e4, 0.5);  // ten thousand times stiffer: 10 CG iterations cannot do it
  solver->factorize(system);
  x.setZero();
  const LinearSolveReport r = solver->solve(b, x);
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_EQ(solver->factorizations(), 2);
  EXPECT_LE((A * x - b).norm(), 10 * 1e-10 * b.norm());
}

/// 6 x 3 x 3 frames, 2.5 x 1 x 1 m, E = 10 MPa, 100 kg under gravity, with the solver map
/// `{solver_keys}` ("" for a static solve).
Model stiff_cantilever(const std::string& solver_keys) {
  test::CantileverOptions o;
  o.nx = 6;
  o.length = 2.5;
  o.young = 1.0e7;
  if (!solver_keys.empty()) o.solver_block = "{" + solver_keys + "}";
  return model_from_yaml(test::cantilever_yaml(o));
}

TEST(ReusedFactorCg, NewtonStepsEqualThoseOfLdlt) {
  const std::string common = "kind: implicit_euler, dt: 0.01, steps: 12, rayleigh_mass: 2, tolerance: 1.0e-10";
  const Model direct_model = stiff_cantilever(common);
  const Model reused_model = stiff_cantilever(common + ", linear_solver: ldlt_reused, linear_tolerance: 1.0e-10");
  ImplicitEuler direct(direct_model), reused(reused_model);
  State a = make_rest_state(direct_model), b = make_rest_state(reused_model);
  int direct_factorizations = 0, reused_factorizations = 0;
  for (int k = 0; k < 12; ++k) {
    direct_factorizations += direct.step(a).factorizations;
    const StepReport r = reused.step(b);
    ASSERT_TRUE(r.converged);
    reused_factorizations += r.factorizations;
  }
  std::cout << "[ interactive ] 12 Newton steps: ldlt " << direct_factorizations << " factorisations, ldlt_reused "
            << reused_factorizations << "\n";
  const VecX qa = a.get_flat(), qb = b.get_flat();
  EXPECT_LT((qa - qb).norm(), kReusedSolveTolerance * qa.norm());
  EXPECT_LT(reused_factorizations, direct_factorizations / 4);
}

TEST(InteractiveMode, TakesTheLinearisedStepOfTheMaterialStiffness) {
  // The interactive step is the linearised implicit Euler step with the material stiffness,
  // whatever solves its system: the same states as ldlt with those keys, to the solve's tolerance.
  const std::string common = "kind: implicit_euler, dt: 0.01, steps: 12, rayleigh_mass: 2";
  const Model interactive = stiff_cantilever(common + ", mode: interactive");
  const Model linearised =
      stiff_cantilever(common + ", max_iterations: 1, geometric_stiffness: off, linear_tolerance: 1.0e-12");
  const RunResult fast = run_simulation(interactive), reference = run_simulation(linearised);
  ASSERT_TRUE(fast.report.converged) << fast.report.message;
  ASSERT_TRUE(reference.report.converged) << reference.report.message;
  int factorizations = 0;
  for (const StepReport& s : fast.report.step_reports) factorizations += s.factorizations;
  EXPECT_LT(factorizations, 4);
  for (const char* name : {"tip", "mid"}) {
    SCOPED_TRACE(name);
    EXPECT_LT(relative_error(probe(fast, name).displacement, probe(reference, name).displacement),
              kReusedSolveTolerance);
  }
}

TEST(InteractiveMode, SetsTheRealTimeDefaultsAndTheFileKeysWin) {
  const SolverOptions s = stiff_cantilever("kind: implicit_euler, mode: interactive").solver;
  EXPECT_EQ(s.mode, SolverMode::Interactive);
  EXPECT_EQ(s.max_iterations, 1);
  EXPECT_EQ(s.geometric_stiffness, GeometricStiffness::Off);
  EXPECT_EQ(s.linear_solver, LinearSolverKind::LdltReused);
  EXPECT_TRUE(s.warm_start);
  const SolverOptions t = stiff_cantilever(
      "kind: implicit_euler, mode: interactive, linear_max_iterations: 7, geometric_stiffness: symmetric").solver;
  EXPECT_EQ(t.linear_max_iterations, 7);
  EXPECT_EQ(t.geometric_stiffness, GeometricStiffness::Symmetric);
  const SolverOptions u = stiff_cantilever("kind: implicit_euler").solver;
  EXPECT_EQ(u.mode, SolverMode::Converged);
  EXPECT_FALSE(u.warm_start);
}

TEST(InteractiveMode, IsRefusedForAStaticSolveWithTheLineAndKey) {
  try {
    stiff_cantilever("kind: static, mode: interactive");
    FAIL() << "accepted mode: interactive on a static solve";
  } catch (const std::exception& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("test.yaml:"), std::string::npos) << what;
    EXPECT_NE(what.find("mode"), std::string::npos) << what;
    EXPECT_NE(what.find("implicit_euler"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace fascia
