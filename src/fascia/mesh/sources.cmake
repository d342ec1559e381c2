target_sources(fascia PRIVATE
  src/fascia/mesh/element_shape.cpp
  src/fascia/mesh/gmsh_reader.cpp
  src/fascia/mesh/mesh_file.cpp
  src/fascia/mesh/mesh_file_support.cpp
  src/fascia/mesh/obj_reader.cpp
  src/fascia/mesh/polygon_triangulation.cpp
  src/fascia/mesh/stl_reader.cpp
  src/fascia/mesh/triangle_mesh.cpp
  src/fascia/mesh/volume_mesh.cpp
  src/fascia/mesh/vtk_cells.cpp
  src/fascia/mesh/vtk_legacy_reader.cpp
  src/fascia/mesh/vtu_reader.cpp)
find_package(tinyxml2 REQUIRED)
target_link_libraries(fascia PRIVATE tinyxml2::tinyxml2)
