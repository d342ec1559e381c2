#include "fascia/geometry/quadrature.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <string>

#include "fascia/geometry/cut_cells.hpp"
#include "fascia/shape/grid_cell.hpp"

namespace fascia {
namespace {

/// Largest Gauss-Legendre order provided.
constexpr int kMaxGaussOrder = 10;
/// Newton iterations on the Legendre roots stop at this step size (machine precision on [-1, 1]).
constexpr double kNewtonTolerance = 1e-15;
constexpr int kMaxNewtonIterations = 100;

/// Barycentric coordinates of the degree-2 rule with 4 points on a tetrahedron: (a, b, b, b)
/// and permutations, a = (5 + 3 sqrt 5) / 20, b = (5 - sqrt 5) / 20, equal weights.
constexpr double kTetDegree2A = 0.5854101966249685;
constexpr double kTetDegree2B = 0.1381966011250105;
/// Degree-2 rule with 3 points on a triangle: (2/3, 1/6, 1/6) and permutations.
constexpr double kTriDegree2A = 2.0 / 3.0;
constexpr double kTriDegree2B = 1.0 / 6.0;

/// A point of a reference rule on the unit cell: local coordinates along the d non-degenerate
/// axes and its fraction of the cell measure (the fractions of one cell sum to 1).
struct CellPoint {
  std::array<double, 3> u{};
  double fraction = 0.0;
};

/// n^d for small non-negative integers.
int integer_power(int n, int d) {
  int r = 1;
  for (int k = 0; k < d; ++k) r *= n;
  return r;
}

/// Legendre polynomial P_n(x) and its derivative, by the three-term recurrence.
void legendre(int n, double x, double& p, double& dp) {
  double p0 = 1.0, p1 = x;
  if (n == 0) {
    p = 1.0;
    dp = 0.0;
    return;
  }
  for (int k = 2; k <= n; ++k) {
    const double pk = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
    p0 = p1;
    p1 = pk;
  }
  p = p1;
  dp = n * (x * p1 - p0) / (x * x - 1.0);
}

/// Tensor-product Gauss-Legendre points of one cell.
std::vector<CellPoint> gauss_cell_rule(int d, int n) {
  std::vector<double> x, w;
  gauss_legendre_01(n, x, w);
  std::vector<CellPoint> rule;
  const int total = integer_power(n, d);
  for (int m = 0; m < total; ++m) {
    CellPoint c;
    c.fraction = 1.0;
    for (int k = 0, rest = m; k < d; ++k, rest /= n) {
      c.u[k] = x[rest % n];
      c.fraction *= w[rest % n];
    }
    rule.push_back(c);
  }
  return rule;
}

/// Points of the reference simplex \f$\{1 \ge y_1 \ge \dots \ge y_d \ge 0\}\f$ (the Kuhn simplex in
/// sorted coordinates), as barycentric coordinates \f$\lambda_0..\lambda_d\f$ of its vertices
/// \f$v_k = e_1 + \dots + e_k\f$ with weights summing to 1.
struct SimplexPoint {
  std::array<double, 4> lambda{};
  double fraction = 0.0;
};

/// All permutations of the d+1 barycentric coordinates (a, b, ..., b), equal weights.
std::vector<SimplexPoint> symmetric_rule(int d, double a, double b) {
  std::vector<SimplexPoint> rule;
  for (int k = 0; k <= d; ++k) {
    SimplexPoint s;
    for (int j = 0; j <= d; ++j) s.lambda[j] = j == k ? a : b;
    s.fraction = 1.0 / (d + 1);
    rule.push_back(s);
  }
  return rule;
}

/// Collapsed (Duffy) Gauss-Legendre rule: \f$y_1 = a_1, y_2 = a_1 a_2, y_3 = a_1 a_2 a_3\f$ with
/// Jacobian \f$a_1^{d-1} a_2^{d-2}\f$, n Gauss points per a_k; all points are strictly inside.
std::vector<SimplexPoint> duffy_rule(int d, int n) {
  std::vector<double> x, w;
  gauss_legendre_01(n, x, w);
  double factorial = 1.0;
  for (int k = 2; k <= d; ++k) factorial *= k;
  std::vector<SimplexPoint> rule;
  const int total = integer_power(n, d);
  for (int m = 0; m < total; ++m) {
    std::array<double, 3> y{};
    double product = 1.0, weight = factorial;
    for (int k = 0, rest = m; k < d; ++k, rest /= n) {
      const size_t i = rest % n;
      product *= x[i];
      y[k] = product;
      weight *= w[i] * std::pow(x[i], d - 1 - k);
    }
    SimplexPoint s;
    s.fraction = weight;
    // Barycentric coordinates from the sorted coordinates: lambda_k = y_k - y_{k+1}.
    for (int k = 0; k <= d; ++k) {
      const double upper = k == 0 ? 1.0 : y[k - 1];
      const double lower = k == d ? 0.0 : y[k];
      s.lambda[k] = upper - lower;
    }
    rule.push_back(s);
  }
  return rule;
}

/// The simplex rule of a given order: 1 the centroid, 2 the degree-2 symmetric rule (2 Gauss
/// points on a segment), >= 3 the collapsed Gauss rule.
std::vector<SimplexPoint> simplex_rule(int d, int per_cell) {
  if (per_cell == 1) {
    const double c = 1.0 / (d + 1);
    std::vector<SimplexPoint> rule = symmetric_rule(d, c, c);
    rule.resize(1);
    rule[0].fraction = 1.0;
    return rule;
  }
  if (per_cell == 2) {
    if (d == 3) return symmetric_rule(d, kTetDegree2A, kTetDegree2B);
    if (d == 2) return symmetric_rule(d, kTriDegree2A, kTriDegree2B);
    const double half_gap = std::sqrt(3.0) / 6.0;  // Gauss points 1/2 -+ 1/(2 sqrt 3)
    return symmetric_rule(d, 0.5 + half_gap, 0.5 - half_gap);
  }
  return duffy_rule(d, per_cell);
}

/// The simplex rule applied to the d! simplices of the Kuhn split of the unit cell: for the
/// permutation p, sorted coordinate \f$y_j = \sum_{k \ge j} \lambda_k\f$ becomes \f$u_{p_j}\f$,
/// exactly the simplices of make_linear.
std::vector<CellPoint> kuhn_cell_rule(int d, int per_cell) {
  const std::vector<SimplexPoint> simplex = simplex_rule(d, per_cell);
  std::array<int, 3> order{0, 1, 2};
  double factorial = 1.0;
  for (int k = 2; k <= d; ++k) factorial *= k;
  std::vector<CellPoint> rule;
  do {
    for (const SimplexPoint& s : simplex) {
      CellPoint c;
      double tail = 0.0;
      for (int j = d; j >= 1; --j) {
        tail += s.lambda[j];
        c.u[order[j - 1]] = tail;
      }
      c.fraction = s.fraction / factorial;
      rule.push_back(c);
    }
  } while (std::next_permutation(order.begin(), order.begin() + d));
  return rule;
}

void check_arguments(const Primitive& shape, const FrameGrid& grid, int per_cell) {
  validate_primitive(shape);
  validate_grid(grid);
  if (per_cell < 1 || per_cell > kMaxGaussOrder) {
    throw std::invalid_argument("integration points: per_cell must be in [1, " +
                                std::to_string(kMaxGaussOrder) + "]");
  }
  if (grid.dimension() != dimension(shape)) {
    throw std::invalid_argument("integration points: the frame grid of a " + primitive_name(shape) +
                                " must have " + std::to_string(dimension(shape)) + " non-degenerate axes");
  }
}

/// Checks that the counts used by grid_for are >= 2.
void check_counts(const std::array<int, 3>& count, int used) {
  for (int a = 0; a < used; ++a) {
    if (count[a] < 2) {
      throw std::invalid_argument("grid_for: at least 2 frames are needed along each non-degenerate axis");
    }
  }
}

}  // namespace

void gauss_legendre_01(int n, std::vector<double>& nodes, std::vector<double>& weights) {
  if (n < 1 || n > kMaxGaussOrder) {
    throw std::invalid_argument("gauss_legendre_01: n must be in [1, " + std::to_string(kMaxGaussOrder) + "]");
  }
  nodes.assign(n, 0.0);
  weights.assign(n, 0.0);
  for (int i = 0; i < n; ++i) {
    // Newton on P_n from the classic estimate of the i-th root (descending in [-1, 1]).
    double x = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
    double p = 0.0, dp = 1.0;
    for (int it = 0; it < kMaxNewtonIterations; ++it) {
      legendre(n, x, p, dp);
      const double step = p / dp;
      x -= step;
      if (std::abs(step) < kNewtonTolerance) break;
    }
    legendre(n, x, p, dp);
    // Map [-1, 1] to [0, 1]: ascending nodes (1 - x) / 2, weights halved.
    nodes[i] = 0.5 * (1.0 - x);
    weights[i] = 1.0 / ((1.0 - x * x) * dp * dp);
  }
}

std::vector<QuadraturePoint> integration_points(const Primitive& shape, const FrameGrid& grid,
                                                int per_cell, CellRule rule) {
  check_arguments(shape, grid, per_cell);
  std::array<int, 3> axes{};
  const int d = non_degenerate_axes(grid, axes);
  const std::vector<CellPoint> reference =
      rule == CellRule::GaussLegendre ? gauss_cell_rule(d, per_cell) : kuhn_cell_rule(d, per_cell);
  const double cell_volume = cell_measure(grid) * measure_factor(shape);

  std::array<int, 3> cells{1, 1, 1};
  for (int k = 0; k < d; ++k) cells[k] = grid.count[axes[k]] - 1;
  // A cylinder's cells that its surface cuts take exact rules (cut_cells.hpp).
  std::optional<CylinderCells> cut_cells;
  if (const auto* cylinder = std::get_if<CylinderShape>(&shape); cylinder && grid_is_axis_aligned(grid))
    cut_cells.emplace(*cylinder, grid, per_cell, rule);
  std::vector<QuadraturePoint> points;
  points.reserve(cells[0] * cells[1] * cells[2] * reference.size());
  GridCell cell;
  cell.dimension = d;
  cell.axes = axes;
  for (int c2 = 0; c2 < cells[2]; ++c2) {
    for (int c1 = 0; c1 < cells[1]; ++c1) {
      for (int c0 = 0; c0 < cells[0]; ++c0) {
        const std::array<int, 3> local{c0, c1, c2};
        cell.corner = {0, 0, 0};
        for (int k = 0; k < d; ++k) cell.corner[axes[k]] = local[k];
        const int index = c0 + cells[0] * (c1 + cells[1] * c2);
        if (cut_cells) {
          const SectionCut status = cut_cells->status(local);
          if (status == SectionCut::Outside) continue;
          if (status == SectionCut::Cut) {
            for (const LocalPoint& r : cut_cells->cut_rule(local))
              points.push_back({cell_point(grid, cell, r.u), r.fraction * cell_volume, index});
            continue;
          }
        }
        for (const CellPoint& r : reference) {
          const Vec3 x = cell_point(grid, cell, r.u);
          if (contains(shape, x)) points.push_back({x, r.fraction * cell_volume, index});
        }
      }
    }
  }
  return points;
}

CellRule cell_rule_for(ShapeFunctionKind kind) {
  return kind == ShapeFunctionKind::Linear ? CellRule::KuhnSimplex : CellRule::GaussLegendre;
}

FrameGrid grid_for(const Primitive& shape, const std::array<int, 3>& count) {
  validate_primitive(shape);
  FrameGrid grid;
  if (const auto* sheet = std::get_if<SheetShape>(&shape)) {
    check_counts(count, 2);
    const int normal = sheet_normal_axis(*sheet);
    const Vec3 lo = sheet->min.cwiseMin(sheet->max), hi = sheet->min.cwiseMax(sheet->max);
    const int a0 = normal == 0 ? 1 : 0;
    const int a1 = normal == 2 ? 1 : 2;
    grid.origin = lo;
    grid.origin[normal] = 0.5 * (lo[normal] + hi[normal]);  // the mid-plane
    grid.axis = {Vec3::Unit(a0), Vec3::Unit(a1), Vec3::Unit(a0).cross(Vec3::Unit(a1))};
    grid.length = {hi[a0] - lo[a0], hi[a1] - lo[a1], 0.0};
    grid.count = {count[0], count[1], 1};
  } else if (const auto* rod = std::get_if<RodShape>(&shape)) {
    check_counts(count, 1);
    Vec3 e, u, v;
    rod_basis(*rod, e, u, v);
    grid.origin = rod->from;
    grid.axis = {e, u, v};
    grid.length = {(rod->to - rod->from).norm(), 0.0, 0.0};
    grid.count = {count[0], 1, 1};
  } else {
    check_counts(count, 3);
    Vec3 lo, hi;
    bounding_box(shape, lo, hi);
    grid.origin = lo;
    grid.length = {hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]};
    grid.count = count;
  }
  return grid;
}

}  // namespace fascia
