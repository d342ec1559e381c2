# Solver, dynamics and whole-model physics tests (SPEC sections 4-6b).
fascia_add_test(test_solve
  solve/test_bad_cases.cpp
  solve/test_block_jacobi_cg.cpp
  solve/test_cholmod_factor.cpp
  solve/test_dynamics.cpp
  solve/test_enhanced_strain.cpp
  solve/test_gauge_modes.cpp
  solve/test_implied_rotations.cpp
  solve/test_interactive.cpp
  solve/test_patch_affine.cpp
  solve/test_patch_curved.cpp
  solve/test_patch_traction.cpp
  solve/test_potentials.cpp
  solve/test_predictor.cpp
  solve/test_rayleigh_damping.cpp
  solve/test_rod_twist.cpp
  solve/test_static_solvers.cpp)
# summary.json is read back with nlohmann_json (found by the top-level CMakeLists).
target_link_libraries(test_solve PRIVATE nlohmann_json::nlohmann_json fascia_cholmod)
