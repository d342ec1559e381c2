target_sources(fascia PRIVATE
  src/fascia/assembly/assembly_pattern.cpp
  src/fascia/assembly/block_sparse_matrix.cpp
  src/fascia/assembly/compact_symmetric_blocks.cpp)
