target_sources(fascia PRIVATE src/fascia/material/constitutive_law.cpp)
