# Connective tissue: Poisson-disk sampling, partitioning volumes, the MLS patch test, coupling
# by shared frames and by the penalty tie, scenes.
fascia_add_test(test_tissue
  tissue/test_cell_volumes.cpp
  tissue/test_gap_region.cpp
  tissue/test_mesh_regions.cpp
  tissue/test_poisson_disk.cpp
  tissue/test_tissue_coupling.cpp
  tissue/test_tissue_patch.cpp
  tissue/test_tissue_scene.cpp
  tissue/test_tissue_shells.cpp
  tissue/test_tissue_tie.cpp
  tissue/test_tissue_mass.cpp)
