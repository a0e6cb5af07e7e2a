# The reproduction's own machinery: the report filler, the driver's argument
# handling, and the committed numbers of papers/nekoo2022 and of the CI-sized
# part of papers/solver-study measured by this build (which experiments, and
# why: check_committed_numbers.py's header).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME fill_report COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/test_fill_report.py)
  if(QSDDRE_BUILD_EXPERIMENTS)
    add_test(NAME committed_numbers_nekoo2022
      COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_committed_numbers.py
        --bin $<TARGET_FILE_DIR:regulation>)
    set_tests_properties(committed_numbers_nekoo2022 PROPERTIES TIMEOUT 1200)
    add_test(NAME committed_numbers_solver_study
      COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_committed_numbers.py
        --bin $<TARGET_FILE_DIR:integrator_study> --report papers/solver-study/README.md
        --experiments integrator_study)
    set_tests_properties(committed_numbers_solver_study PROPERTIES TIMEOUT 900)
    # carex_table's n = 421 example: tens of seconds in release, many minutes under the sanitizers.
    if(CMAKE_BUILD_TYPE STREQUAL "Release")
      add_test(NAME committed_numbers_solver_study_carex
        COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_committed_numbers.py
          --bin $<TARGET_FILE_DIR:carex_table> --report papers/solver-study/README.md
          --experiments carex_table,carex_scipy)
      set_tests_properties(committed_numbers_solver_study_carex PROPERTIES TIMEOUT 900)
    endif()
    add_test(NAME scenario_dependent_columns
      COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/test_scenario_columns.py
        --bin $<TARGET_FILE_DIR:regulation>)
  endif()
endif()
add_test(NAME driver_arguments COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_driver_arguments.sh ${PROJECT_SOURCE_DIR}/qsddre)
