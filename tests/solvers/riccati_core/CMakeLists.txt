# Riccati building blocks (CARE, Lyapunov, exponential) and the suite every
# registered finite-horizon solver inherits.
qsddre_add_test(test_riccati_care SOURCES test_care.cpp test_care_decoupling.cpp test_lyapunov_expm.cpp test_small_inverse.cpp test_small_least_squares.cpp LIBS qsddre_test_support)
qsddre_add_test(test_matrix_exponential SOURCES test_matrix_exponential.cpp LIBS qsddre_test_support)
qsddre_add_test(test_riccati_registry SOURCES test_solver_registry.cpp LIBS qsddre_test_support)
qsddre_add_test(test_riccati_solvers PLUGINS SOURCES test_finite_horizon_suite.cpp test_closed_form.cpp test_kernel_status.cpp LIBS qsddre_test_support)
# The generic checks for an outside solver: QSDDRE_PLUGIN_PATH=libmine.so qsddre_solver_checks
# (solvers/riccati/README.md). OPTIONAL: a tree built only in part still installs.
install(PROGRAMS $<TARGET_FILE:test_riccati_solvers> DESTINATION ${CMAKE_INSTALL_BINDIR} RENAME qsddre_solver_checks
  OPTIONAL)

# SLICOT is a test-only dependency (Fortran static library).
find_library(QSDDRE_SLICOT_LIBRARY NAMES libslicot.a slicot REQUIRED)
find_package(BLAS REQUIRED)
qsddre_add_test(test_riccati_slicot SOURCES test_slicot.cpp test_care_driver.cpp test_slicot_step.cpp
  LIBS qsddre_test_support ${QSDDRE_SLICOT_LIBRARY} ${LAPACK_LIBRARIES} ${BLAS_LIBRARIES} gfortran)
qsddre_add_test(test_care_reference_oracle SOURCES test_care_reference_oracle.cpp
  LIBS qsddre_test_support qsddre_multiprecision ${QSDDRE_SLICOT_LIBRARY} ${LAPACK_LIBRARIES} ${BLAS_LIBRARIES} gfortran)
# The closed forms group by group, and the chord warm start of the sign
# function, against the multiprecision oracle.
qsddre_add_test(test_decoupled_closed_form SOURCES test_decoupled_closed_form.cpp
  LIBS qsddre_test_support qsddre_multiprecision)
qsddre_add_test(test_chord_care_roots SOURCES test_chord_care_roots.cpp
  LIBS qsddre_test_support qsddre_multiprecision)
