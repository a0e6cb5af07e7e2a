# The registered finite-horizon solvers against analytic solutions, each other, and their refusals.
qsddre_add_test(test_riccati_finite_horizon
  SOURCES test_scalar_analytic.cpp test_quadrotor_agreement.cpp test_near_tf_refusals.cpp
  LIBS qsddre_test_support)
qsddre_add_test(test_riccati_fixed_size_allocations SOURCES test_fixed_size_allocations.cpp LIBS qsddre_test_support)
