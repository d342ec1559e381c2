target_sources(fascia PRIVATE
  src/fascia/material/condensed_law.cpp
  src/fascia/material/constitutive_law.cpp
  src/fascia/material/green_strain.cpp)
