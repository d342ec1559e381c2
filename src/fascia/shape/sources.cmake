target_sources(fascia PRIVATE
  src/fascia/shape/affine_hull.cpp
  src/fascia/shape/bucket_grid.cpp
  src/fascia/shape/frame_cloud.cpp
  src/fascia/shape/grid_cell.cpp
  src/fascia/shape/linear_kuhn.cpp
  src/fascia/shape/mls.cpp
  src/fascia/shape/shape_function.cpp
  src/fascia/shape/shepard.cpp
  src/fascia/shape/trilinear.cpp
  src/fascia/shape/wendland.cpp)
