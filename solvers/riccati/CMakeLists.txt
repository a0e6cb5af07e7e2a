target_sources(qsddre_solvers PRIVATE
  backward_integration_solver.cpp
  riccati_ode.cpp
  state_transition_solver.cpp
  care.cpp
  care_sign.cpp
  care_root_tracker.cpp
  closed_form_solver.cpp
  fault_injection_solver.cpp
  finite_horizon_solver.cpp
  lyapunov.cpp
  matrix_exponential.cpp
  steady_state_solver.cpp
  reference_solution.cpp
  solver_registry.cpp)
