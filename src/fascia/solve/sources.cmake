target_sources(fascia PRIVATE src/fascia/solve/block_sparse_matrix.cpp)
