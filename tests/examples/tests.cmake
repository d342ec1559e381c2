# Smoke tests of examples/*.yaml and of the fascia CLI (runs the CLI built in this tree).
fascia_add_test(test_examples examples/test_examples.cpp)
target_link_libraries(test_examples PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(test_examples fascia_cli)
