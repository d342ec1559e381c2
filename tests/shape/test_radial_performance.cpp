#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>

#include "shape/radial_test_support.hpp"

namespace fascia::test {
namespace {

/// Generous bound on the build of a 1e4-frame x 1e5-point table (about 0.2 s in Release), so
/// that Debug and sanitizer builds pass too while a quadratic search would still fail it.
constexpr double kMaxSeconds = 60.0;

/// Evaluates the shape at every point; returns the elapsed seconds and the neighbour total.
double time_evaluation(const ShapeFunction& shape, const std::vector<Vec3>& points, long long& neighbours) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<Neighbour> n;
  neighbours = 0;
  for (const Vec3& p : points) {
    shape.evaluate(p, n);
    neighbours += static_cast<long long>(n.size());
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

TEST(ShepardWendlandPerformance, TenThousandFramesHundredThousandPoints) {
  const FrameGrid grid = tilted_grid({25, 20, 20}, {2.4, 1.9, 1.9});  // 10 000 frames
  const std::vector<Vec3> frames = jittered_frames(grid, kJitter, 31);
  const std::vector<Vec3> points = random_points(grid, 100000, 32);
  long long count = 0;

  auto start = std::chrono::steady_clock::now();
  const auto shepard = make_shepard(frames, RadialOptions{});
  const double shepard_build = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double shepard_eval = time_evaluation(*shepard, points, count);
  EXPECT_EQ(count, 8LL * 100000);
  std::printf("[ timing   ] shepard: build %.3f s, 1e5 evaluations %.3f s\n", shepard_build, shepard_eval);

  RadialOptions options;
  options.support_radius = 2.2 * grid_spacing(grid);
  start = std::chrono::steady_clock::now();
  const auto wendland = make_wendland(frames, options);
  const double wendland_build = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double wendland_eval = time_evaluation(*wendland, points, count);
  std::printf("[ timing   ] wendland: build %.3f s, 1e5 evaluations %.3f s, %.1f neighbours per point\n",
              wendland_build, wendland_eval, static_cast<double>(count) / 1e5);
  EXPECT_LT(shepard_build + shepard_eval + wendland_build + wendland_eval, kMaxSeconds);
}

}  // namespace
}  // namespace fascia::test
