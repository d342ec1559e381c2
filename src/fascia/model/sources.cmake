target_sources(fascia PRIVATE
  src/fascia/model/body_builder.cpp
  src/fascia/model/model.cpp
  src/fascia/model/shell_builder.cpp
  src/fascia/model/state.cpp
  src/fascia/model/strain_cells.cpp
  src/fascia/model/tissue_builder.cpp
  src/fascia/model/tissue_interface.cpp)
