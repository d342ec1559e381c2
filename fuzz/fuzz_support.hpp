#pragma once
// Shared by the libFuzzer harnesses of fuzz/: temporary files for the readers that take a path,
// and the expected exceptions (a reader or the loader rejecting a bad input is the right answer;
// anything else escaping, a crash or a sanitizer report is a finding).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <string_view>

#include "fascia/mesh/mesh_file.hpp"

namespace fascia_fuzz {

/// The input as a string.
inline std::string text_of(const uint8_t* data, size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// Writes the input to /dev/shm/fascia-fuzz-PID.EXT (in memory) and returns the path; the same
/// file is overwritten by every input of the process.
inline std::string write_temp(const uint8_t* data, size_t size, const std::string& extension) {
  const std::string dir = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
  const std::string path = dir + "/fascia-fuzz-" + std::to_string(getpid()) + extension;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) throw std::logic_error("fuzz harness: cannot write " + path);
  if (size > 0 && std::fwrite(data, 1, size, f) != size) {
    std::fclose(f);
    throw std::logic_error("fuzz harness: cannot write " + path);
  }
  std::fclose(f);
  return path;
}

/// A surface mesh file (written with `extension`) -> read_surface_mesh (our STL / OBJ readers,
/// then the merging, validation and the surface queries of triangle_mesh: is_closed,
/// orient_outward, SurfaceQuery). A MeshFileError (or std::invalid_argument from validation) is
/// the expected answer to a bad file.
inline int fuzz_surface_file(const uint8_t* data, size_t size, const std::string& extension) {
  const std::string path = write_temp(data, size, extension);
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

}  // namespace fascia_fuzz
