find_package(GTest REQUIRED)
include(GoogleTest)

# qsddre_add_test(NAME SOURCES... [LIBS ...]): one GoogleTest binary, its
# cases discovered into CTest.
# PLUGINS: the suite's main() loads QSDDRE_PLUGIN_PATH's plugins before the
# tests are registered, so suites over registry names cover their entries too.
function(qsddre_add_test name)
  cmake_parse_arguments(ARG "PLUGINS" "" "SOURCES;LIBS" ${ARGN})
  if(ARG_PLUGINS)
    add_executable(${name} ${ARG_SOURCES} ${PROJECT_SOURCE_DIR}/tests/common/plugin_test_main.cpp)
    target_link_libraries(${name} PRIVATE ${ARG_LIBS} qsddre_warnings GTest::gtest)
    qsddre_accept_plugins(${name})
  else()
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE ${ARG_LIBS} qsddre_warnings GTest::gtest_main)
  endif()
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

add_subdirectory(solvers)
add_subdirectory(models)
add_subdirectory(experiments)
add_subdirectory(study)
add_subdirectory(fuzz)
add_subdirectory(reproduce)
add_subdirectory(campaigns)
add_subdirectory(python)

# The installed package is usable from an outside CMake project
# (tests/consumer): install into the build tree, configure, build and run.
# The outside projects get this build's compiler and flags, the build type's
# included (CMake's own RelWithDebInfo default, -O2 -g, made the sanitize
# preset's plugin build the slowest test; a sanitized library links only with
# its own compiler's sanitizer runtime).
string(TOUPPER "${CMAKE_BUILD_TYPE}" QSDDRE_BUILD_TYPE_UPPER)
set(QSDDRE_CONFIG_CXX_FLAGS "${CMAKE_CXX_FLAGS_${QSDDRE_BUILD_TYPE_UPPER}}")
add_test(NAME consumer_package
  COMMAND ${CMAKE_COMMAND}
    -DQSDDRE_BINARY_DIR=${PROJECT_BINARY_DIR}
    -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DCONSUMER_BINARY_DIR=${PROJECT_BINARY_DIR}/consumer
    -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DCXX_FLAGS=${CMAKE_CXX_FLAGS}
    "-DCXX_FLAGS_CONFIG=${QSDDRE_CONFIG_CXX_FLAGS}"
    -DLINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}
    "-DPYTHON_EXECUTABLE=$<$<BOOL:${QSDDRE_BUILD_PYTHON}>:${Python3_EXECUTABLE}>"
    -DPYTHON_INSTALL_DIR=${QSDDRE_PYTHON_INSTALL_DIR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)
set_tests_properties(consumer_package PROPERTIES TIMEOUT 600)

add_test(NAME readme_example COMMAND ${CMAKE_COMMAND} -DREADME=${PROJECT_SOURCE_DIR}/README.md
  -DCONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer/consumer.cpp -P ${CMAKE_CURRENT_SOURCE_DIR}/readme_example.cmake)

# A plugin (tests/plugin: a Riccati solver, an integrator and a controller in
# one shared library) built against the installed package, run by the
# installed experiment binaries with --plugin.
if(QSDDRE_BUILD_EXPERIMENTS)
  add_test(NAME plugin_package
    COMMAND ${CMAKE_COMMAND}
      -DQSDDRE_BINARY_DIR=${PROJECT_BINARY_DIR}
      -DPLUGIN_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/plugin
      -DPLUGIN_BINARY_DIR=${PROJECT_BINARY_DIR}/plugin
      -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
      -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
      -DCXX_FLAGS=${CMAKE_CXX_FLAGS}
      "-DCXX_FLAGS_CONFIG=${QSDDRE_CONFIG_CXX_FLAGS}"
      -DLINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/plugin/run_plugin_test.cmake)
  set_tests_properties(plugin_package PROPERTIES TIMEOUT 900)
endif()

# Every class of bad input, run against the experiment binaries: exit 2, a
# message naming the problem, nothing written; tests/BAD_INPUT.md must be the
# table this run produces (tests/bad_input/bad_input_table.py --write regenerates it).
find_package(Python3 COMPONENTS Interpreter)
# No include cycle between folders (docs/architecture.md draws the layers).
if(Python3_Interpreter_FOUND)
  add_test(NAME folder_include_cycles
    COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/folder_includes.py ${PROJECT_SOURCE_DIR})
endif()
if(QSDDRE_BUILD_EXPERIMENTS AND Python3_Interpreter_FOUND)
  add_test(NAME bad_input_table
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/bad_input/bad_input_table.py
      --bin $<TARGET_FILE_DIR:regulation> --check ${CMAKE_CURRENT_SOURCE_DIR}/BAD_INPUT.md)
  set_tests_properties(bad_input_table PROPERTIES TIMEOUT 600)
endif()
