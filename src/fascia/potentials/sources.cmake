target_sources(fascia PRIVATE
  src/fascia/potentials/body_force_potential.cpp
  src/fascia/potentials/external_loads_potential.cpp
  src/fascia/potentials/interface_penalty_potential.cpp
  src/fascia/potentials/potential_list.cpp
  src/fascia/potentials/threaded_frame_potential.cpp)
