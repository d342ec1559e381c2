target_sources(fascia PRIVATE
  src/fascia/model/model.cpp
  src/fascia/model/state.cpp)
