qsddre_add_test(test_output SOURCES test_output.cpp LIBS qsddre::experiments)
