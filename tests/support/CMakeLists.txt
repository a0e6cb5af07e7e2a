# Test support shared by tests/ and bench/: fixtures built from the product's
# models and scenarios, and test doubles. Never part of an installed library.
add_library(qsddre_test_support STATIC quadrotor_problems.cpp fault_injection_solver.cpp)
target_include_directories(qsddre_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(qsddre_test_support PUBLIC qsddre::experiments PRIVATE qsddre_warnings)
