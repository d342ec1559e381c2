# Smoke tests of examples/*.yaml and of the fascia CLI (runs the CLI built in this tree).
fascia_add_test(test_examples examples/test_examples.cpp)
target_link_libraries(test_examples PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(test_examples fascia_cli)

# Issue 14: overflow, fast divergence, output folder, run status, histories, CLI exit codes.
fascia_add_test(test_run_reliability examples/test_run_reliability.cpp)
target_link_libraries(test_run_reliability PRIVATE nlohmann_json::nlohmann_json util)
add_dependencies(test_run_reliability fascia_cli)

# The steerable session of the Python module and viewers (sim/session.hpp).
fascia_add_test(test_session examples/test_session.cpp)
