# The library's structure: every folder includes only folders of lower layers (docs/architecture.md),
# so there is no include cycle and the engine (fascia::fascia) does not depend on fascia_validate.
add_test(NAME FoldersIncludeOnlyLowerLayers
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/structure/folder_layers.cmake)
