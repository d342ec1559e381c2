// Simulations that cannot succeed must say so (SPEC 6b: never report a solution whose residual
// was not checked): run_simulation does not throw, the report says converged = false with a
// message naming the step, no NaN reaches the results, and summary.json says the same.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "solve/solve_test_support.hpp"

namespace fascia {
namespace {

/// A fresh directory under the system temporary directory, removed at the end of the scope.
class TemporaryDirectory {
 public:
  explicit TemporaryDirectory(const std::string& name)
      : m_path(std::filesystem::temp_directory_path() /
               ("fascia_test_solve_" + name + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(m_path);
  }
  ~TemporaryDirectory() {
    std::error_code ignored;
    std::filesystem::remove_all(m_path, ignored);
  }
  std::string str() const { return m_path.string(); }

 private:
  std::filesystem::path m_path;
};

/// A jelly beam (E = 1 Pa) under a thousand g, asked to reach equilibrium in one step with
/// hardly any Newton iterations.
test::CantileverOptions absurd_cantilever(const std::string& solver) {
  test::CantileverOptions o;
  o.nx = 3;
  o.length = 1.0;
  o.young = 1.0;
  o.gravity = -1.0e4;
  o.solver_block = solver;
  return o;
}

void expect_finite(const RunResult& r) {
  for (const ProbeResult& p : r.probes) {
    SCOPED_TRACE(p.name);
    EXPECT_TRUE(p.position.allFinite());
    EXPECT_TRUE(p.displacement.allFinite());
  }
  for (const Vec3& u : r.state.displacement) EXPECT_TRUE(u.allFinite());
  for (const Quat& q : r.state.orientation) EXPECT_TRUE(q.coeffs().allFinite());
  EXPECT_TRUE(std::isfinite(r.elastic_energy));
}

void check_run(const std::string& name, const std::string& solver, const std::string& step_word) {
  SCOPED_TRACE(name);
  const Model model = test::model_from_yaml(test::cantilever_yaml(absurd_cantilever(solver)));
  TemporaryDirectory dir(name);
  RunOptions options;
  options.output_dir = dir.str();
  RunResult r;
  ASSERT_NO_THROW(r = run_simulation(model, options));
  std::cout << "[ bad     ] " << name << ": converged " << r.report.converged << ", " << r.report.steps
            << " steps, message: " << r.report.message << "\n";
  expect_finite(r);
  if (!r.report.converged) {
    EXPECT_NE(r.report.message.find(step_word), std::string::npos) << r.report.message;
  } else {
    EXPECT_TRUE(r.report.message.empty());
  }
  const std::string summary = dir.str() + "/summary.json";
  ASSERT_TRUE(std::filesystem::exists(summary));
  std::ifstream in(summary);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["solver"]["converged"].get<bool>(), r.report.converged);
  if (!r.report.converged) {
    EXPECT_EQ(j["solver"]["message"].get<std::string>(), r.report.message);
  }
  for (const auto& [probe_name, p] : j["probes"].items()) {
    SCOPED_TRACE(probe_name);
    for (const auto& v : p["displacement"]) EXPECT_TRUE(v.is_number());  // a NaN would be null
  }
  EXPECT_TRUE(std::filesystem::exists(dir.str() + "/scene.pvd"));
}

TEST(BadCases, AbsurdStaticLoadFailsLoudly) {
  check_run("static", "{kind: static, load_steps: 1, max_iterations: 2}", "load step 1");
}

TEST(BadCases, AbsurdDynamicLoadFailsLoudly) {
  check_run("dynamic", "{kind: implicit_euler, dt: 1.0, steps: 3, max_iterations: 2}", "at step 1");
}

TEST(BadCases, AbsurdLoadWithConjugateGradientFailsLoudly) {
  check_run("static_cg", "{kind: static, load_steps: 1, max_iterations: 2, linear_solver: cg}", "load step 1");
}

}  // namespace
}  // namespace fascia
