// libFuzzer harness: VTK XML UnstructuredGrid text -> parse_vtu_volume (tets, hexes) and
// parse_vtu_surface. A MeshFileError is the expected answer to a bad file.
#include <cstddef>
#include <cstdint>

#include "fascia/mesh/mesh_file.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text = fascia_fuzz::text_of(data, size);
  try {
    (void)fascia::parse_vtu_volume(text, "fuzz.vtu", fascia::ElementKind::Tet4);
  } catch (const fascia::MeshFileError&) {
  }
  try {
    (void)fascia::parse_vtu_volume(text, "fuzz.vtu", fascia::ElementKind::Hex8, 1e-3);
  } catch (const fascia::MeshFileError&) {
  }
  try {
    (void)fascia::parse_vtu_surface(text, "fuzz.vtu");
  } catch (const fascia::MeshFileError&) {
  }
  return 0;
}
