fascia_add_test(test_forces
  forces/test_cell_elasticity.cpp
  forces/test_frame_elasticity.cpp
  forces/test_parallel_elasticity.cpp)
