target_sources(qsddre_solvers PRIVATE
  backward_integration_solver.cpp
  riccati_ode.cpp
  state_transition_solver.cpp
  finite_horizon_solver.cpp
  reference_solution.cpp
  solver_registry.cpp)
