target_sources(fascia PRIVATE
  src/fascia/shell/shell_body.cpp
  src/fascia/shell/shell_element.cpp
  src/fascia/shell/shell_mesh.cpp
  src/fascia/shell/shell_stiffness.cpp)
