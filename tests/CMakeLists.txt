find_package(GTest REQUIRED)
include(GoogleTest)

# fascia_add_test(NAME source...): one test executable per module, registered with ctest.
function(fascia_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE fascia_validate fascia::fascia fascia_warnings GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    FASCIA_SOURCE_DIR="${PROJECT_SOURCE_DIR}" FASCIA_CLI="$<TARGET_FILE:fascia_cli>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endfunction()

foreach(module math assembly shape geometry material mesh fem shell forces solve scene io examples validate thin tissue gpu fuzz structure)
  include(${module}/tests.cmake OPTIONAL)
endforeach()
