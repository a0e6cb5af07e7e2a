target_sources(qsddre_solvers PRIVATE
  cvode_integrator.cpp
  integrator.cpp
  rk4_integrator.cpp)
