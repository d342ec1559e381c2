// libFuzzer harness: a .stl file (written to /dev/shm) -> read_surface_mesh and the surface
// queries (fuzz_support.hpp, fuzz_surface_file).
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return fascia_fuzz::fuzz_surface_file(data, size, ".stl");
}
