target_sources(fascia PRIVATE
  src/fascia/geometry/caratheodory.cpp
  src/fascia/geometry/cell_volumes.cpp
  src/fascia/geometry/cut_cells.cpp
  src/fascia/geometry/gap_region.cpp
  src/fascia/geometry/grid_mesh.cpp
  src/fascia/geometry/mesh_region.cpp
  src/fascia/geometry/poisson_disk.cpp
  src/fascia/geometry/primitive.cpp
  src/fascia/geometry/quadrature.cpp
  src/fascia/geometry/sampling_domain.cpp
  src/fascia/geometry/surface_mesh.cpp
  src/fascia/geometry/thickness_points.cpp)
