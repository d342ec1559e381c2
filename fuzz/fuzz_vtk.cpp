// libFuzzer harness: legacy VTK text -> parse_vtk_legacy_volume (tets, hexes) and
// parse_vtk_legacy_surface. A MeshFileError is the expected answer to a bad file.
#include <cstddef>
#include <cstdint>

#include "fascia/mesh/mesh_file.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text = fascia_fuzz::text_of(data, size);
  try {
    (void)fascia::parse_vtk_legacy_volume(text, "fuzz.vtk", fascia::ElementKind::Tet4);
  } catch (const fascia::MeshFileError&) {
  }
  try {
    (void)fascia::parse_vtk_legacy_volume(text, "fuzz.vtk", fascia::ElementKind::Hex8, 1e-3);
  } catch (const fascia::MeshFileError&) {
  }
  try {
    (void)fascia::parse_vtk_legacy_surface(text, "fuzz.vtk");
  } catch (const fascia::MeshFileError&) {
  }
  return 0;
}
