# Benchmark programs (FASCIA_BUILD_BENCHMARKS).

# ---- CUDA backend benchmark (bench/gpu_bench.cpp, run by bench/gpu.sh) ----------------------
# A plain program (no Google Benchmark): Table 3 of the paper, GPU against CPU, ms per step.
if(TARGET fascia_cuda)
  add_executable(gpu_bench gpu_bench.cpp)
  target_link_libraries(gpu_bench PRIVATE fascia_cuda fascia_gpu_host fascia fascia_warnings)
endif()
# ---- end of the CUDA backend benchmark block -------------------------------------------------
