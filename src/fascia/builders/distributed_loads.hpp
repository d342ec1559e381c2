#pragma once
/// @file
/// Distributed dead loads on the part of a body inside a region (scene `loads:` entries with
/// `force_density` or `pressure`, docs/scene-format.md "Load"), turned into the Model's frame
/// forces (FEM and shell nodes) and point forces (frame and tissue bodies).
///
/// **Body force** \f$b\f$ (N/m^3):
/// - frame and tissue bodies: over the integration points whose rest position is in the region,
///   \f$f = b\, v_s\f$ at each point through its skinning. Summed per frame like gravity
///   (forces/external_loads.hpp), \f$\alpha_i = \sum_s w_{is} v_s\f$ and
///   \f$c_i = \sum_s w_{is} v_s \bar l_{is}\f$, so one PointForce of force \f$b V\f$ whose entries
///   have weight \f$\alpha_i / V\f$ and offset \f$c_i / \alpha_i\f$ carries the same potential,
///   torques and load stiffness as the sum of the point forces;
/// - FEM bodies: over the elements whose centroid is in the region, \f$b \int N_a\,dV\f$ on node a
///   (the consistent load of a constant density);
/// - shells: over the triangles whose centroid is in the region, \f$b A t / 3\f$ on each corner.
///
/// **Pressure** \f$p\f$ (Pa) on the surface faces whose centroid is in the region:
/// - shells: along each triangle's rest normal, \f$p A / 3\f$ per corner (as shell_builder's
///   whole-shell pressure);
/// - FEM bodies: on the boundary faces, against the outward normal (a positive pressure pushes
///   on the body), \f$-p \int N_a\, n\,dA\f$ per face node (exact for triangles and bilinear quads);
/// - frame and tissue bodies: on the output surface (Body::surface: a box's quads, a cylinder's
///   triangulated surface, a sheet's rectangle), each vertex loaded through its skinning; a
///   closed surface (box, cylinder) is pushed against its outward normal, a sheet along its
///   normal \f$e_a \times e_b\f$ (a < b its in-plane axes, the shells' convention). Rods and tissues
///   without a surface are refused.
///
/// The total of every such load is exact: the loaded volume (area) is the sum of the selected
/// points' volumes, elements' volumes or triangles' areas, and a pressure on a closed surface
/// sums to zero.

#include "fascia/model/model.hpp"
#include "fascia/scene/scene_spec.hpp"

namespace fascia {

/// Whether a rest point lies in the region, boundary included within `tolerance` (m).
bool region_contains(const RegionSpec& region, const Vec3& x, double tolerance);

/// Adds the body force `force_density` (N/m^3) on the part of body `b` inside `region`. Returns
/// the loaded volume (m^3). Throws SceneError at `region.where` when the region selects nothing.
double add_body_force(Model& model, int b, const RegionSpec& region, const Vec3& force_density);

/// Adds the pressure (Pa) on the surface of body `b` inside `region`. Returns the loaded area
/// (m^2). Throws SceneError at `where` for a body without a surface, at `region.where` when the
/// region selects no face.
double add_pressure(Model& model, int b, const RegionSpec& region, double pressure, const SourceLocation& where);

}  // namespace fascia
