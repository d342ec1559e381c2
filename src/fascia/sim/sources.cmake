target_sources(fascia PRIVATE
  src/fascia/sim/body_output.cpp
  src/fascia/sim/output_folder.cpp
  src/fascia/sim/session.cpp
  src/fascia/sim/simulation.cpp)
