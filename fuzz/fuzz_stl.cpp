// libFuzzer harness: a .stl file (written to /dev/shm) -> read_surface_mesh (assimp, then the
// merging, validation and the surface queries of triangle_mesh: is_closed, orient_outward,
// SurfaceQuery). A MeshFileError (or std::invalid_argument from validation) is the expected
// answer to a bad file.
#include <cstddef>
#include <cstdint>
#include <stdexcept>

#include "fascia/mesh/mesh_file.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = fascia_fuzz::write_temp(data, size, ".stl");
  try {
    fascia::TriangleMesh mesh = fascia::read_surface_mesh(path, 1e-3);
    (void)fascia::surface_area(mesh);
    (void)fascia::enclosed_volume(mesh);
    if (fascia::is_closed(mesh)) fascia::orient_outward(mesh);
    const fascia::SurfaceQuery query(mesh);
    const fascia::BoundingBox box = query.box();
    const fascia::Vec3 centre = 0.5 * (box.min + box.max);
    (void)query.distance(centre);
    if (query.closed()) (void)query.is_inside(centre);
  } catch (const std::invalid_argument&) {  // MeshFileError is one
  }
  return 0;
}
