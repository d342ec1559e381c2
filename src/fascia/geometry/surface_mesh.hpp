#pragma once
/// @file
/// Surface meshes of the primitives for output: the skin that is mapped through the shape
/// functions and written to ParaView.

#include <vector>

#include "fascia/geometry/primitive.hpp"
#include "fascia/shape/frame_grid.hpp"

namespace fascia {

/// A mesh of points with cells of one VTK type (5 = triangle, 9 = quad, 3 = line).
struct SurfaceMesh {
  std::vector<Vec3> points;
  std::vector<std::vector<int>> cells;
  int vtk_cell_type = 5;
};

/// The boundary surface of a box or cylinder (triangles or quads), the rectangle of a sheet
/// (quads), or the segment of a rod (lines), with a resolution that follows the frame grid
/// (`refine` subdivisions per grid cell). All points lie inside or on the body.
SurfaceMesh surface_mesh(const Primitive& shape, const FrameGrid& grid, int refine = 2);

}  // namespace fascia
