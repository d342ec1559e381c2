# Mesh import: triangle surfaces and their queries, the mesh file readers, FEM bodies from files.
fascia_add_test(test_mesh
  mesh/test_mesh_files.cpp
  mesh/test_mesh_scene.cpp
  mesh/test_polygon_triangulation.cpp
  mesh/test_stl_obj_readers.cpp
  mesh/test_triangle_mesh.cpp)
