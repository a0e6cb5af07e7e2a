# qsddre::solvers: numerical engines. Knows nothing about quadrotors.
add_library(qsddre_solvers STATIC)
add_library(qsddre::solvers ALIAS qsddre_solvers)
set_target_properties(qsddre_solvers PROPERTIES EXPORT_NAME solvers OUTPUT_NAME qsddre_solvers)
target_include_directories(qsddre_solvers PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/qsddre>)
target_link_libraries(qsddre_solvers
  PUBLIC Eigen3::Eigen
  PRIVATE $<BUILD_INTERFACE:qsddre_warnings>
          SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense
          SUNDIALS::sunlinsoldense ${LAPACK_LIBRARIES})
target_compile_features(qsddre_solvers PUBLIC cxx_std_20)

add_subdirectory(common)
add_subdirectory(ode)
add_subdirectory(riccati)
