target_sources(fascia PRIVATE
  src/fascia/fem/corotational_element.cpp
  src/fascia/fem/element_data.cpp
  src/fascia/fem/fem_body.cpp
  src/fascia/fem/stvk_element.cpp)
