# ctest EngineDoesNotDependOnValidation: no source of the engine library (src/fascia, less
# validate/) includes a header of validate/, so fascia::fascia links without fascia_validate
# (the CalculiX runner, the validation cases and the reference scenes stay out of an embedding
# application). Run as: cmake -DSOURCE_DIR=<repository> -P engine_without_validation.cmake
file(GLOB_RECURSE sources "${SOURCE_DIR}/src/fascia/*.hpp" "${SOURCE_DIR}/src/fascia/*.cpp" "${SOURCE_DIR}/src/fascia/*.cu")
set(offenders "")
foreach(file IN LISTS sources)
  if(file MATCHES "/src/fascia/validate/")
    continue()
  endif()
  file(STRINGS "${file}" hits REGEX "#include \"fascia/validate/")
  if(hits)
    list(APPEND offenders "${file}: ${hits}")
  endif()
endforeach()
if(offenders)
  string(REPLACE ";" "\n" offenders "${offenders}")
  message(FATAL_ERROR "the engine includes validation headers (move the code to validate/ or the test):\n${offenders}")
endif()
list(LENGTH sources count)
message(STATUS "${count} engine and validation sources checked: no engine source includes validate/")
