fascia_add_test(test_io io/test_vtk_writer.cpp)
