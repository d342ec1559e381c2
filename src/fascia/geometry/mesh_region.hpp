#pragma once
/// @file
/// A closed triangle surface as a region to sample (a tissue's `region: {mesh: {file: ...}}`):
/// inside by SurfaceQuery::is_inside (points on the surface included), the lattice measure.

#include <memory>

#include "fascia/geometry/sampling_domain.hpp"
#include "fascia/mesh/triangle_mesh.hpp"

namespace fascia {

class MeshRegion final : public Region {
 public:
  explicit MeshRegion(std::shared_ptr<const SurfaceQuery> surface) : surface_(std::move(surface)) {}
  bool contains(const Vec3& p) const override { return surface_->is_inside(p); }

 private:
  std::shared_ptr<const SurfaceQuery> surface_;
};

/// The sampling domain of the volume inside a closed surface: its bounding box, the MeshRegion
/// as inside test, the lattice measure (no exact one). The surface is oriented outward first
/// (orient_outward). Throws std::invalid_argument for an invalid mesh or an open or non-manifold
/// surface (the message names an offending edge).
SamplingDomain mesh_domain(TriangleMesh surface);

}  // namespace fascia
