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

/// Whether yaml-cpp 0.7.0 (Debian 12) might loop forever on `text`. YAML::LoadAll never returns
/// when a ',' comes where its block parser expects a node: ",", "!,", "&a ,", "{a: 1} ,",
/// "[1]\n,", "'s' ,", "# comment\n,", "m\n#\n&a," (found by fuzz_scene and fuzz_check,
/// fuzz/known-hangs/scene/, docs/reliability.md). Not fixed in the loader yet; the scene
/// harnesses skip, conservatively, every input with a ',' outside brackets and comments, or a
/// document whose root starts as a flow, quoted, tagged or anchored node, so that fuzzing can go
/// on past it (the examples have commas only inside [...] and {...}).
inline bool yaml_cpp_would_hang(const std::string& text) {
  bool line_start = true;
  bool document_start = true;  // before the first significant character of a document
  int depth = 0;               // of [ and {
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n' || c == '\r') {
      line_start = true;
      continue;
    }
    if (c == ' ' || c == '\t') continue;
    if (c == '#' && (line_start || text[i - 1] == ' ' || text[i - 1] == '\t')) {  // a comment
      while (i + 1 < text.size() && text[i + 1] != '\n' && text[i + 1] != '\r') ++i;
      continue;
    }
    if (line_start && text.compare(i, 3, "---") == 0) {
      document_start = true;
      depth = 0;
      i += 2;
      line_start = false;
      continue;
    }
    if (document_start && std::string_view("{[\"'!&*,|>").find(c) != std::string_view::npos) return true;
    if (c == '[' || c == '{') ++depth;
    if ((c == ']' || c == '}') && depth > 0) --depth;
    if (c == ',' && depth == 0) return true;
    document_start = false;
    line_start = false;
  }
  return false;
}

/// A surface mesh file (written with `extension`) -> read_surface_mesh (assimp for .stl/.obj,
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
