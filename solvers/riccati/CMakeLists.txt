# Layers, bottom to top: dense/ (small fixed-size algebra, LAPACK
# declarations), the kernels care/, lyapunov/ and exponential/, then
# finite_horizon/ (the plug point, the solvers and their registry).
target_sources(qsddre_solvers PRIVATE
  care/care_condition.cpp
  care/care_driver.cpp
  care/care_solver.cpp
  care/extended_pencil_care.cpp
  care/sign_function_care.cpp
  exponential/matrix_exponential.cpp
  lyapunov/lyapunov_solver.cpp
  finite_horizon/backward_integration_solver.cpp
  finite_horizon/care_root_tracker.cpp
  finite_horizon/closed_form_riccati_solver.cpp
  finite_horizon/finite_horizon_riccati_solver.cpp
  finite_horizon/kernel_status.cpp
  finite_horizon/reference_solution.cpp
  finite_horizon/riccati_ode.cpp
  finite_horizon/riccati_status.cpp
  finite_horizon/state_transition_solver.cpp
  finite_horizon/steady_state_riccati_solver.cpp
  solver_options.cpp
  solver_registry.cpp)
add_subdirectory(multiprecision)
