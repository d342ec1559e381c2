#include "fascia/mesh/triangle_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace fascia {

namespace {

std::string triangle_name(std::size_t t) { return "triangle " + std::to_string(t); }

/// Closest point of the triangle (a, b, c) to p (Ericson, Real-Time Collision Detection, 5.1.5).
Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + (d1 / (d1 - d3)) * ab;
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0) return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double denom = 1.0 / (va + vb + vc);
  return a + (vb * denom) * ab + (vc * denom) * ac;
}

double squared_distance_to_triangle(const TriangleMesh& mesh, int t, const Vec3& p) {
  const std::array<int, 3>& tri = mesh.triangles[t];
  return (closest_point_on_triangle(p, mesh.nodes[tri[0]], mesh.nodes[tri[1]], mesh.nodes[tri[2]]) - p).squaredNorm();
}

/// Signed solid angle of the triangle seen from p (Van Oosterom and Strackee 1983).
double solid_angle(const Vec3& p, const Vec3& A, const Vec3& B, const Vec3& C) {
  const Vec3 a = A - p, b = B - p, c = C - p;
  const double la = a.norm(), lb = b.norm(), lc = c.norm();
  const double num = a.dot(b.cross(c));
  const double den = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
  return 2.0 * std::atan2(num, den);
}

double longest_edge_squared(const Vec3& a, const Vec3& b, const Vec3& c) {
  return std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
}

/// Undirected edge key.
std::uint64_t edge_key(int i, int j) {
  const auto lo = static_cast<std::uint64_t>(std::min(i, j)), hi = static_cast<std::uint64_t>(std::max(i, j));
  return (lo << 32) | hi;
}

/// For every undirected edge: the triangles using it, with +1 when the triangle runs min -> max.
std::unordered_map<std::uint64_t, std::vector<std::pair<int, int>>> edge_uses(const TriangleMesh& mesh) {
  std::unordered_map<std::uint64_t, std::vector<std::pair<int, int>>> uses;
  uses.reserve(mesh.triangles.size() * 3 / 2 + 1);
  for (int t = 0; t < mesh.triangle_count(); ++t)
    for (int e = 0; e < 3; ++e) {
      const int i = mesh.triangles[t][e], j = mesh.triangles[t][(e + 1) % 3];
      uses[edge_key(i, j)].emplace_back(t, i < j ? 1 : -1);
    }
  return uses;
}

}  // namespace

void validate_triangle_mesh(const TriangleMesh& mesh) {
  if (mesh.triangles.empty()) throw std::invalid_argument("the surface has no triangle");
  for (std::size_t n = 0; n < mesh.nodes.size(); ++n)
    if (!mesh.nodes[n].allFinite()) throw std::invalid_argument("node " + std::to_string(n) + " is not finite");
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const std::array<int, 3>& tri = mesh.triangles[t];
    for (int a = 0; a < 3; ++a)
      if (tri[a] < 0 || tri[a] >= mesh.node_count())
        throw std::invalid_argument(triangle_name(t) + " references node " + std::to_string(tri[a]) + " of " +
                                    std::to_string(mesh.node_count()));
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[2] == tri[0])
      throw std::invalid_argument(triangle_name(t) + " repeats a node (" + std::to_string(tri[0]) + " " +
                                  std::to_string(tri[1]) + " " + std::to_string(tri[2]) + ")");
    const Vec3 &a = mesh.nodes[tri[0]], &b = mesh.nodes[tri[1]], &c = mesh.nodes[tri[2]];
    if ((b - a).cross(c - a).norm() <= 1e-12 * longest_edge_squared(a, b, c))
      throw std::invalid_argument(triangle_name(t) + " is degenerate (its corners are collinear)");
  }
}

void drop_unused_nodes(TriangleMesh& mesh) {
  std::vector<int> index(mesh.nodes.size(), -1);
  for (const std::array<int, 3>& tri : mesh.triangles)
    for (int n : tri) index.at(n) = 0;
  std::vector<Vec3> kept;
  for (std::size_t n = 0; n < mesh.nodes.size(); ++n)
    if (index[n] == 0) {
      index[n] = static_cast<int>(kept.size());
      kept.push_back(mesh.nodes[n]);
    }
  for (std::array<int, 3>& tri : mesh.triangles)
    for (int& n : tri) n = index[n];
  mesh.nodes = std::move(kept);
}

int merge_duplicate_nodes(TriangleMesh& mesh, double tolerance) {
  if (!(tolerance >= 0.0) || !std::isfinite(tolerance)) throw std::invalid_argument("merge tolerance must be >= 0");
  for (std::size_t n = 0; n < mesh.nodes.size(); ++n)
    if (!mesh.nodes[n].allFinite()) throw std::invalid_argument("node " + std::to_string(n) + " is not finite");
  std::vector<int> target(mesh.nodes.size());
  int merged = 0;
  if (tolerance == 0.0) {
    std::map<std::array<double, 3>, int> first;
    for (std::size_t n = 0; n < mesh.nodes.size(); ++n) {
      const Vec3& x = mesh.nodes[n];
      const auto [it, inserted] = first.emplace(std::array<double, 3>{x.x(), x.y(), x.z()}, static_cast<int>(n));
      target[n] = it->second;
      merged += inserted ? 0 : 1;
    }
  } else {
    // Representatives hashed by the cell of size `tolerance` that holds them.
    struct Hash {
      std::size_t operator()(const std::array<long long, 3>& k) const {
        return static_cast<std::size_t>(k[0] * 73856093LL ^ k[1] * 19349663LL ^ k[2] * 83492791LL);
      }
    };
    std::unordered_map<std::array<long long, 3>, std::vector<int>, Hash> cells;
    const double tol2 = tolerance * tolerance;
    for (std::size_t n = 0; n < mesh.nodes.size(); ++n) {
      const Vec3& x = mesh.nodes[n];
      std::array<long long, 3> c{};
      for (int a = 0; a < 3; ++a) c[a] = static_cast<long long>(std::clamp(std::floor(x[a] / tolerance), -1e18, 1e18));
      int best = -1;
      for (long long i = -1; i <= 1; ++i)
        for (long long j = -1; j <= 1; ++j)
          for (long long k = -1; k <= 1; ++k) {
            const auto it = cells.find({c[0] + i, c[1] + j, c[2] + k});
            if (it == cells.end()) continue;
            for (int r : it->second)
              if ((mesh.nodes[r] - x).squaredNorm() <= tol2 && (best < 0 || r < best)) best = r;
          }
      if (best >= 0) {
        target[n] = best;
        ++merged;
      } else {
        target[n] = static_cast<int>(n);
        cells[c].push_back(static_cast<int>(n));
      }
    }
  }
  std::vector<std::array<int, 3>> kept;
  kept.reserve(mesh.triangles.size());
  for (std::array<int, 3> tri : mesh.triangles) {
    for (int& n : tri) n = target.at(n);
    if (tri[0] != tri[1] && tri[1] != tri[2] && tri[2] != tri[0]) kept.push_back(tri);
  }
  mesh.triangles = std::move(kept);
  drop_unused_nodes(mesh);
  return merged;
}

double surface_area(const TriangleMesh& mesh) {
  double area = 0.0;
  for (const std::array<int, 3>& t : mesh.triangles)
    area += 0.5 * (mesh.nodes[t[1]] - mesh.nodes[t[0]]).cross(mesh.nodes[t[2]] - mesh.nodes[t[0]]).norm();
  return area;
}

double enclosed_volume(const TriangleMesh& mesh) {
  double six_v = 0.0;
  for (const std::array<int, 3>& t : mesh.triangles)
    six_v += mesh.nodes[t[0]].dot(mesh.nodes[t[1]].cross(mesh.nodes[t[2]]));
  return six_v / 6.0;
}

bool is_closed(const TriangleMesh& mesh) {
  if (mesh.triangles.empty()) return false;
  for (const auto& [key, uses] : edge_uses(mesh))
    if (uses.size() != 2 || uses[0].second == uses[1].second) return false;
  return true;
}

void orient_outward(TriangleMesh& mesh) {
  const auto uses = edge_uses(mesh);
  for (const auto& [key, u] : uses)
    if (u.size() != 2)
      throw std::invalid_argument("cannot orient an open or non-manifold surface: the edge between nodes " +
                                  std::to_string(key >> 32) + " and " + std::to_string(key & 0xffffffffu) +
                                  " belongs to " + std::to_string(u.size()) + " triangle(s), not 2");
  const int n = mesh.triangle_count();
  std::vector<int> component(n, -1), flip(n, 0);
  std::vector<std::vector<int>> members;
  for (int seed = 0; seed < n; ++seed) {
    if (component[seed] >= 0) continue;
    const int id = static_cast<int>(members.size());
    members.emplace_back();
    component[seed] = id;
    std::vector<int> stack = {seed};
    while (!stack.empty()) {
      const int t = stack.back();
      stack.pop_back();
      members[id].push_back(t);
      for (int e = 0; e < 3; ++e) {
        const auto& u = uses.at(edge_key(mesh.triangles[t][e], mesh.triangles[t][(e + 1) % 3]));
        const auto& self = u[0].first == t ? u[0] : u[1];
        const auto& other = u[0].first == t ? u[1] : u[0];
        const int self_dir = self.second * (flip[t] ? -1 : 1);
        const int other_flip = other.second == self_dir ? 1 : 0;  // neighbours must run the edge oppositely
        if (component[other.first] < 0) {
          component[other.first] = id;
          flip[other.first] = other_flip;
          stack.push_back(other.first);
        } else if (flip[other.first] != other_flip) {
          throw std::invalid_argument("cannot orient a non-orientable surface (" + triangle_name(t) + ")");
        }
      }
    }
  }
  for (int t = 0; t < n; ++t)
    if (flip[t]) std::swap(mesh.triangles[t][1], mesh.triangles[t][2]);
  // Each component outward, then the shells nested an odd number of times inward (cavities).
  std::vector<TriangleMesh> parts(members.size());
  for (std::size_t c = 0; c < members.size(); ++c) {
    parts[c].nodes = mesh.nodes;
    for (int t : members[c]) parts[c].triangles.push_back(mesh.triangles[t]);
    if (enclosed_volume(parts[c]) < 0.0)
      for (std::array<int, 3>& tri : parts[c].triangles) std::swap(tri[1], tri[2]);
  }
  std::vector<int> depth(members.size(), 0);
  for (std::size_t c = 0; c < members.size(); ++c) {
    const std::array<int, 3>& tri = parts[c].triangles.front();
    const Vec3 probe = (mesh.nodes[tri[0]] + mesh.nodes[tri[1]] + mesh.nodes[tri[2]]) / 3.0;
    for (std::size_t d = 0; d < members.size(); ++d)
      if (d != c && std::abs(winding_number(parts[d], probe)) >= 0.5) ++depth[c];
  }
  for (std::size_t c = 0; c < members.size(); ++c)
    for (std::size_t k = 0; k < members[c].size(); ++k) {
      std::array<int, 3> tri = parts[c].triangles[k];
      if (depth[c] % 2) std::swap(tri[1], tri[2]);
      mesh.triangles[members[c][k]] = tri;
    }
}

BoundingBox bounding_box(const TriangleMesh& mesh) {
  BoundingBox box;
  if (mesh.nodes.empty()) return box;
  box.min = box.max = mesh.nodes.front();
  for (const Vec3& x : mesh.nodes) {
    box.min = box.min.cwiseMin(x);
    box.max = box.max.cwiseMax(x);
  }
  return box;
}

double distance_to_surface(const TriangleMesh& mesh, const Vec3& p) {
  double best = std::numeric_limits<double>::infinity();
  for (int t = 0; t < mesh.triangle_count(); ++t) best = std::min(best, squared_distance_to_triangle(mesh, t, p));
  return std::sqrt(best);
}

double winding_number(const TriangleMesh& mesh, const Vec3& p) {
  double omega = 0.0;
  for (const std::array<int, 3>& t : mesh.triangles)
    omega += solid_angle(p, mesh.nodes[t[0]], mesh.nodes[t[1]], mesh.nodes[t[2]]);
  return omega / (4.0 * std::numbers::pi);
}

// ---------------------------------------------------------------------------------------------
// SurfaceQuery

SurfaceQuery::SurfaceQuery(TriangleMesh mesh) : m_mesh(std::move(mesh)) {
  validate_triangle_mesh(m_mesh);
  m_closed = is_closed(m_mesh);
  m_box = bounding_box(m_mesh);
  const double diag = m_box.size().norm();
  m_surface_tol = 1e-12 * diag;
  // Pad the grid so that flat surfaces have cells of non-zero size and box points are inside.
  const Vec3 pad = Vec3::Constant(1e-6 * diag);
  m_origin = m_box.min - pad;
  const Vec3 size = m_box.size() + 2.0 * pad;
  const double h = std::cbrt(size.prod() / m_mesh.triangle_count());
  for (int a = 0; a < 3; ++a) {
    m_cells[a] = std::clamp(static_cast<int>(std::ceil(size[a] / h)), 1, 128);
    m_cell_size[a] = size[a] / m_cells[a];
  }
  m_buckets.assign(static_cast<std::size_t>(m_cells[0]) * m_cells[1] * m_cells[2], {});
  for (int t = 0; t < m_mesh.triangle_count(); ++t) {
    const std::array<int, 3>& tri = m_mesh.triangles[t];
    Vec3 lo = m_mesh.nodes[tri[0]], hi = lo;
    for (int a = 1; a < 3; ++a) {
      lo = lo.cwiseMin(m_mesh.nodes[tri[a]]);
      hi = hi.cwiseMax(m_mesh.nodes[tri[a]]);
    }
    std::array<int, 3> c0 = cell_of(lo), c1 = cell_of(hi);
    for (int a = 0; a < 3; ++a) {
      c0[a] = std::clamp(c0[a], 0, m_cells[a] - 1);
      c1[a] = std::clamp(c1[a], 0, m_cells[a] - 1);
    }
    for (int k = c0[2]; k <= c1[2]; ++k)
      for (int j = c0[1]; j <= c1[1]; ++j)
        for (int i = c0[0]; i <= c1[0]; ++i)
          m_buckets[(static_cast<std::size_t>(k) * m_cells[1] + j) * m_cells[0] + i].push_back(t);
  }
}

std::array<int, 3> SurfaceQuery::cell_of(const Vec3& p) const {
  std::array<int, 3> c{};
  for (int a = 0; a < 3; ++a) {
    const double f = std::floor((p[a] - m_origin[a]) / m_cell_size[a]);
    c[a] = static_cast<int>(std::clamp(f, -1e9, 1e9));
  }
  return c;
}

double SurfaceQuery::distance(const Vec3& p) const { return distance_within(p, std::numeric_limits<double>::infinity()); }

double SurfaceQuery::distance_within(const Vec3& p, double limit) const {
  const std::array<int, 3> c = cell_of(p);
  // Rings of cells at Chebyshev index distance r around p's cell; rings below r0 miss the grid.
  int r0 = 0;
  for (int a = 0; a < 3; ++a) r0 = std::max({r0, -c[a], c[a] - (m_cells[a] - 1)});
  const double h = m_cell_size.minCoeff();
  double best = std::numeric_limits<double>::infinity();
  for (int r = r0;; ++r) {
    const auto visit = [&](int i, int j, int k) {
      for (int t : bucket(i, j, k)) best = std::min(best, squared_distance_to_triangle(m_mesh, t, p));
    };
    const int i0 = std::max(c[0] - r, 0), i1 = std::min(c[0] + r, m_cells[0] - 1);
    const int j0 = std::max(c[1] - r, 0), j1 = std::min(c[1] + r, m_cells[1] - 1);
    const int k0 = std::max(c[2] - r, 0), k1 = std::min(c[2] + r, m_cells[2] - 1);
    for (int i = i0; i <= i1; ++i)
      for (int j = j0; j <= j1; ++j) {
        if (std::abs(i - c[0]) == r || std::abs(j - c[1]) == r) {
          for (int k = k0; k <= k1; ++k) visit(i, j, k);
        } else {
          if (c[2] - r >= 0 && c[2] - r < m_cells[2]) visit(i, j, c[2] - r);
          if (r > 0 && c[2] + r >= 0 && c[2] + r < m_cells[2]) visit(i, j, c[2] + r);
        }
      }
    // Every cell of a later ring is at least r * h away from p.
    const bool covered = c[0] - r <= 0 && c[1] - r <= 0 && c[2] - r <= 0 && c[0] + r >= m_cells[0] - 1 &&
                         c[1] + r >= m_cells[1] - 1 && c[2] + r >= m_cells[2] - 1;
    if (covered || best <= (r * h) * (r * h) || r * h > limit) break;
  }
  return std::sqrt(best);
}

bool SurfaceQuery::ray_crossings(const Vec3& p, int axis, int& crossings, bool& on_surface) const {
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  std::array<int, 3> c = cell_of(p);
  for (int a = 0; a < 3; ++a) c[a] = std::clamp(c[a], 0, m_cells[a] - 1);
  std::vector<int> candidates;
  std::array<int, 3> cell = c;
  for (cell[axis] = c[axis]; cell[axis] < m_cells[axis]; ++cell[axis]) {
    const std::vector<int>& b = bucket(cell[0], cell[1], cell[2]);
    candidates.insert(candidates.end(), b.begin(), b.end());
  }
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  crossings = 0;
  on_surface = false;
  const auto orient = [&](const Vec3& a, const Vec3& b) {
    return (a[u] - p[u]) * (b[v] - p[v]) - (a[v] - p[v]) * (b[u] - p[u]);
  };
  for (int t : candidates) {
    const std::array<int, 3>& tri = m_mesh.triangles[t];
    const Vec3 &A = m_mesh.nodes[tri[0]], &B = m_mesh.nodes[tri[1]], &C = m_mesh.nodes[tri[2]];
    const double area = (B[u] - A[u]) * (C[v] - A[v]) - (B[v] - A[v]) * (C[u] - A[u]);
    if (std::abs(area) <= 1e-12 * longest_edge_squared(A, B, C)) continue;  // parallel to the ray
    const double s = area > 0.0 ? 1.0 : -1.0;
    const double w0 = orient(B, C), w1 = orient(C, A), w2 = orient(A, B);
    const double m = std::min({s * w0, s * w1, s * w2});
    const double eps = 1e-10 * std::abs(area);
    if (m < -eps) continue;  // the ray misses the triangle
    const double hit = (w0 * A[axis] + w1 * B[axis] + w2 * C[axis]) / (w0 + w1 + w2);
    if (std::abs(hit - p[axis]) <= m_surface_tol) {
      on_surface = true;
      return true;
    }
    if (hit < p[axis]) continue;  // behind the start of the ray
    if (m <= eps) return false;   // through an edge or a vertex: ambiguous
    crossings += area > 0.0 ? 1 : -1;
  }
  return true;
}

bool SurfaceQuery::is_inside(const Vec3& p) const {
  if (!m_closed)
    throw std::logic_error(
        "is_inside needs a closed, consistently oriented surface (every edge shared by two triangles running it "
        "oppositely): merge_duplicate_nodes and orient_outward repair triangle soups");
  const Vec3 tol = Vec3::Constant(m_surface_tol);
  if ((p.array() < (m_box.min - tol).array()).any() || (p.array() > (m_box.max + tol).array()).any()) return false;
  for (int axis = 0; axis < 3; ++axis) {
    int crossings = 0;
    bool on_surface = false;
    if (ray_crossings(p, axis, crossings, on_surface)) return on_surface || crossings != 0;
  }
  return std::abs(winding_number(m_mesh, p)) >= 0.5;
}

}  // namespace fascia
