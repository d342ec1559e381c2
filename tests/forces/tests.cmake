fascia_add_test(test_forces
  forces/test_threaded_evaluation.cpp
  forces/test_element_colouring.cpp
  forces/test_frame_elasticity.cpp
  forces/test_parallel_elasticity.cpp
  forces/test_point_kernel.cpp)
