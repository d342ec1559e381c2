#pragma once
/// @file
/// Splitting a polygon face of a mesh file (OBJ faces, VTK polygons and quads) into triangles.

#include <array>
#include <span>
#include <vector>

#include "fascia/math/types.hpp"

namespace fascia {

/// Above this many corners a polygon is not ear-clipped (ear clipping costs up to n^3 tests):
/// it is fanned from its first corner if it is convex, and refused otherwise.
inline constexpr int kMaxEarClippingCorners = 256;

/// Appends to `out` the n - 2 triangles of the polygon whose corners are `corners` (indices into
/// `nodes`, all valid), in the polygon's orientation: each triangle's normal points to the same
/// side as the polygon's Newell normal. Concave polygons are split correctly (ear clipping in
/// the plane of the Newell normal; a reflex corner never gets a triangle outside the polygon). A
/// polygon whose corners are collinear, or one that crosses itself so that no ear is left, is
/// fanned from a corner (its triangles are then degenerate or overlap, which the mesh validation
/// after the reader reports). Throws std::invalid_argument for fewer than 3 corners, or for a
/// concave polygon of more than kMaxEarClippingCorners corners.
void triangulate_polygon(std::span<const int> corners, const std::vector<Vec3>& nodes,
                         std::vector<std::array<int, 3>>& out);

}  // namespace fascia
