# Replays fuzz/regressions/NAME/* (inputs that once crashed a harness) and the seed corpora
# fuzz/corpus/NAME/* through the libFuzzer harnesses' entry points (fuzz/fuzz_NAME.cpp, each
# compiled here with its LLVMFuzzerTestOneInput renamed), in every build: the sanitizer build
# (`fuzz` preset) turns a regression into a test failure.
set(fascia_fuzz_harnesses scene gmsh vtk vtu stl obj check)
set(fascia_fuzz_sources)
foreach(h ${fascia_fuzz_harnesses})
  set(src ${PROJECT_SOURCE_DIR}/fuzz/fuzz_${h}.cpp)
  set_source_files_properties(${src} PROPERTIES COMPILE_DEFINITIONS "LLVMFuzzerTestOneInput=fuzz_${h}_one_input")
  list(APPEND fascia_fuzz_sources ${src})
endforeach()
fascia_add_test(test_fuzz_regressions fuzz/test_fuzz_regressions.cpp ${fascia_fuzz_sources})
target_include_directories(test_fuzz_regressions PRIVATE ${PROJECT_SOURCE_DIR}/fuzz)
