# Shells: the corotational DKT/CST element (derivatives, rigid motions, patch tests), meshes and
# scene keys, and the plate / Scordelis-Lo benchmarks.
fascia_add_test(test_shell
  shell/test_shell_element.cpp
  shell/test_shell_patch.cpp
  shell/test_shell_scene.cpp
  shell/test_shell_benchmarks.cpp
  shell/test_shell_roundoff.cpp)
