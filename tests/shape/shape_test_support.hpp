#pragma once
/// @file
/// Configurations (volume, sheet, rod frame grids and clouds) and the property checks shared by
/// the shape-function tests: partition of unity, finite-difference gradients, gradients in the
/// hull's subspace, and the linear patch moments.

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "fascia/math/types.hpp"
#include "fascia/shape/frame_grid.hpp"
#include "fascia/shape/shape_function.hpp"
#include "util/finite_difference.hpp"
#include "util/tolerance.hpp"

namespace fascia::test {

/// Tolerance of the exact identities (partition of unity, linear reproduction): round-off only.
inline constexpr double kIdentityTolerance = 1e-12;
/// Finite-difference step as a fraction of the frame spacing: small enough that the h^2
/// truncation stays below 1e-6 relative even 1e-2 spacings from a Shepard frame, large enough
/// that round-off (1e-16 / step) does not matter.
inline constexpr double kStepFraction = 1e-6;

/// A frame grid with tilted axes and an offset origin, so no test relies on world alignment.
inline FrameGrid tilted_grid(const std::array<int, 3>& count, const std::array<double, 3>& length) {
  FrameGrid grid;
  const Mat3 r = Eigen::AngleAxisd(0.7, Vec3(1.0, 2.0, 3.0).normalized()).toRotationMatrix();
  grid.origin = Vec3(0.3, -0.2, 0.5);
  grid.axis = {r.col(0), r.col(1), r.col(2)};
  grid.count = count;
  for (int a = 0; a < 3; ++a) grid.length[a] = count[a] > 1 ? length[a] : 0.0;
  return grid;
}

/// A named configuration: its grid and the projector onto the span of its non-degenerate axes.
struct GridCase {
  std::string name;
  FrameGrid grid;
};

inline std::vector<GridCase> grid_cases() {
  return {{"volume", tilted_grid({4, 3, 5}, {1.5, 0.8, 2.0})},
          {"sheet", tilted_grid({5, 4, 1}, {2.0, 1.2, 0.0})},
          {"rod", tilted_grid({6, 1, 1}, {2.5, 0.0, 0.0})}};
}

/// \f$P = \sum_{a:\,n_a > 1} a_a a_a^T\f$.
inline Mat3 grid_projector(const FrameGrid& grid) {
  Mat3 p = Mat3::Zero();
  for (int a = 0; a < 3; ++a) {
    if (grid.count[a] > 1) p += grid.axis[a] * grid.axis[a].transpose();
  }
  return p;
}

/// Smallest spacing of the non-degenerate axes.
inline double grid_spacing(const FrameGrid& grid) {
  double h = 1e300;
  for (int a = 0; a < 3; ++a) {
    if (grid.count[a] > 1) h = std::min(h, grid.spacing(a));
  }
  return h;
}

/// Frame positions of the grid, in index order.
inline std::vector<Vec3> grid_frames(const FrameGrid& grid) {
  std::vector<Vec3> frames(static_cast<size_t>(grid.frame_count()));
  for (int k = 0; k < grid.count[2]; ++k)
    for (int j = 0; j < grid.count[1]; ++j)
      for (int i = 0; i < grid.count[0]; ++i) frames[static_cast<size_t>(grid.index(i, j, k))] = grid.position(i, j, k);
  return frames;
}

/// Grid frames moved by uniform random offsets of `amplitude` spacings along the non-degenerate
/// axes only (a jittered sheet stays planar, a jittered rod straight): an irregular cloud.
inline std::vector<Vec3> jittered_frames(const FrameGrid& grid, double amplitude, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-amplitude, amplitude);
  std::vector<Vec3> frames = grid_frames(grid);
  for (Vec3& x : frames) {
    for (int a = 0; a < 3; ++a) {
      if (grid.count[a] > 1) x += u(rng) * grid.spacing(a) * grid.axis[a];
    }
  }
  return frames;
}

/// Random points in the grid's span shrunk by `margin` spacings on each side; for sheets and
/// rods, `off_plane` spacings of random offset along the degenerate axes (through-thickness
/// points, whose weights must not depend on the offset).
inline std::vector<Vec3> random_points(const FrameGrid& grid, int n, unsigned seed, double margin = 0.0,
                                       double off_plane = 0.0) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Vec3> points;
  const double h = grid_spacing(grid);
  for (int s = 0; s < n; ++s) {
    Vec3 p = grid.origin;
    for (int a = 0; a < 3; ++a) {
      if (grid.count[a] > 1) {
        const double lo = margin * grid.spacing(a), hi = grid.length[a] - margin * grid.spacing(a);
        p += (lo + (hi - lo) * unit(rng)) * grid.axis[a];
      } else {
        p += off_plane * h * (2.0 * unit(rng) - 1.0) * grid.axis[a];
      }
    }
    points.push_back(p);
  }
  return points;
}

/// Dense weights of all frames at p.
inline VecX dense_weights(const ShapeFunction& shape, const Vec3& p, int frames) {
  std::vector<Neighbour> n;
  shape.evaluate(p, n);
  VecX w = VecX::Zero(frames);
  for (const Neighbour& k : n) w[k.frame] += k.weight;
  return w;
}

/// Dense gradients (frames x 3) at p.
inline MatX dense_gradients(const ShapeFunction& shape, const Vec3& p, int frames) {
  std::vector<Neighbour> n;
  shape.evaluate(p, n);
  MatX g = MatX::Zero(frames, 3);
  for (const Neighbour& k : n) g.row(k.frame) += k.gradient.transpose();
  return g;
}

/// Sum of the weights minus one and norm of the sum of the gradients (times the spacing).
inline void expect_partition_of_unity(const ShapeFunction& shape, const Vec3& p, double spacing) {
  std::vector<Neighbour> n;
  shape.evaluate(p, n);
  ASSERT_FALSE(n.empty());
  double sum = 0.0;
  Vec3 gradient = Vec3::Zero();
  for (const Neighbour& k : n) {
    sum += k.weight;
    gradient += k.gradient;
  }
  EXPECT_NEAR(sum, 1.0, kIdentityTolerance) << "at " << p.transpose();
  EXPECT_LT(gradient.norm() * spacing, kIdentityTolerance) << "at " << p.transpose();
}

/// Analytic gradients against central differences of the dense weights.
inline void expect_gradients_match_fd(const ShapeFunction& shape, const Vec3& p, int frames, double spacing) {
  const auto weights = [&](const VecX& x) { return dense_weights(shape, Vec3(x), frames); };
  const MatX fd = fd_jacobian(weights, VecX(p), kStepFraction * spacing);
  const MatX analytic = dense_gradients(shape, p, frames);
  EXPECT_LT(relative_difference(analytic, fd), kFiniteDifferenceTolerance) << "at " << p.transpose();
}

/// Every gradient lies in the range of the projector P: |(I - P) g| <= tol |g|.
inline void expect_gradients_in_subspace(const ShapeFunction& shape, const Vec3& p, const Mat3& projector) {
  std::vector<Neighbour> n;
  shape.evaluate(p, n);
  for (const Neighbour& k : n) {
    EXPECT_LE(((Mat3::Identity() - projector) * k.gradient).norm(), kIdentityTolerance * (1.0 + k.gradient.norm()))
        << "frame " << k.frame << " at " << p.transpose();
  }
}

/// \f$\sum_i w_i x_i\f$.
inline Vec3 weighted_position(const ShapeFunction& shape, const Vec3& p, const std::vector<Vec3>& frames) {
  std::vector<Neighbour> n;
  shape.evaluate(p, n);
  Vec3 x = Vec3::Zero();
  for (const Neighbour& k : n) x += k.weight * frames[static_cast<size_t>(k.frame)];
  return x;
}

/// \f$\sum_i x_i \nabla w_i^T\f$, which must be the projector for a linearly consistent function.
inline Mat3 gradient_moment(const ShapeFunction& shape, const Vec3& p, const std::vector<Vec3>& frames) {
  std::vector<Neighbour> n;
  shape.evaluate(p, n);
  Mat3 m = Mat3::Zero();
  for (const Neighbour& k : n) m += frames[static_cast<size_t>(k.frame)] * k.gradient.transpose();
  return m;
}

/// Median of a list of values.
inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

}  // namespace fascia::test
