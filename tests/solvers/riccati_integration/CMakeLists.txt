qsddre_add_test(test_riccati_integration
  SOURCES test_scalar_analytic.cpp test_quadrotor_agreement.cpp test_near_tf_refusals.cpp
  LIBS qsddre::solvers)
qsddre_add_test(test_riccati_fixed_size_allocations SOURCES test_fixed_size_allocations.cpp LIBS qsddre::solvers)
