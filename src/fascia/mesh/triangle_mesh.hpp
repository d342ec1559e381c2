#pragma once
/// @file
/// A triangle surface (an organ's skin, a closed region) and the geometric queries on it:
/// validation, clean-up (unused and duplicate nodes), area, enclosed volume, closedness and
/// orientation, and the two queries of tissue sampling: "is this point inside the closed
/// surface?" and "how far is it from the surface?".
///
/// Orientation convention: a triangle (a, b, c) has the normal (b - a) x (c - a); a closed
/// surface is oriented outward when its triangles run counter-clockwise seen from outside, and
/// then enclosed_volume() > 0.

#include <array>
#include <vector>

#include "fascia/math/types.hpp"

namespace fascia {

struct TriangleMesh {
  std::vector<Vec3> nodes;                    ///< positions (m once read by a reader)
  std::vector<std::array<int, 3>> triangles;  ///< node indices, counter-clockwise seen from outside

  int node_count() const { return static_cast<int>(nodes.size()); }
  int triangle_count() const { return static_cast<int>(triangles.size()); }
};

/// Axis-aligned bounding box.
struct BoundingBox {
  Vec3 min = Vec3::Zero();
  Vec3 max = Vec3::Zero();
  Vec3 size() const { return max - min; }
};

/// Throws std::invalid_argument, naming the triangle, if the mesh has no triangle, a node is
/// not finite, a triangle references a missing node or repeats one, or a triangle is degenerate:
/// |(b - a) x (c - a)| <= 1e-12 * (longest edge)^2 (collinear corners, i.e. zero area).
void validate_triangle_mesh(const TriangleMesh& mesh);

/// Drops nodes no triangle uses and renumbers the rest (keeping their order).
void drop_unused_nodes(TriangleMesh& mesh);

/// Merges nodes closer than `tolerance` (m; 0 merges bit-identical positions only): each node
/// is replaced by the first earlier node within `tolerance`, if any. Triangles that lose a corner
/// this way (two corners merged) are removed; unused nodes are dropped. Returns the number of
/// nodes merged into earlier ones. STL files store every triangle's corners separately: this
/// joins them. Throws std::invalid_argument for a negative tolerance or a non-finite node.
int merge_duplicate_nodes(TriangleMesh& mesh, double tolerance = 0.0);

/// Sum of the triangle areas.
double surface_area(const TriangleMesh& mesh);

/// Signed enclosed volume, sum of det[a, b, c] / 6: the volume inside a closed surface, positive
/// when it is oriented outward, negative when inward. Meaningless for open surfaces.
double enclosed_volume(const TriangleMesh& mesh);

/// True when every edge is shared by exactly two triangles that traverse it in opposite
/// directions (a closed, consistently oriented, edge-manifold surface). Does not look for
/// self-intersections.
bool is_closed(const TriangleMesh& mesh);

/// Makes the orientation consistent and outward: flips triangles so that neighbours agree, then
/// flips each connected component so that it is oriented outward, the inner shell of a hollow
/// solid (a component inside an odd number of other components) inward. Throws
/// std::invalid_argument if an edge is not shared by exactly two triangles (an open or
/// non-manifold surface) or a component is not orientable.
void orient_outward(TriangleMesh& mesh);

/// The bounding box of the nodes (zero box for an empty mesh).
BoundingBox bounding_box(const TriangleMesh& mesh);

/// Unsigned distance from `p` to the closest point of the closest triangle, by trying every
/// triangle (O(triangles); use SurfaceQuery for many points).
double distance_to_surface(const TriangleMesh& mesh, const Vec3& p);

/// Generalised winding number of `p` (Jacobson et al. 2013): the sum of the signed solid angles
/// of the triangles over 4 pi, by trying every triangle. For a closed outward surface it is 1
/// inside, 0 outside (an integer up to rounding), 1/2 on a face; it degrades gracefully for
/// surfaces with small holes.
double winding_number(const TriangleMesh& mesh, const Vec3& p);

/// Point queries on one surface, accelerated by a uniform grid of triangle buckets (about one
/// triangle per cell, at most 128 cells per axis). The mesh is copied; the query is immutable
/// after construction, so one object may be shared by threads.
class SurfaceQuery {
 public:
  /// Validates the mesh (validate_triangle_mesh) and builds the grid. An open surface is
  /// accepted: distance() works on any surface, is_inside() needs a closed one.
  explicit SurfaceQuery(TriangleMesh mesh);

  const TriangleMesh& mesh() const { return m_mesh; }
  /// is_closed(mesh()), computed once.
  bool closed() const { return m_closed; }
  const BoundingBox& box() const { return m_box; }

  /// Unsigned distance from `p` to the surface (same value as distance_to_surface, exactly: the
  /// same point-triangle distance over the triangles that can be closest). Works for points
  /// inside, outside and far from the surface's box.
  double distance(const Vec3& p) const;
  /// distance(p) when it is at most `limit`; otherwise some value above `limit` (infinity when
  /// no triangle was tried): the search stops at the rings of cells farther than `limit`, so that
  /// "is p within `limit` of the surface?" costs little for points far from it.
  double distance_within(const Vec3& p, double limit) const;

  /// Whether `p` is inside the closed surface (orientation does not matter: inside means a
  /// non-zero winding number, so the cavity of a hollow solid whose shells are oriented
  /// consistently, as by orient_outward, is outside). Throws std::logic_error if the surface is not
  /// closed (see is_closed: merge_duplicate_nodes and orient_outward repair STL soups).
  ///
  /// Method: the signed count of the crossings of a ray from `p` along +x, +y or +z with the
  /// triangles of the grid cells the ray passes (each triangle once). A ray that passes within
  /// 1e-10 (relative to the triangle's size) of an edge or a vertex is ambiguous and the next
  /// axis is tried; if all three are, the exact winding number over all triangles decides
  /// (|w| >= 1/2). Points outside the bounding box are outside. Points on the surface (the ray
  /// hits a triangle at `p`, within 1e-12 of the box diagonal) are reported inside; points
  /// within rounding of the surface may fall on either side.
  bool is_inside(const Vec3& p) const;

 private:
  /// Signed crossings of the ray from p along +axis; false if the ray is ambiguous.
  bool ray_crossings(const Vec3& p, int axis, int& crossings, bool& on_surface) const;
  std::array<int, 3> cell_of(const Vec3& p) const;  // unclamped
  const std::vector<int>& bucket(int i, int j, int k) const {
    return m_buckets[(static_cast<std::size_t>(k) * m_cells[1] + j) * m_cells[0] + i];
  }

  TriangleMesh m_mesh;
  bool m_closed = false;
  BoundingBox m_box;
  Vec3 m_origin = Vec3::Zero();
  Vec3 m_cell_size = Vec3::Ones();
  std::array<int, 3> m_cells = {1, 1, 1};
  std::vector<std::vector<int>> m_buckets;
  double m_surface_tol = 0.0;
};

}  // namespace fascia
