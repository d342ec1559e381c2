# Outside references for the validation suite (issue 3): the exact elastica and the CalculiX runner;
# the validation cases, their registry and the report of `fascia validate`.
target_sources(fascia PRIVATE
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
