#pragma once
/// @file
/// Structured volume meshes over a box or a cylinder: `cells[a]` elements along each world axis
/// of the shape's bounding box (as the frame grids count frames).
///
/// Hexahedra are the grid cells. Tetrahedra split every cell into the 6 Kuhn tetrahedra
/// \f$(c, c + e_{p_0}, c + e_{p_0} + e_{p_1}, c + 1)\f$ over the six axis orders p, with the cell's
/// local axes reflected in the upper half of the grid along each axis (cells with index
/// \f$\ge n_a / 2\f$): every face diagonal of a cell then matches its neighbour's (the mesh is
/// conforming), the mesh is symmetric about the grid's mid-planes, and in a cylinder no
/// tetrahedron holds a square corner with its two neighbours on the circle (a sliver).
///
/// A cylinder's section is the square grid mapped onto the disk by
/// \f$(a, b) \mapsto r (a \sqrt{1 - b^2/2},\; b \sqrt{1 - a^2/2})\f$, \f$(a, b) \in [-1, 1]^2\f$: smooth,
/// orientation-preserving, the square's boundary onto the circle.

#include <array>

#include "fascia/geometry/primitive.hpp"
#include "fascia/mesh/volume_mesh.hpp"

namespace fascia {

/// Throws std::invalid_argument for a sheet or rod, a count below 1, or a tetrahedral cylinder
/// with fewer than 2 cells across its section.
VolumeMesh grid_mesh(const Primitive& shape, const std::array<int, 3>& cells, ElementKind kind);

/// The square-to-disk map of cylinder sections, (a, b) in [-1, 1]^2 to the unit disk.
Eigen::Vector2d square_to_disk(double a, double b);

}  // namespace fascia
