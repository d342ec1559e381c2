/// Time per shell triangle of the corotational CST + DKT element (issue 13, item 2): energy alone,
/// energy and gradient, energy, gradient and Hessian (with and without the geometric term), on one
/// thread, against the nested automatic differentiation it replaced (tests/shell/shell_reference.hpp).
/// The configurations are 64 large motions of an irregular triangle (a rigid turn, 10-20 %
/// displacements, node rotations up to 0.5 rad).
///
/// Usage: bench_shell_element [--seconds S]

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "fascia/shell/shell_element.hpp"
#include "shell/shell_reference.hpp"

using namespace fascia;

namespace {

struct Configuration {
  std::array<Vec3, 3> x;
  std::array<Mat3, 3> R;
};

Mat3 rotation(const Vec3& v) {
  return Eigen::AngleAxisd(v.norm(), v.norm() > 0 ? v.normalized() : Vec3::UnitX()).toRotationMatrix();
}

std::vector<Configuration> large_motions(const std::array<Vec3, 3>& rest, int count) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Configuration> out(count);
  for (Configuration& c : out) {
    const Mat3 Q = rotation(2.1 * Vec3(u(rng), u(rng), u(rng)).normalized());
    for (int a = 0; a < 3; ++a) {
      c.x[a] = Q * (rest[a] + 0.2 * Vec3(u(rng), u(rng), u(rng)));
      c.R[a] = Q * rotation(0.5 * Vec3(u(rng), u(rng), u(rng)));
    }
  }
  return out;
}

/// Microseconds per call of evaluate(configuration), repeated over the set for about `seconds`.
template <class Evaluate>
double microseconds_per_call(const std::vector<Configuration>& set, double seconds, Evaluate&& evaluate) {
  using Clock = std::chrono::steady_clock;
  double sink = 0.0;
  long calls = 0;
  const Clock::time_point start = Clock::now();
  double elapsed = 0.0;
  while (elapsed < seconds) {
    for (const Configuration& c : set) sink += evaluate(c);
    calls += static_cast<long>(set.size());
    elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  }
  if (sink == 0.123456789) std::printf(" ");  // keeps the evaluations from being optimised away
  return 1e6 * elapsed / static_cast<double>(calls);
}

}  // namespace

int main(int argc, char** argv) {
  double seconds = 1.0;
  for (int k = 1; k < argc; ++k) {
    if (!std::strcmp(argv[k], "--seconds") && k + 1 < argc) {
      seconds = std::atof(argv[++k]);
    } else {
      std::fprintf(stderr, "usage: %s [--seconds S]\n", argv[0]);
      return 2;
    }
  }
  const std::array<Vec3, 3> rest = {Vec3(0.1, -0.2, 0.05), Vec3(1.3, 0.1, -0.1), Vec3(0.4, 0.9, 0.2)};
  ShellMaterial material;
  material.young = 1e5;
  material.poisson = 0.3;
  material.thickness = 0.02;
  const ShellElementRest element = make_shell_element({0, 1, 2}, rest, {Mat3::Identity(), Mat3::Identity(), Mat3::Identity()}, material);
  const std::vector<Configuration> set = large_motions(rest, 64);

  const auto run = [&](bool gradient, bool hessian, bool material_only) {
    ShellElementRequest rq;
    rq.gradient = gradient;
    rq.hessian = hessian;
    rq.material_only = material_only;
    return microseconds_per_call(set, seconds, [&](const Configuration& c) {
      const ShellElementEvaluation ev = shell_element(element, c.x, c.R, rq);
      return ev.energy + ev.gradient[0] + ev.hessian(3, 4);
    });
  };
  std::printf("shell triangle, one thread, us per call\n");
  std::printf("energy                                 %10.3f\n", run(false, false, false));
  std::printf("energy + gradient                      %10.3f\n", run(true, false, false));
  std::printf("energy + gradient + Hessian            %10.3f\n", run(true, true, false));
  std::printf("energy + gradient + material Hessian   %10.3f\n", run(true, true, true));
  std::printf("nested automatic differentiation       %10.3f\n",
              microseconds_per_call(set, seconds, [&](const Configuration& c) {
                const ShellElementEvaluation ev = test::shell_element_by_nested_automatic_differentiation(element, c.x, c.R);
                return ev.energy + ev.gradient[0] + ev.hessian(3, 4);
              }));
  return 0;
}
