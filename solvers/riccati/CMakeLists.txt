target_sources(qsddre_solvers PRIVATE
  finite_horizon_solver.cpp
  solver_registry.cpp)
