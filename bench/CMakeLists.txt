# Benchmarks (outside ctest): cmake --preset bench && cmake --build --preset bench -j2
add_executable(bench_paper_tables paper_tables.cpp)
target_link_libraries(bench_paper_tables PRIVATE fascia::fascia fascia_warnings)

add_executable(bench_scaling scaling.cpp)
target_link_libraries(bench_scaling PRIVATE fascia::fascia fascia_warnings)

add_executable(bench_machine machine_limits.cpp)
target_link_libraries(bench_machine PRIVATE fascia::fascia fascia_warnings)
