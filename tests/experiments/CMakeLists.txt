qsddre_add_test(test_output SOURCES test_output.cpp LIBS qsddre::experiments)
qsddre_add_test(test_output_ownership SOURCES test_output_ownership.cpp LIBS qsddre::experiments)
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(test_output_ownership PRIVATE nlohmann_json::nlohmann_json)
qsddre_add_test(test_metrics SOURCES test_metrics.cpp LIBS qsddre::experiments)
qsddre_add_test(test_scenario SOURCES test_scenario.cpp LIBS qsddre::experiments)
qsddre_add_test(test_closed_loop_runner SOURCES test_closed_loop_runner.cpp LIBS qsddre::experiments)
# It interposes malloc, which ASan owns: release and debug builds only.
if(NOT QSDDRE_SANITIZE)
  qsddre_add_test(test_runner_allocations SOURCES test_runner_allocations.cpp LIBS qsddre::experiments)
endif()
qsddre_add_test(test_sddre_closed_loop SOURCES test_sddre_closed_loop.cpp LIBS qsddre::experiments)
qsddre_add_test(test_matrix_file SOURCES test_matrix_file.cpp LIBS qsddre::experiments)
if(TARGET riccati_solve)
  qsddre_add_test(test_riccati_solve_cli SOURCES test_riccati_solve_cli.cpp LIBS qsddre::experiments)
  target_compile_definitions(test_riccati_solve_cli PRIVATE QSDDRE_RICCATI_SOLVE="$<TARGET_FILE:riccati_solve>")
  add_dependencies(test_riccati_solve_cli riccati_solve)
endif()
qsddre_add_test(test_regulation_answer_file SOURCES test_regulation_answer_file.cpp LIBS qsddre::experiments)
target_compile_definitions(test_regulation_answer_file PRIVATE QSDDRE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

# Experiment binaries reject malformed input with exit code 2 and write nothing.
if(QSDDRE_BUILD_EXPERIMENTS)
  foreach(bad missing_key wrong_type non_finite negative_tf unknown_controller unknown_solver unknown_integrator)
    add_test(NAME regulation_rejects_${bad}
      COMMAND ${CMAKE_COMMAND} -DBINARY=$<TARGET_FILE:regulation> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli_${bad}
        "-DARGS=--scenario;${CMAKE_CURRENT_SOURCE_DIR}/data/bad_${bad}.json"
        -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_bad_input.cmake)
  endforeach()
  add_test(NAME regulation_rejects_unknown_option_value
    COMMAND ${CMAKE_COMMAND} -DBINARY=$<TARGET_FILE:regulation> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli_solver
      "-DARGS=--solver;no-such-solver" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_bad_input.cmake)
  add_test(NAME cobra_rejects_unknown_flag
    COMMAND ${CMAKE_COMMAND} -DBINARY=$<TARGET_FILE:cobra> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli_flag
      "-DARGS=--no-such-flag" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_bad_input.cmake)
endif()
qsddre_add_test(test_fault_injection SOURCES test_fault_injection.cpp LIBS qsddre_test_support)
qsddre_add_test(test_campaign SOURCES test_campaign.cpp LIBS qsddre::experiments)
if(TARGET monte_carlo)
  qsddre_add_test(test_monte_carlo_cli SOURCES test_monte_carlo_cli.cpp LIBS qsddre::experiments)
  target_compile_definitions(test_monte_carlo_cli PRIVATE QSDDRE_MONTE_CARLO="$<TARGET_FILE:monte_carlo>"
    QSDDRE_CAMPAIGN_DIR="${PROJECT_SOURCE_DIR}/experiments/campaigns")
  add_dependencies(test_monte_carlo_cli monte_carlo)
  qsddre_add_test(test_monte_carlo_process SOURCES test_monte_carlo_process.cpp LIBS util)
  target_compile_definitions(test_monte_carlo_process PRIVATE QSDDRE_MONTE_CARLO="$<TARGET_FILE:monte_carlo>")
  add_dependencies(test_monte_carlo_process monte_carlo)
endif()
