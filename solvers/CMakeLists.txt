# qsddre::solvers: numerical engines. Knows nothing about quadrotors.
add_library(qsddre_solvers STATIC)
add_library(qsddre::solvers ALIAS qsddre_solvers)
set_target_properties(qsddre_solvers PROPERTIES EXPORT_NAME solvers OUTPUT_NAME qsddre_solvers)
target_link_libraries(qsddre_solvers
  PUBLIC qsddre_headers
  PRIVATE $<BUILD_INTERFACE:qsddre_warnings>
          SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense
          SUNDIALS::sunlinsoldense ${LAPACK_LIBRARIES})
target_compile_features(qsddre_solvers PUBLIC cxx_std_20)
# -O3 for the numerical kernels in Release (after the preset's -O2, so it
# wins): the fixed-size 6 x 6 / 12 x 12 loops of the sign-function CARE and
# Eq. (21) run ~8% faster (A/B pairs, lyapunov-negative orientation warm
# 7.34 / 7.29 -> 6.75 / 6.73 us; bench/README.md). IEEE semantics unchanged (no -ffast-math, no
# FMA at the baseline ISA); it costs ~35 s more build time on 2 cores.
target_compile_options(qsddre_solvers PRIVATE $<$<CONFIG:Release>:-O3>)

add_subdirectory(common)
add_subdirectory(ode)
add_subdirectory(riccati)
