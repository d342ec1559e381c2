target_sources(fascia PRIVATE
  src/fascia/io/vtk_writer.cpp)
