# Layers, bottom to top: dense/ (small fixed-size algebra, LAPACK
# declarations), the kernels care/, lyapunov/ and exponential/, then
# finite_horizon/ (the plug point, the solvers and their registry).
target_sources(qsddre_solvers PRIVATE
  care/care_condition.cpp
  care/care_driver.cpp
  care/care_solver.cpp
  care/chord_care_roots.cpp
  care/extended_pencil_care.cpp
  care/sign_function_care.cpp
  exponential/matrix_exponential.cpp
  lyapunov/lyapunov_solver.cpp
  finite_horizon/backward_integration_solver.cpp
  finite_horizon/care_root_tracker.cpp
  finite_horizon/closed_form_riccati_solver.cpp
  finite_horizon/decoupled_closed_form.cpp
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

# The small fixed-size kernels (dense/kernels/, docs/architecture.md section
# "Vector kernels"): a baseline set compiled with the project's flags and, on
# x86-64 with GCC or Clang, an AVX2 + FMA set in its own object, chosen at run
# time by CPUID. Only kernels_avx2_fma.cpp ever sees -mavx2: it includes no
# header, so no public type or inline function is compiled for AVX2.
target_sources(qsddre_solvers PRIVATE dense/kernels/kernel_dispatch.cpp dense/kernels/kernels_baseline.cpp)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$" AND CMAKE_CXX_COMPILER_ID MATCHES "^(GNU|Clang)$")
  add_library(qsddre_kernels_avx2_fma OBJECT dense/kernels/kernels_avx2_fma.cpp)
  target_include_directories(qsddre_kernels_avx2_fma PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(qsddre_kernels_avx2_fma PRIVATE qsddre_warnings)
  # -ffp-contract=fast: fused multiply-adds also under -std=c++20 (ISO mode).
  target_compile_options(qsddre_kernels_avx2_fma PRIVATE -mavx2 -mfma -ffp-contract=fast $<$<CONFIG:Release>:-O3>)
  target_sources(qsddre_solvers PRIVATE $<TARGET_OBJECTS:qsddre_kernels_avx2_fma>)
  set_source_files_properties(dense/kernels/kernel_dispatch.cpp TARGET_DIRECTORY qsddre_solvers
    PROPERTIES COMPILE_DEFINITIONS QSDDRE_HAVE_AVX2_FMA_KERNELS=1)
endif()
