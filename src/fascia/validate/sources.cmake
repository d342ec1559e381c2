# fascia_validate: what checks the engine, kept out of the engine library (an application that
# embeds fascia::fascia links no process launcher): the outside references of the validation suite
# (the exact elastica, the CalculiX runner), the validation cases, their registry and the report
# of `fascia validate`, and the reference scenes that the validation, the tests and the benchmarks
# share (the paper's benchmark beam, the FEM and thin-structure cases). Linked by the CLI, the
# tests and the benchmarks.
add_library(fascia_validate STATIC)
target_link_libraries(fascia_validate PUBLIC fascia PRIVATE fascia_warnings nlohmann_json::nlohmann_json Threads::Threads)
target_sources(fascia_validate PRIVATE
  src/fascia/validate/benchmark_scenes.cpp
  src/fascia/validate/fem_scenes.cpp
  src/fascia/validate/thin_structure_cases.cpp
  src/fascia/validate/beam_theory.cpp
  src/fascia/validate/box_beam_mesh.cpp
  src/fascia/validate/calculix.cpp
  src/fascia/validate/calculix_elastica.cpp
  src/fascia/validate/calculix_figure8.cpp
  src/fascia/validate/case_result.cpp
  src/fascia/validate/cases_cantilever.cpp
  src/fascia/validate/cases_convergence.cpp
  src/fascia/validate/cases_fem.cpp
  src/fascia/validate/cases_figure8.cpp
  src/fascia/validate/cases_outside.cpp
  src/fascia/validate/cases_paper_examples.cpp
  src/fascia/validate/cases_shell.cpp
  src/fascia/validate/cases_thin.cpp
  src/fascia/validate/elastica.cpp
  src/fascia/validate/registry.cpp
  src/fascia/validate/report.cpp
  src/fascia/validate/scenes.cpp
  src/fascia/validate/shell_benchmarks.cpp
  src/fascia/validate/validate.cpp)
