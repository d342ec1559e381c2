target_sources(fascia PRIVATE
  src/fascia/solve/block_jacobi_cg.cpp
  src/fascia/solve/cholmod_block_cache.cpp
  src/fascia/solve/cholmod_factor.cpp
  src/fascia/solve/conjugate_gradient.cpp
  src/fascia/solve/constraints.cpp
  src/fascia/solve/implicit_euler.cpp
  src/fascia/solve/linear_solver.cpp
  src/fascia/solve/mechanical_system.cpp
  src/fascia/solve/newton_guard.cpp
  src/fascia/solve/reused_factor_cg.cpp
  src/fascia/solve/static_solver.cpp)
