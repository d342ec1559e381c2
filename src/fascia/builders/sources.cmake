target_sources(fascia PRIVATE
  src/fascia/builders/body_builder.cpp
  src/fascia/builders/build_model.cpp
  src/fascia/builders/distributed_loads.cpp
  src/fascia/builders/implied_rotations.cpp
  src/fascia/builders/shell_builder.cpp
  src/fascia/builders/tissue_builder.cpp
  src/fascia/builders/tissue_interface.cpp)
