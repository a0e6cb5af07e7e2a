# The reproduction's own machinery: the report filler, the driver's argument
# handling, and the committed numbers of papers/nekoo2022 measured by this build.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME fill_report COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/test_fill_report.py)
  if(QSDDRE_BUILD_EXPERIMENTS)
    add_test(NAME committed_numbers_nekoo2022
      COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_committed_numbers.py
        --bin $<TARGET_FILE_DIR:regulation>)
    set_tests_properties(committed_numbers_nekoo2022 PROPERTIES TIMEOUT 1200)
    add_test(NAME scenario_dependent_columns
      COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/test_scenario_columns.py
        --bin $<TARGET_FILE_DIR:regulation>)
  endif()
endif()
add_test(NAME driver_arguments COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_driver_arguments.sh ${PROJECT_SOURCE_DIR}/qsddre)
