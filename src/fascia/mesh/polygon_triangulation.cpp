#include "fascia/mesh/polygon_triangulation.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace fascia {

namespace {

/// A corner projected onto the polygon's plane.
struct Point2 {
  double u = 0.0, v = 0.0;
};

/// Twice the signed area of (a, b, c): > 0 when they turn counter-clockwise.
double turn(const Point2& a, const Point2& b, const Point2& c) {
  return (b.u - a.u) * (c.v - a.v) - (b.v - a.v) * (c.u - a.u);
}

/// The Newell normal (its length is twice the area of a planar polygon).
Vec3 newell_normal(std::span<const int> corners, const std::vector<Vec3>& nodes) {
  Vec3 n = Vec3::Zero();
  for (std::size_t i = 0; i < corners.size(); ++i) n += nodes[corners[i]].cross(nodes[corners[(i + 1) % corners.size()]]);
  return n;
}

/// The corners projected onto the coordinate plane most nearly parallel to the polygon,
/// oriented so that the polygon turns counter-clockwise there.
std::vector<Point2> project(std::span<const int> corners, const std::vector<Vec3>& nodes, const Vec3& normal) {
  int axis = 0;
  normal.cwiseAbs().maxCoeff(&axis);
  const int a = (axis + 1) % 3, b = (axis + 2) % 3;
  const double flip = normal[axis] < 0.0 ? -1.0 : 1.0;
  std::vector<Point2> points;
  points.reserve(corners.size());
  for (int c : corners) points.push_back({nodes[c][a], flip * nodes[c][b]});
  return points;
}

/// True if p lies inside triangle (a, b, c) (counter-clockwise), on its edges, or within the
/// round-off margin `eps` (in units of turn) of them.
bool in_triangle(const Point2& p, const Point2& a, const Point2& b, const Point2& c, double eps) {
  return turn(a, b, p) >= -eps && turn(b, c, p) >= -eps && turn(c, a, p) >= -eps;
}

/// The round-off margin of turn() for these points: 1e-12 of the squared size of their box (a
/// corner that lies on an ear's edge in exact arithmetic must block the ear whatever the
/// rounding, or the ear covers a notch).
double turn_margin(const std::vector<Point2>& p) {
  double u0 = p[0].u, u1 = p[0].u, v0 = p[0].v, v1 = p[0].v;
  for (const Point2& q : p) {
    u0 = std::min(u0, q.u), u1 = std::max(u1, q.u);
    v0 = std::min(v0, q.v), v1 = std::max(v1, q.v);
  }
  return 1e-12 * ((u1 - u0) * (u1 - u0) + (v1 - v0) * (v1 - v0));
}

bool same_point(const Point2& p, const Point2& q) { return p.u == q.u && p.v == q.v; }

bool is_convex(const std::vector<Point2>& p) {
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i)
    if (turn(p[(i + n - 1) % n], p[i], p[(i + 1) % n]) < 0.0) return false;
  return true;
}

void fan(std::span<const int> corners, std::size_t first, std::vector<std::array<int, 3>>& out) {
  const std::size_t n = corners.size();
  for (std::size_t k = 1; k + 1 < n; ++k)
    out.push_back({corners[first], corners[(first + k) % n], corners[(first + k + 1) % n]});
}

/// Ear clipping: `left` are positions into `corners` / `p` still to be cut off.
void clip_ears(std::span<const int> corners, const std::vector<Point2>& p, std::vector<std::array<int, 3>>& out) {
  std::vector<std::size_t> left(corners.size());
  for (std::size_t i = 0; i < left.size(); ++i) left[i] = i;
  std::vector<std::size_t> reflex;
  const double eps = turn_margin(p);
  while (left.size() > 3) {
    const std::size_t m = left.size();
    const auto at = [&](std::size_t i) -> const Point2& { return p[left[i % m]]; };
    reflex.clear();
    for (std::size_t i = 0; i < m; ++i)
      if (turn(at(i + m - 1), at(i), at(i + 1)) <= eps) reflex.push_back(i);  // or nearly straight
    bool cut = false;
    for (std::size_t j = 1; j <= m && !cut; ++j) {  // from the second corner: a convex polygon gives the fan of corner 0
      const std::size_t i = j % m;
      const Point2 &a = at(i + m - 1), &b = at(i), &c = at(i + 1);
      if (turn(a, b, c) <= eps) continue;
      bool empty = true;
      for (std::size_t r : reflex) {
        const Point2& q = at(r);
        if (r == (i + m - 1) % m || r == (i + 1) % m || same_point(q, a) || same_point(q, b) || same_point(q, c)) continue;
        if (in_triangle(q, a, b, c, eps)) {
          empty = false;
          break;
        }
      }
      if (!empty) continue;
      out.push_back({corners[left[(i + m - 1) % m]], corners[left[i]], corners[left[(i + 1) % m]]});
      left.erase(left.begin() + static_cast<std::ptrdiff_t>(i));
      cut = true;
    }
    if (!cut) {  // crosses itself: no ear left
      std::vector<int> rest;
      for (std::size_t i : left) rest.push_back(corners[i]);
      fan(rest, 0, out);
      return;
    }
  }
  out.push_back({corners[left[0]], corners[left[1]], corners[left[2]]});
}

}  // namespace

void triangulate_polygon(std::span<const int> corners, const std::vector<Vec3>& nodes,
                         std::vector<std::array<int, 3>>& out) {
  const std::size_t n = corners.size();
  if (n < 3) throw std::invalid_argument("a polygon needs at least 3 corners, this one has " + std::to_string(n));
  if (n == 3) {
    out.push_back({corners[0], corners[1], corners[2]});
    return;
  }
  const Vec3 normal = newell_normal(corners, nodes);
  if (!(normal.squaredNorm() > 0.0) || !normal.allFinite()) {  // collinear corners: degenerate anyway
    fan(corners, 0, out);
    return;
  }
  const std::vector<Point2> points = project(corners, nodes, normal);
  if (n <= static_cast<std::size_t>(kMaxEarClippingCorners)) {
    clip_ears(corners, points, out);
    return;
  }
  if (!is_convex(points))
    throw std::invalid_argument("a concave polygon of " + std::to_string(n) + " corners (Fascia splits concave polygons of up to " +
                                std::to_string(kMaxEarClippingCorners) + "): triangulate it when exporting the mesh");
  fan(corners, 0, out);
}

}  // namespace fascia
