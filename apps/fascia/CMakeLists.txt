add_executable(fascia_cli main.cpp)
set_target_properties(fascia_cli PROPERTIES OUTPUT_NAME fascia)
target_link_libraries(fascia_cli PRIVATE fascia_validate fascia::fascia fascia_warnings CLI11::CLI11 nlohmann_json::nlohmann_json)
# `fascia validate` finds examples/ and scripts/ here by default (--source overrides it).
target_compile_definitions(fascia_cli PRIVATE FASCIA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
