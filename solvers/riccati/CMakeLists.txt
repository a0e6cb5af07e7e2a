target_sources(qsddre_solvers PRIVATE
  finite_horizon_solver.cpp
  reference_solution.cpp
  solver_registry.cpp)
