qsddre_add_test(test_reference_solution SOURCES test_reference_solution.cpp LIBS qsddre::solvers)
