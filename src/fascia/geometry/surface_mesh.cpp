#include "fascia/geometry/surface_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "fascia/shape/grid_cell.hpp"

namespace fascia {
namespace {

/// VTK cell types.
constexpr int kVtkLine = 3;
constexpr int kVtkTriangle = 5;
constexpr int kVtkQuad = 9;
/// Fewest segments of a cylinder's circumference, so that coarse grids still give a round skin.
constexpr int kMinCircleSegments = 12;

/// The grid axis most aligned with world direction `direction`.
int aligned_axis(const FrameGrid& grid, const Vec3& direction) {
  int best = 0;
  for (int a = 1; a < 3; ++a) {
    if (std::abs(grid.axis[a].dot(direction)) > std::abs(grid.axis[best].dot(direction))) best = a;
  }
  return best;
}

/// Subdivisions along a world direction: (count - 1) * refine of the most aligned grid axis,
/// at least 1.
int subdivisions(const FrameGrid& grid, const Vec3& direction, int refine) {
  return std::max(1, (grid.count[aligned_axis(grid, direction)] - 1) * refine);
}

/// Appends an (n0 + 1) x (n1 + 1) lattice of points corner + i/n0 * edge0 + j/n1 * edge1 and its
/// quads, ordered so that their normal is edge0 x edge1.
void add_quad_patch(SurfaceMesh& mesh, const Vec3& corner, const Vec3& edge0, const Vec3& edge1, int n0, int n1) {
  const int base = static_cast<int>(mesh.points.size());
  for (int j = 0; j <= n1; ++j) {
    for (int i = 0; i <= n0; ++i) {
      mesh.points.push_back(corner + (static_cast<double>(i) / n0) * edge0 + (static_cast<double>(j) / n1) * edge1);
    }
  }
  const auto id = [&](int i, int j) { return base + i + (n0 + 1) * j; };
  for (int j = 0; j < n1; ++j) {
    for (int i = 0; i < n0; ++i) mesh.cells.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  }
}

SurfaceMesh box_mesh(const BoxShape& box, const FrameGrid& grid, int refine) {
  SurfaceMesh mesh;
  mesh.vtk_cell_type = kVtkQuad;
  const Vec3 extent = box.max - box.min;
  for (int a = 0; a < 3; ++a) {
    const int b = (a + 1) % 3, c = (a + 2) % 3;  // e_b x e_c = e_a
    const Vec3 edge_b = extent[b] * Vec3::Unit(b), edge_c = extent[c] * Vec3::Unit(c);
    const int nb = subdivisions(grid, Vec3::Unit(b), refine), nc = subdivisions(grid, Vec3::Unit(c), refine);
    // Face at max along a: normal +e_a. Face at min: swap the edges for the normal -e_a.
    add_quad_patch(mesh, box.min + extent[a] * Vec3::Unit(a), edge_b, edge_c, nb, nc);
    add_quad_patch(mesh, box.min, edge_c, edge_b, nc, nb);
  }
  return mesh;
}

/// Point of a cylinder at axial position t, radius r and angle index j of n.
Vec3 cylinder_point(const CylinderShape& c, const Vec3& e, const Vec3& u, const Vec3& v, double t, double r,
                    int j, int n) {
  const double theta = 2.0 * std::numbers::pi * j / n;
  return c.origin + t * e + r * (std::cos(theta) * u + std::sin(theta) * v);
}

/// A triangulated disc of `rings` rings of n points at axial position t; `outward_positive` says
/// whether its normal is +e (far end) or -e (near end).
void add_cap(SurfaceMesh& mesh, const CylinderShape& c, const Vec3& e, const Vec3& u, const Vec3& v, double t,
             int n, int rings, bool outward_positive) {
  const int centre = static_cast<int>(mesh.points.size());
  mesh.points.push_back(c.origin + t * e);
  for (int r = 1; r <= rings; ++r) {
    for (int j = 0; j < n; ++j) mesh.points.push_back(cylinder_point(c, e, u, v, t, c.radius * r / rings, j, n));
  }
  const auto id = [&](int r, int j) { return r == 0 ? centre : centre + 1 + (r - 1) * n + (j % n); };
  const auto add = [&](int a, int b, int d) {
    if (outward_positive) mesh.cells.push_back({a, b, d});
    else mesh.cells.push_back({a, d, b});
  };
  for (int j = 0; j < n; ++j) add(centre, id(1, j), id(1, j + 1));
  for (int r = 1; r < rings; ++r) {
    for (int j = 0; j < n; ++j) {
      add(id(r, j), id(r + 1, j), id(r + 1, j + 1));
      add(id(r, j), id(r + 1, j + 1), id(r, j + 1));
    }
  }
}

SurfaceMesh cylinder_mesh(const CylinderShape& c, const FrameGrid& grid, int refine) {
  SurfaceMesh mesh;
  mesh.vtk_cell_type = kVtkTriangle;
  Vec3 e, u, v;
  cylinder_basis(c, e, u, v);
  const int axial = subdivisions(grid, e, refine);
  // Across the axis, follow the finer of the two radial grid spacings.
  const int along = aligned_axis(grid, e);
  double across = c.radius;
  for (int a = 0; a < 3; ++a) {
    if (a != along && grid.count[a] > 1) across = std::min(across, grid.spacing(a));
  }
  const double step = across / refine;
  const int n = std::max(kMinCircleSegments, static_cast<int>(std::ceil(2.0 * std::numbers::pi * c.radius / step)));
  const int rings = std::max(1, static_cast<int>(std::ceil(c.radius / step)));

  // Lateral surface: (axial + 1) rings of n points, two triangles per quad, normals outward.
  const int base = 0;
  for (int i = 0; i <= axial; ++i) {
    const double t = c.length * i / axial;
    for (int j = 0; j < n; ++j) mesh.points.push_back(cylinder_point(c, e, u, v, t, c.radius, j, n));
  }
  const auto id = [&](int i, int j) { return base + i * n + (j % n); };
  for (int i = 0; i < axial; ++i) {
    for (int j = 0; j < n; ++j) {
      mesh.cells.push_back({id(i, j), id(i, j + 1), id(i + 1, j + 1)});
      mesh.cells.push_back({id(i, j), id(i + 1, j + 1), id(i + 1, j)});
    }
  }
  add_cap(mesh, c, e, u, v, 0.0, n, rings, false);
  add_cap(mesh, c, e, u, v, c.length, n, rings, true);
  return mesh;
}

SurfaceMesh sheet_mesh(const SheetShape& s, const FrameGrid& grid, int refine) {
  SurfaceMesh mesh;
  mesh.vtk_cell_type = kVtkQuad;
  const int normal = sheet_normal_axis(s);
  const int a0 = normal == 0 ? 1 : 0;
  const int a1 = normal == 2 ? 1 : 2;
  const Vec3 lo = s.min.cwiseMin(s.max), hi = s.min.cwiseMax(s.max);
  Vec3 corner = lo;
  corner[normal] = 0.5 * (lo[normal] + hi[normal]);
  add_quad_patch(mesh, corner, (hi[a0] - lo[a0]) * Vec3::Unit(a0), (hi[a1] - lo[a1]) * Vec3::Unit(a1),
                 subdivisions(grid, Vec3::Unit(a0), refine), subdivisions(grid, Vec3::Unit(a1), refine));
  return mesh;
}

SurfaceMesh rod_mesh(const RodShape& r, const FrameGrid& grid, int refine) {
  SurfaceMesh mesh;
  mesh.vtk_cell_type = kVtkLine;
  const int n = subdivisions(grid, (r.to - r.from).normalized(), refine);
  for (int i = 0; i <= n; ++i) mesh.points.push_back(r.from + (static_cast<double>(i) / n) * (r.to - r.from));
  for (int i = 0; i < n; ++i) mesh.cells.push_back({i, i + 1});
  return mesh;
}

}  // namespace

SurfaceMesh surface_mesh(const Primitive& shape, const FrameGrid& grid, int refine) {
  validate_primitive(shape);
  validate_grid(grid);
  if (refine < 1) throw std::invalid_argument("surface_mesh: refine must be >= 1");
  if (const auto* box = std::get_if<BoxShape>(&shape)) return box_mesh(*box, grid, refine);
  if (const auto* cylinder = std::get_if<CylinderShape>(&shape)) return cylinder_mesh(*cylinder, grid, refine);
  if (const auto* sheet = std::get_if<SheetShape>(&shape)) return sheet_mesh(*sheet, grid, refine);
  return rod_mesh(std::get<RodShape>(shape), grid, refine);
}

}  // namespace fascia
