target_sources(fascia PRIVATE
  src/fascia/forces/cell_elasticity.cpp
  src/fascia/forces/elastic_tables.cpp
  src/fascia/forces/element_colouring.cpp
  src/fascia/forces/enhanced_strain.cpp
  src/fascia/forces/external_loads.cpp
  src/fascia/forces/fem_forces.cpp
  src/fascia/forces/force_scratch.cpp
  src/fascia/forces/frame_elasticity.cpp
  src/fascia/forces/frame_kinematics.cpp
  src/fascia/forces/gauge_stabilization.cpp
  src/fascia/forces/mass.cpp
  src/fascia/forces/parallel_elasticity.cpp
  src/fascia/forces/shell_forces.cpp)
