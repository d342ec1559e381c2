# Benchmarks (outside ctest): cmake --preset bench && cmake --build --preset bench -j2
add_executable(bench_paper_tables paper_tables.cpp)
target_link_libraries(bench_paper_tables PRIVATE fascia_validate fascia::fascia fascia_warnings)

add_executable(bench_scaling scaling.cpp)
target_link_libraries(bench_scaling PRIVATE fascia_validate fascia::fascia fascia_warnings)

add_executable(bench_shell_element shell_element.cpp)
target_include_directories(bench_shell_element PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(bench_shell_element PRIVATE fascia::fascia fascia_warnings)

add_executable(bench_machine machine_limits.cpp)
target_link_libraries(bench_machine PRIVATE fascia_validate fascia::fascia fascia_warnings)

# ---- CUDA backend benchmark (bench/gpu_bench.cpp, run by bench/gpu.sh) ----------------------
# A plain program (no Google Benchmark): Table 3 of the paper, GPU against CPU, ms per step.
if(TARGET fascia_cuda)
  add_executable(gpu_bench gpu_bench.cpp)
  target_link_libraries(gpu_bench PRIVATE fascia_validate fascia_cuda fascia_gpu_host fascia fascia_warnings)
endif()
# ---- end of the CUDA backend benchmark block -------------------------------------------------
