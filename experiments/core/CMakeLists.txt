# Source-file properties are directory-scoped: TARGET_DIRECTORY makes them
# reach the qsddre_experiments target, which is created one directory up.
# The git revision is read at build time (git_revision.cmake), not at
# configure time: a configured tree outlives many commits.
set(_qsddre_revision_header ${CMAKE_CURRENT_BINARY_DIR}/generated/qsddre_git_revision.h)
add_custom_target(qsddre_git_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${_qsddre_revision_header}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/git_revision.cmake
  BYPRODUCTS ${_qsddre_revision_header}
  COMMENT "git revision for provenance.json" VERBATIM)
add_dependencies(qsddre_experiments qsddre_git_revision)
target_include_directories(qsddre_experiments PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
string(TOUPPER "${CMAKE_BUILD_TYPE}" _qsddre_bt)
set_source_files_properties(provenance.cpp TARGET_DIRECTORY qsddre_experiments PROPERTIES COMPILE_DEFINITIONS
  "QSDDRE_BUILD_TYPE=\"${CMAKE_BUILD_TYPE}\";QSDDRE_CXX_FLAGS=\"${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_qsddre_bt}}\"")

find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
# header-only; needed only to build the library, not by its users
target_link_libraries(qsddre_experiments PRIVATE
  $<BUILD_INTERFACE:nlohmann_json::nlohmann_json> $<BUILD_INTERFACE:CLI11::CLI11>)
set_source_files_properties(scenario.cpp TARGET_DIRECTORY qsddre_experiments PROPERTIES COMPILE_DEFINITIONS
  "QSDDRE_SCENARIO_DIR=\"${PROJECT_SOURCE_DIR}/experiments/scenarios\"")

target_sources(qsddre_experiments PRIVATE
  closed_loop_runner.cpp
  command_line.cpp
  experiment_cli.cpp
  flight.cpp
  json_node.cpp
  experiment_output.cpp
  matrix_file.cpp
  metrics.cpp
  output_files.cpp
  plugin_arguments.cpp
  plots.cpp
  provenance.cpp
  readings.cpp
  scenario.cpp
  table.cpp
  time_series.cpp)
