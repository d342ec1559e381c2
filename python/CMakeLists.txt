# The Python module `fascia`: the compiled part `fascia._fascia` (fascia_module.cpp) and the
# package around it (fascia/__init__.py), laid out in the build tree as an importable package:
# PYTHONPATH=<build>/python python3 -c "import fascia".
set(FASCIA_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/fascia)
pybind11_add_module(fascia_python MODULE fascia_module.cpp)
set_target_properties(fascia_python PROPERTIES OUTPUT_NAME _fascia LIBRARY_OUTPUT_DIRECTORY ${FASCIA_PYTHON_PACKAGE_DIR})
target_link_libraries(fascia_python PRIVATE fascia::fascia fascia_warnings)
configure_file(fascia/__init__.py ${FASCIA_PYTHON_PACKAGE_DIR}/__init__.py COPYONLY)

if(FASCIA_BUILD_TESTS)
  # The pytest suite (python/tests), run by ctest with the module of this tree and its CLI.
  add_test(NAME python_module COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_module PROPERTIES TIMEOUT 1800
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;FASCIA_CLI=$<TARGET_FILE:fascia_cli>;FASCIA_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()
