# Block matrices of the assembly (src/fascia/assembly/).
fascia_add_test(test_assembly
  assembly/test_compact_symmetric_blocks.cpp)
