#pragma once
/// @file
/// Adding frame-based bodies to a Model: frames, integration points and skinned points, from a
/// shape function. Frames that no integration point references carry no stiffness and no mass;
/// they are dropped (the weights of skinned points on them are renormalised over the others).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fascia/geometry/quadrature.hpp"
#include "fascia/geometry/surface_mesh.hpp"
#include "fascia/model/model.hpp"
#include "fascia/shape/shape_function.hpp"

namespace fascia {

struct BodyDefinition {
  std::string name;
  Primitive geometry;
  std::optional<FrameGrid> grid;
  std::vector<Vec3> frame_positions;     ///< rest positions, indexed as the shape function's frames
  std::vector<Quat> frame_orientations;  ///< rest orientations (empty: identity)
  /// Shared frames (SPEC section 7, coupling): per shape-function frame, the global index of an
  /// existing model frame (another body's: a frame body's, an FEM node's) that this frame is,
  /// or -1 for a new frame of this body; empty: all new. A shared frame keeps its rest position
  /// and orientation (frame_positions must give the same position) and is not counted in the
  /// body's own range [first_frame, first_frame + frame_count).
  std::vector<int> existing_frames;
  std::shared_ptr<const ShapeFunction> shape;
  std::vector<QuadraturePoint> points;
  /// Per point, or empty for none: the offset of the point from where its shape functions are
  /// evaluated (points through a sheet's thickness or over a rod's section, see
  /// geometry/thickness_points.hpp). Weights and gradients are those at `position - offset`;
  /// \f$\bar l_{is}\f$ and the rest position are those of `position`.
  std::vector<Vec3> point_offsets;
  std::shared_ptr<const ConstitutiveLaw> law;
  double density = 1.0;
  double gauge_stabilization = 1e-7;  ///< see Body::gauge_stabilization
  /// Poisson modes on the points' cells (QuadraturePoint::cell; forces/enhanced_strain.hpp).
  bool enhanced_strain = false;
  SurfaceMesh surface;
};

/// Adds the body and returns its index. Throws std::invalid_argument if it has no integration
/// point, a non-positive volume, or point_offsets of another size than points (and not empty).
int add_body(Model& model, const BodyDefinition& definition);

/// Adds an FEM body (from make_fem_body): one frame per mesh node, at the node, with identity
/// rest orientation; the output surface is the mesh boundary. Returns the body index.
int add_fem_body(Model& model, const std::string& name, const Primitive& geometry, FemBody fem);

/// Skinning table of rest points of a body (weights on the body's kept frames; FEM bodies: the
/// shape functions of the element holding each point).
SkinningTable skin_points(const Model& model, int body, const std::vector<Vec3>& points);

/// Recomputes Model::frame_inertia from the bodies' integration points and densities, and the
/// lumped node masses of FEM bodies (zero first moment and inertia: a node is a point mass).
/// A point whose shape-function weights are partly negative (moving least squares) lends its
/// mass by the positive parts of its weights, renormalised, so that every frame's 6x6 lumped
/// mass stays positive semi-definite.
void compute_frame_inertia(Model& model);

}  // namespace fascia
