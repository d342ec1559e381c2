fascia_add_test(test_geometry
  geometry/test_cut_cells.cpp
  geometry/test_primitive.cpp
  geometry/test_quadrature.cpp
  geometry/test_surface_mesh.cpp)
