#include "fascia/geometry/cut_cells.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <utility>

#include "fascia/geometry/caratheodory.hpp"

namespace fascia {
namespace {

/// Longest sub-interval integrated by one Gauss rule (an angle, or a length relative to the
/// radius), and its number of points: the integrands are smooth, so this reaches round-off.
constexpr double kLongestSubArc = std::numbers::pi / 16.0;
constexpr int kSubArcGaussPoints = 8;
/// Pieces and overlaps thinner than this fraction of the radius are empty.
constexpr double kThinFraction = 1e-13;
/// Grid lines closer than this fraction of the radius to a tangent at +-r are taken as on it.
constexpr double kSnapFraction = 1e-12;
/// Largest total degree of a cut tetrahedron's rule, and largest degree per coordinate of a
/// cut section's rule (per_cell above them keeps these).
constexpr int kMaxSimplexDegree = 3;
constexpr int kMaxSectionDegree = 4;

/// Degree of the section rule of a Gauss-Legendre cut cell, and total degree of a cut
/// tetrahedron's rule.
int section_degree(int per_cell) { return std::clamp(per_cell, 2, kMaxSectionDegree); }
int simplex_degree(int per_cell) { return std::clamp(per_cell, 1, kMaxSimplexDegree); }

struct Rule1d {
  std::vector<double> x, w;
};

/// Gauss-Legendre on [lo, hi] with n points.
Rule1d gauss_on(double lo, double hi, int n) {
  Rule1d r;
  gauss_legendre_01(n, r.x, r.w);
  for (std::size_t k = 0; k < r.x.size(); ++k) {
    r.x[k] = lo + (hi - lo) * r.x[k];
    r.w[k] *= hi - lo;
  }
  return r;
}

/// Gauss points on [lo, hi] split into pieces of at most `longest`.
Rule1d composite_gauss_on(double lo, double hi, double longest) {
  Rule1d r;
  const int pieces = std::max(1, static_cast<int>(std::ceil((hi - lo) / longest)));
  for (int p = 0; p < pieces; ++p) {
    const Rule1d g = gauss_on(lo + (hi - lo) * p / pieces, lo + (hi - lo) * (p + 1) / pieces, kSubArcGaussPoints);
    r.x.insert(r.x.end(), g.x.begin(), g.x.end());
    r.w.insert(r.w.end(), g.w.begin(), g.w.end());
  }
  return r;
}

/// Legendre polynomials P_0..P_n at x.
std::vector<double> legendre_values(int n, double x) {
  std::vector<double> p(n + 1, 1.0);
  if (n >= 1) p[1] = x;
  for (int k = 2; k <= n; ++k) p[k] = ((2.0 * k - 1.0) * x * p[k - 1] - (k - 1.0) * p[k - 2]) / k;
  return p;
}

/// A region of the section: the rectangle, the disk, and optionally one side of the rectangle's
/// diagonal from (a0, b0) to (a1, b1): side +1 keeps t_u >= t_v (a >= diagonal(b)), -1 keeps
/// t_u <= t_v, 0 keeps both.
struct SectionRegion {
  SectionRectangle r;
  double radius = 1.0;
  int side = 0;

  double diagonal(double b) const { return r.a0 + (r.a1 - r.a0) * (b - r.b0) / (r.b1 - r.b0); }
  double half_chord(double b) const { return std::sqrt(std::max(0.0, radius * radius - b * b)); }
  /// The region's chord at height b (empty when lo >= hi).
  std::pair<double, double> chord(double b) const {
    const double h = half_chord(b);
    double lo = std::max(r.a0, -h), hi = std::min(r.a1, h);
    if (side > 0) lo = std::max(lo, diagonal(b));
    if (side < 0) hi = std::min(hi, diagonal(b));
    return {lo, hi};
  }
  /// True if the circle bounds the chord at height b.
  bool circle_bounds(double b) const {
    const double h = half_chord(b);
    const double left = side > 0 ? std::max(r.a0, diagonal(b)) : r.a0;
    const double right = side < 0 ? std::min(r.a1, diagonal(b)) : r.a1;
    return -h > left || h < right;
  }
  /// True if a point of the circle is in the rectangle and on the kept side of the diagonal.
  bool holds_circle_point(double a, double b) const {
    if (a < r.a0 || a > r.a1 || b < r.b0 || b > r.b1) return false;
    // Exclusive sides, so that a piece on the diagonal (a tangent there) is counted once.
    if (side > 0) return a >= diagonal(b);
    if (side < 0) return a < diagonal(b);
    return true;
  }
};

/// Heights b in (b0, b1) where the diagonal meets the circle.
std::vector<double> diagonal_circle_heights(const SectionRegion& g, double b0, double b1) {
  // a = c0 + s b on a^2 + b^2 = r^2: (1 + s^2) b^2 + 2 s c0 b + c0^2 - r^2 = 0.
  const SectionRectangle& r = g.r;
  const double s = (r.a1 - r.a0) / (r.b1 - r.b0), c0 = r.a0 - s * r.b0;
  const double qa = 1.0 + s * s, qb = 2.0 * s * c0, qc = c0 * c0 - g.radius * g.radius;
  const double disc = qb * qb - 4.0 * qa * qc;
  std::vector<double> out;
  if (!(disc > 0.0)) return out;
  for (double sign : {-1.0, 1.0}) {
    const double b = (-qb + sign * std::sqrt(disc)) / (2.0 * qa);
    if (b > b0 && b < b1) out.push_back(b);
  }
  return out;
}

/// The b values where a chord end changes branch (rectangle edge, circle, diagonal).
std::vector<double> section_breaks(const SectionRegion& g, double b0, double b1) {
  std::vector<double> breaks{b0, b1};
  for (double c : {g.r.a0, g.r.a1})
    if (std::abs(c) < g.radius) {
      const double h = std::sqrt(g.radius * g.radius - c * c);
      for (double b : {-h, h})
        if (b > b0 && b < b1) breaks.push_back(b);
    }
  if (g.side != 0)
    for (double b : diagonal_circle_heights(g, b0, b1)) breaks.push_back(b);
  std::sort(breaks.begin(), breaks.end());
  return breaks;
}

/// A dense positive rule over the region: `across` Gauss points along a on each chord, and
/// composite Gauss points along b (or along the angle b = r sin(theta), where the circle bounds
/// the chord) over each piece between breaks.
std::vector<SectionPoint> dense_rule(const SectionRegion& g, int across) {
  std::vector<SectionPoint> rule;
  const double radius = g.radius, thin = kThinFraction * radius;
  const double b0 = std::max(g.r.b0, -radius), b1 = std::min(g.r.b1, radius);
  if (!(b1 - b0 > thin)) return rule;
  const std::vector<double> breaks = section_breaks(g, b0, b1);
  for (std::size_t k = 0; k + 1 < breaks.size(); ++k) {
    const double p0 = breaks[k], p1 = breaks[k + 1];
    if (!(p1 - p0 > thin)) continue;
    // Tested off the middle: a rectangle edge at |a| = r touches the circle at b = 0 only.
    bool circular = false, empty = true;
    for (double f : {0.25, 0.5, 0.75}) {
      const double b = p0 + f * (p1 - p0);
      const auto [lo, hi] = g.chord(b);
      empty = empty && !(hi - lo > thin);
      circular = circular || g.circle_bounds(b);
    }
    if (empty) continue;
    std::vector<std::pair<double, double>> outer;  // (b, weight)
    if (circular) {
      const Rule1d t = composite_gauss_on(std::asin(std::clamp(p0 / radius, -1.0, 1.0)),
                                          std::asin(std::clamp(p1 / radius, -1.0, 1.0)), kLongestSubArc);
      for (std::size_t q = 0; q < t.x.size(); ++q)
        outer.emplace_back(radius * std::sin(t.x[q]), t.w[q] * radius * std::cos(t.x[q]));
    } else {
      const Rule1d t = composite_gauss_on(p0, p1, kLongestSubArc * radius);
      for (std::size_t q = 0; q < t.x.size(); ++q) outer.emplace_back(t.x[q], t.w[q]);
    }
    for (const auto& [b, wb] : outer) {
      const auto [lo, hi] = g.chord(b);
      if (!(hi > lo)) continue;
      const Rule1d t = gauss_on(lo, hi, across);
      for (std::size_t q = 0; q < t.x.size(); ++q) rule.push_back({t.x[q], b, wb * t.w[q]});
    }
  }
  return rule;
}

/// Keeps the points of a dense rule that Carathéodory's compression keeps for this basis.
template <typename Point>
std::vector<Point> compressed(const std::vector<Point>& dense, const MatX& basis, double Point::*weight) {
  std::vector<double> w;
  for (const Point& p : dense) w.push_back(p.*weight);
  const std::vector<double> kept = caratheodory_compress(basis, w);
  std::vector<Point> out;
  for (std::size_t q = 0; q < dense.size(); ++q)
    if (kept[q] > 0.0) {
      out.push_back(dense[q]);
      out.back().*weight = kept[q];
    }
  return out;
}

/// Values of the Legendre products P_i(alpha) P_j(beta), i, j <= degree, at each point (the
/// rectangle mapped onto [-1, 1]^2). With `serendipity`, the product of the two highest degrees
/// is left out: for degree 2 that leaves the 8 moments a trilinear cell's fields need
/// (1, a, b, ab, a^2, b^2, a^2 b, a b^2; a^2 b^2 appears in no gradient), so one point fewer.
MatX section_basis(const SectionRectangle& r, const std::vector<SectionPoint>& points, int degree, bool serendipity) {
  const int n = degree + 1;
  MatX basis(n * n - (serendipity ? 1 : 0), static_cast<Eigen::Index>(points.size()));
  for (std::size_t q = 0; q < points.size(); ++q) {
    const std::vector<double> pa = legendre_values(degree, (2.0 * points[q].a - r.a0 - r.a1) / (r.a1 - r.a0));
    const std::vector<double> pb = legendre_values(degree, (2.0 * points[q].b - r.b0 - r.b1) / (r.b1 - r.b0));
    for (int i = 0, row = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        if (!(serendipity && i == degree && j == degree)) basis(row++, static_cast<Eigen::Index>(q)) = pa[i] * pb[j];
  }
  return basis;
}

/// Values of the monomials of total degree <= degree in 2u - 1 (local coordinates), at each point.
MatX simplex_basis(const std::vector<LocalPoint>& points, int degree) {
  std::vector<std::array<int, 3>> powers;
  for (int i = 0; i <= degree; ++i)
    for (int j = 0; i + j <= degree; ++j)
      for (int k = 0; i + j + k <= degree; ++k) powers.push_back({i, j, k});
  MatX basis(static_cast<Eigen::Index>(powers.size()), static_cast<Eigen::Index>(points.size()));
  for (std::size_t q = 0; q < points.size(); ++q)
    for (std::size_t m = 0; m < powers.size(); ++m) {
      double v = 1.0;
      for (int c = 0; c < 3; ++c) v *= std::pow(2.0 * points[q].u[c] - 1.0, powers[m][c]);
      basis(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(q)) = v;
    }
  return basis;
}

/// The compressed rule of a region of the section, exact for a^i b^j with i, j <= degree (less
/// a^degree b^degree with `serendipity`).
std::vector<SectionPoint> region_rule(const SectionRegion& g, int degree, bool serendipity = false) {
  const std::vector<SectionPoint> dense = dense_rule(g, degree / 2 + 1);
  if (dense.empty()) return dense;
  return compressed(dense, section_basis(g.r, dense, degree, serendipity), &SectionPoint::weight);
}

/// The axial interval of the Kuhn tetrahedron whose order puts the axis at `rank` (0 first:
/// t_a >= both; 1 between; 2 last) for a section point with local coordinates tu, tv.
std::pair<double, double> axial_interval(int rank, double tu, double tv) {
  const double lo = std::min(tu, tv), hi = std::max(tu, tv);
  if (rank == 0) return {hi, 1.0};
  if (rank == 1) return {lo, hi};
  return {0.0, lo};
}

/// The geometry of one column of cells: the cylinder's axes and the cell sizes.
struct Column {
  int ia = 0, iu = 1, iv = 2;
  double ha = 1.0, hu = 1.0, hv = 1.0;
  SectionRectangle r;

  LocalPoint local(double ta, double a, double b, double fraction) const {
    LocalPoint p;
    p.u[ia] = ta;
    p.u[iu] = (a - r.a0) / hu;
    p.u[iv] = (b - r.b0) / hv;
    p.fraction = fraction;
    return p;
  }
};

/// Gauss-Legendre cut cell: per_cell points along the axis times the section's rule.
std::vector<LocalPoint> gauss_cut_rule(const Column& col, double radius, int per_cell) {
  std::vector<double> x, w;
  gauss_legendre_01(per_cell, x, w);
  std::vector<LocalPoint> rule;
  // per_cell 1 and 2 need only the trilinear fields' 8 moments; more points per axis ask for
  // the full cell's degree per_cell in each coordinate, up to kMaxSectionDegree (the
  // compression's cost grows as the cube of the moments' count).
  const int degree = section_degree(per_cell);
  for (const SectionPoint& s : region_rule({col.r, radius, 0}, degree, degree == 2))
    for (std::size_t k = 0; k < x.size(); ++k) rule.push_back(col.local(x[k], s.a, s.b, w[k] * s.weight / (col.hu * col.hv)));
  return rule;
}

/// Kuhn cut cell: per tetrahedron, the dense section rule of its half times Gauss points in its
/// axial interval, compressed to the moments of total degree `degree`.
std::vector<LocalPoint> kuhn_cut_rule(const Column& col, double radius, int degree) {
  const int axial_points = degree / 2 + 1;  // exact for degree along the axis
  const int across = (degree + 1) / 2 + 1;  // the axial integral raises the section degree by one
  std::vector<double> x, w;
  gauss_legendre_01(axial_points, x, w);
  std::vector<LocalPoint> rule;
  for (int side : {1, -1})
    for (int rank = 0; rank < 3; ++rank) {
      std::vector<LocalPoint> dense;
      for (const SectionPoint& s : dense_rule({col.r, radius, side}, across)) {
        const double tu = (s.a - col.r.a0) / col.hu, tv = (s.b - col.r.b0) / col.hv;
        const auto [lo, hi] = axial_interval(rank, tu, tv);
        if (!(hi > lo)) continue;
        for (std::size_t k = 0; k < x.size(); ++k)
          dense.push_back(col.local(lo + (hi - lo) * x[k], s.a, s.b, (hi - lo) * w[k] * s.weight / (col.hu * col.hv)));
      }
      if (dense.empty()) continue;
      const std::vector<LocalPoint> kept = compressed(dense, simplex_basis(dense, degree), &LocalPoint::fraction);
      rule.insert(rule.end(), kept.begin(), kept.end());
    }
  return rule;
}

Column column_of(const CylinderShape& c, const FrameGrid& grid, int cu, int cv) {
  Column col;
  col.ia = c.axis;
  col.iu = (c.axis + 1) % 3;
  col.iv = (c.axis + 2) % 3;
  col.ha = grid.length[col.ia] / (grid.count[col.ia] - 1);
  col.hu = grid.length[col.iu] / (grid.count[col.iu] - 1);
  col.hv = grid.length[col.iv] / (grid.count[col.iv] - 1);
  const double ou = grid.origin[col.iu] - c.origin[col.iu], ov = grid.origin[col.iv] - c.origin[col.iv];
  // The grid spans the bounding box up to round-off: its outer lines are the tangents at +-r,
  // snapped onto them so that the circle's extreme points are not lost between two angles.
  const auto snap = [&c](double x) {
    return std::abs(std::abs(x) - c.radius) <= kSnapFraction * c.radius ? std::copysign(c.radius, x) : x;
  };
  col.r = {snap(ou + cu * col.hu), snap(ou + (cu + 1) * col.hu), snap(ov + cv * col.hv), snap(ov + (cv + 1) * col.hv)};
  return col;
}

/// Angles in [0, 2 pi] where the circle crosses the region's lines, sorted, with 0 and 2 pi.
std::vector<double> crossing_angles(const SectionRegion& g) {
  const SectionRectangle& r = g.r;
  const double radius = g.radius;
  std::vector<double> angles{0.0, 2.0 * std::numbers::pi};
  const auto add = [&angles](double t) {
    t = std::fmod(t, 2.0 * std::numbers::pi);
    if (t < 0.0) t += 2.0 * std::numbers::pi;
    angles.push_back(t);
  };
  for (double c : {r.a0, r.a1})
    if (std::abs(c) < radius) {
      const double t = std::acos(c / radius);
      add(t);
      add(-t);
    }
  for (double c : {r.b0, r.b1})
    if (std::abs(c) < radius) {
      const double t = std::asin(c / radius);
      add(t);
      add(std::numbers::pi - t);
    }
  if (g.side != 0)
    for (double b : diagonal_circle_heights(g, -radius, radius)) add(std::atan2(b, g.diagonal(b)));
  std::sort(angles.begin(), angles.end());
  return angles;
}

/// Points on the circle inside the region, weights the arc length.
std::vector<SectionPoint> region_arc_rule(const SectionRegion& g) {
  const std::vector<double> angles = crossing_angles(g);
  std::vector<SectionPoint> rule;
  for (std::size_t k = 0; k + 1 < angles.size(); ++k) {
    const double t0 = angles[k], t1 = angles[k + 1];
    if (!(t1 - t0 > kThinFraction)) continue;
    const double tm = 0.5 * (t0 + t1);
    if (!g.holds_circle_point(g.radius * std::cos(tm), g.radius * std::sin(tm))) continue;
    const Rule1d t = composite_gauss_on(t0, t1, kLongestSubArc);
    for (std::size_t q = 0; q < t.x.size(); ++q)
      rule.push_back({g.radius * std::cos(t.x[q]), g.radius * std::sin(t.x[q]), g.radius * t.w[q]});
  }
  return rule;
}

/// The tensor Gauss rule of a rectangle (n points per axis).
std::vector<SectionPoint> rectangle_rule(const SectionRectangle& r, int n) {
  const Rule1d ga = gauss_on(r.a0, r.a1, n), gb = gauss_on(r.b0, r.b1, n);
  std::vector<SectionPoint> rule;
  for (std::size_t j = 0; j < gb.x.size(); ++j)
    for (std::size_t i = 0; i < ga.x.size(); ++i) rule.push_back({ga.x[i], gb.x[j], ga.w[i] * gb.w[j]});
  return rule;
}

/// The rule of an end disk over one section cell: exact for the frames' fields on the face
/// (degree <= 3 in each coordinate on a Gauss-Legendre cell; linear on each half of a Kuhn one).
std::vector<SectionPoint> end_face_rule(const SectionRectangle& r, double radius, CellRule rule) {
  constexpr int kDegree = 3;
  const SectionCut cut = classify_section(r, radius);
  if (cut == SectionCut::Outside) return {};
  if (rule == CellRule::GaussLegendre)
    return cut == SectionCut::Inside ? rectangle_rule(r, 2) : region_rule({r, radius, 0}, kDegree);
  std::vector<SectionPoint> both;
  for (int side : {1, -1}) {
    const std::vector<SectionPoint> half = region_rule({r, radius, side}, kDegree);
    both.insert(both.end(), half.begin(), half.end());
  }
  return both;
}

/// Axial points (local coordinate, weight) of the lateral surface in one cell at a section point:
/// 2 Gauss points over the cell, or (Kuhn) over each of the three intervals between 0,
/// min(t_u, t_v), max(t_u, t_v) and 1.
std::vector<std::pair<double, double>> lateral_axial_points(CellRule rule, double tu, double tv) {
  std::vector<double> breaks{0.0, 1.0};
  if (rule == CellRule::KuhnSimplex) {
    breaks.push_back(std::clamp(std::min(tu, tv), 0.0, 1.0));
    breaks.push_back(std::clamp(std::max(tu, tv), 0.0, 1.0));
    std::sort(breaks.begin(), breaks.end());
  }
  std::vector<std::pair<double, double>> out;
  for (std::size_t k = 0; k + 1 < breaks.size(); ++k) {
    if (!(breaks[k + 1] > breaks[k])) continue;
    const Rule1d g = gauss_on(breaks[k], breaks[k + 1], 2);
    for (std::size_t q = 0; q < g.x.size(); ++q) out.emplace_back(g.x[q], g.w[q]);
  }
  return out;
}

}  // namespace

SectionCut classify_section(const SectionRectangle& r, double radius) {
  bool all_inside = true;
  for (double a : {r.a0, r.a1})
    for (double b : {r.b0, r.b1}) all_inside = all_inside && a * a + b * b <= radius * radius;
  if (all_inside) return SectionCut::Inside;
  // The overlap has an area when the rectangle's point nearest the centre is inside the circle.
  const double a = std::clamp(0.0, r.a0, r.a1), b = std::clamp(0.0, r.b0, r.b1);
  return a * a + b * b < radius * radius ? SectionCut::Cut : SectionCut::Outside;
}

std::vector<SectionPoint> disk_rectangle_rule(const SectionRectangle& r, double radius, int degree) {
  return region_rule({r, radius, 0}, degree);
}

std::vector<SectionPoint> arc_rule(const SectionRectangle& r, double radius) { return region_arc_rule({r, radius, 0}); }

bool grid_is_axis_aligned(const FrameGrid& grid) {
  for (int k = 0; k < 3; ++k)
    if ((grid.axis[k] - Vec3::Unit(k)).cwiseAbs().maxCoeff() > 1e-12) return false;
  return true;
}

CylinderCells::CylinderCells(const CylinderShape& c, const FrameGrid& grid, int per_cell, CellRule rule)
    : m_iu((c.axis + 1) % 3), m_iv((c.axis + 2) % 3), m_nu(grid.count[(c.axis + 1) % 3] - 1) {
  const int nv = grid.count[m_iv] - 1;
  const int degree = simplex_degree(per_cell);
  for (int cv = 0; cv < nv; ++cv)
    for (int cu = 0; cu < m_nu; ++cu) {
      const Column col = column_of(c, grid, cu, cv);
      m_status.push_back(classify_section(col.r, c.radius));
      m_rules.emplace_back();
      if (m_status.back() != SectionCut::Cut) continue;
      m_rules.back() = rule == CellRule::GaussLegendre ? gauss_cut_rule(col, c.radius, per_cell)
                                                       : kuhn_cut_rule(col, c.radius, degree);
    }
}

int CylinderCells::section_index(const std::array<int, 3>& cell) const { return cell[m_iu] + m_nu * cell[m_iv]; }

SectionCut CylinderCells::status(const std::array<int, 3>& cell) const { return m_status[section_index(cell)]; }

const std::vector<LocalPoint>& CylinderCells::cut_rule(const std::array<int, 3>& cell) const {
  return m_rules[section_index(cell)];
}

std::vector<SurfacePoint> cylinder_surface_points(const CylinderShape& c, const FrameGrid& grid, CellRule rule) {
  Vec3 e, u, v;
  cylinder_basis(c, e, u, v);
  std::vector<SurfacePoint> points;
  for (int cv = 0; cv + 1 < grid.count[(c.axis + 2) % 3]; ++cv)
    for (int cu = 0; cu + 1 < grid.count[(c.axis + 1) % 3]; ++cu) {
      const Column col = column_of(c, grid, cu, cv);
      const std::vector<int> sides = rule == CellRule::KuhnSimplex ? std::vector<int>{1, -1} : std::vector<int>{0};
      for (int side : sides)
        for (const SectionPoint& s : region_arc_rule({col.r, c.radius, side})) {
          const Vec3 normal = (s.a * u + s.b * v) / c.radius;
          const auto axial = lateral_axial_points(rule, (s.a - col.r.a0) / col.hu, (s.b - col.r.b0) / col.hv);
          for (int ca = 0; ca + 1 < grid.count[col.ia]; ++ca) {
            const double t0 = grid.origin[col.ia] - c.origin[col.ia] + ca * col.ha;
            for (const auto& [ta, wa] : axial)
              points.push_back({c.origin + (t0 + ta * col.ha) * e + s.a * u + s.b * v, wa * col.ha * s.weight * normal});
          }
        }
      for (const SectionPoint& s : end_face_rule(col.r, c.radius, rule)) {
        points.push_back({c.origin + s.a * u + s.b * v, -s.weight * e});
        points.push_back({c.origin + c.length * e + s.a * u + s.b * v, s.weight * e});
      }
    }
  return points;
}

int max_cut_cell_points(int per_cell, CellRule rule) {
  if (rule == CellRule::GaussLegendre) {
    // per_cell along the axis times one section point per moment (Caratheodory).
    const int degree = section_degree(per_cell);
    return per_cell * ((degree + 1) * (degree + 1) - (degree == 2 ? 1 : 0));
  }
  const int degree = simplex_degree(per_cell);  // six tetrahedra, one point per moment each
  return 6 * (degree + 1) * (degree + 2) * (degree + 3) / 6;
}

}  // namespace fascia
