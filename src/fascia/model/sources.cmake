target_sources(fascia PRIVATE
  src/fascia/model/model.cpp
  src/fascia/model/solver_options.cpp
  src/fascia/model/state.cpp
  src/fascia/model/strain_cells.cpp)
