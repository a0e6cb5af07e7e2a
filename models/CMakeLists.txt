# qsddre::models: what is simulated and controlled. Depends on solvers only.
add_library(qsddre_models STATIC)
add_library(qsddre::models ALIAS qsddre_models)
set_target_properties(qsddre_models PROPERTIES EXPORT_NAME models OUTPUT_NAME qsddre_models)
target_link_libraries(qsddre_models PUBLIC qsddre_solvers PRIVATE $<BUILD_INTERFACE:qsddre_warnings>)

add_subdirectory(quadrotor)
add_subdirectory(control)
