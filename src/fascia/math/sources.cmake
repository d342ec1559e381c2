target_sources(fascia PRIVATE
  src/fascia/math/rotation.cpp)
