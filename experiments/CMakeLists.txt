# qsddre::experiments: scenarios, closed-loop runner, metrics, writers, and
# one small main() per experiment binary. Depends on models (and so solvers).
add_library(qsddre_experiments STATIC)
add_library(qsddre::experiments ALIAS qsddre_experiments)
set_target_properties(qsddre_experiments PROPERTIES EXPORT_NAME experiments OUTPUT_NAME qsddre_experiments)
target_link_libraries(qsddre_experiments PUBLIC qsddre_models PRIVATE $<BUILD_INTERFACE:qsddre_warnings>)

add_subdirectory(core)
add_subdirectory(monte_carlo)
add_subdirectory(study)
if(QSDDRE_BUILD_EXPERIMENTS)
  add_subdirectory(apps)
endif()
