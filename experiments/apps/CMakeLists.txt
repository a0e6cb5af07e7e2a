# experiment binaries: one small main() each
find_package(CLI11 CONFIG REQUIRED)

# qsddre_add_experiment(NAME SOURCE): one thin experiment binary in
# build/<preset>/bin, installed into <prefix>/bin, accepting --plugin.
function(qsddre_add_experiment name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE qsddre::experiments qsddre_warnings CLI11::CLI11)
  qsddre_accept_plugins(${name})
  install(TARGETS ${name} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endfunction()

qsddre_add_experiment(riccati_accuracy riccati_accuracy.cpp)
target_link_libraries(riccati_accuracy PRIVATE qsddre_multiprecision)  # --stress: the oracle's references
qsddre_add_experiment(regulation regulation.cpp)
qsddre_add_experiment(riccati_solve riccati_solve.cpp)
qsddre_add_experiment(integrator_study integrator_study.cpp)
qsddre_add_experiment(cobra cobra.cpp)
qsddre_add_experiment(ambiguities ambiguities.cpp)
qsddre_add_experiment(closed_loop_matrix closed_loop_matrix.cpp)
qsddre_add_experiment(monte_carlo monte_carlo.cpp)

# carex_table compares with SLICOT (SB02MD, SB02OD, SB02QD, BB01AD), as the tests do.
find_library(QSDDRE_EXPERIMENT_SLICOT_LIBRARY NAMES libslicot.a slicot REQUIRED)
find_package(BLAS REQUIRED)
qsddre_add_experiment(carex_table carex_table.cpp)
target_link_libraries(carex_table PRIVATE ${QSDDRE_EXPERIMENT_SLICOT_LIBRARY} ${LAPACK_LIBRARIES} ${BLAS_LIBRARIES}
  gfortran)
