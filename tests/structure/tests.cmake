# The library's structure: the engine (fascia::fascia) does not depend on fascia_validate.
add_test(NAME EngineDoesNotDependOnValidation
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/structure/engine_without_validation.cmake)
