#include "fascia/geometry/mesh_region.hpp"

#include <stdexcept>
#include <string>

namespace fascia {

SamplingDomain mesh_domain(TriangleMesh surface) {
  validate_triangle_mesh(surface);
  try {
    orient_outward(surface);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("a region needs a closed surface: ") + e.what());
  }
  auto query = std::make_shared<const SurfaceQuery>(std::move(surface));
  const BoundingBox& box = query->box();
  if (!(box.size().minCoeff() > 0.0)) throw std::invalid_argument("a region needs a closed surface with a volume: the surface is flat");
  SamplingDomain d;
  d.dimension = 3;
  d.origin = box.min;
  d.extent = {box.size().x(), box.size().y(), box.size().z()};
  d.region = std::make_shared<MeshRegion>(std::move(query));
  return d;
}

}  // namespace fascia
