#pragma once
/// @file
/// Construction of the shape functions by name.

#include <memory>
#include <string>
#include <vector>

#include "fascia/shape/frame_grid.hpp"
#include "fascia/shape/shape_function.hpp"

namespace fascia {

/// Options of the radial (meshless) shape functions.
struct RadialOptions {
  int neighbours = 8;           ///< shepard: number of nearest frames
  double exponent = 2.0;        ///< shepard: inverse-distance exponent p in 1 / d^p
  double support_radius = 0.0;  ///< wendland, mls: support radius (> 0)
};

/// Trilinear interpolation on a regular grid (8 neighbours in a volume, 4 on a sheet, 2 on a rod).
std::unique_ptr<ShapeFunction> make_trilinear(const FrameGrid& grid);
/// Linear interpolation on the Kuhn split of each grid cell: 6 tetrahedra per cube (4 neighbours),
/// 2 triangles per square on a sheet (3 neighbours), segments on a rod (2 neighbours).
std::unique_ptr<ShapeFunction> make_linear(const FrameGrid& grid);
/// Shepard (inverse distance) on the k nearest frames, normalised.
/// Distances are measured in the affine hull of the frames (line, plane or space), so the
/// gradients of coplanar or collinear clouds lie in their plane or line.
std::unique_ptr<ShapeFunction> make_shepard(const std::vector<Vec3>& frames, const RadialOptions& options);
/// Normalised Wendland C2 functions \f$\phi(r) = (1 - r/h)_+^4 (4 r/h + 1)\f$ of support h.
std::unique_ptr<ShapeFunction> make_wendland(const std::vector<Vec3>& frames, const RadialOptions& options);
/// Moving least squares with a linear basis and Wendland C2 weights of support h (shape/mls.cpp):
/// linearly consistent, \f$\sum_i w_i \bar x_i = \bar p\f$ and \f$\sum_i \bar x_i \nabla w_i^T = I\f$
/// in the local hull, so it passes the affine patch test on irregular clouds (SPEC 6b item 2).
/// The radius grows locally where the moment matrix is ill-conditioned; evaluate throws if it
/// stays so.
std::unique_ptr<ShapeFunction> make_mls(const std::vector<Vec3>& frames, const RadialOptions& options);

}  // namespace fascia
