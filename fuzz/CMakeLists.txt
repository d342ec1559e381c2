# libFuzzer harnesses (FASCIA_FUZZ=ON, `fuzz` preset; scripts/fuzz.sh runs them, docs/reliability.md).
# The library is built with -fsanitize=fuzzer-no-link,address,undefined (fascia_sanitizers);
# the harnesses link libFuzzer's main with -fsanitize=fuzzer.
set(FASCIA_FUZZERS fuzz_scene fuzz_gmsh fuzz_vtk fuzz_vtu fuzz_stl fuzz_obj fuzz_check)
foreach(name ${FASCIA_FUZZERS})
  add_executable(${name} ${name}.cpp fuzz_support.hpp)
  target_link_libraries(${name} PRIVATE fascia::fascia fascia_warnings)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE FASCIA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
add_custom_target(fuzzers DEPENDS ${FASCIA_FUZZERS})
