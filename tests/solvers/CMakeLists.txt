qsddre_add_test(test_registry SOURCES test_registry.cpp LIBS qsddre::solvers)
add_subdirectory(ode)
add_subdirectory(reference)
add_subdirectory(riccati_integration)
