target_sources(qsddre_solvers PRIVATE
  integrator.cpp)
