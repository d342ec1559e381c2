target_sources(fascia PRIVATE
  src/fascia/scene/scene_loader.cpp
  src/fascia/scene/yaml_document.cpp
  src/fascia/scene/yaml_reader.cpp)
