// libFuzzer harness: gmsh .msh text (2.2 and 4.1, ASCII and binary) -> parse_gmsh (tetrahedra and
// hexahedra) and parse_gmsh_surface (triangles). A MeshFileError is the expected answer to a bad
// file; any other exception, a crash or a sanitizer report is a finding.
#include <cstddef>
#include <cstdint>

#include "fascia/mesh/gmsh_reader.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text = fascia_fuzz::text_of(data, size);
  try {
    (void)fascia::parse_gmsh(text, "fuzz.msh", fascia::ElementKind::Tet4);
  } catch (const fascia::MeshFileError&) {
  }
  try {
    (void)fascia::parse_gmsh(text, "fuzz.msh", fascia::ElementKind::Hex8, 1e-3);
  } catch (const fascia::MeshFileError&) {
  }
  try {
    (void)fascia::parse_gmsh_surface(text, "fuzz.msh");
  } catch (const fascia::MeshFileError&) {
  }
  return 0;
}
