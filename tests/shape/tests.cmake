fascia_add_test(test_shape
  shape/test_affine_hull.cpp
  shape/test_linear.cpp
  shape/test_mls.cpp
  shape/test_radial_performance.cpp
  shape/test_shepard.cpp
  shape/test_trilinear.cpp
  shape/test_wendland.cpp)
