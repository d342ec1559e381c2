target_sources(fascia PRIVATE
  src/fascia/mesh/gmsh_reader.cpp
  src/fascia/mesh/grid_mesh.cpp
  src/fascia/mesh/triangle_mesh.cpp
  src/fascia/mesh/volume_mesh.cpp)
