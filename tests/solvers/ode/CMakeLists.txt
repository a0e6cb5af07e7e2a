qsddre_add_test(test_ode_integrators
  SOURCES test_rk4.cpp test_cvode.cpp test_integrator_registry.cpp
  LIBS qsddre::solvers)
