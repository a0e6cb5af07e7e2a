# Fuzz entry points (README.md here), shared by
#  - the libFuzzer targets fuzz_<name> (QSDDRE_BUILD_FUZZERS=ON, clang; the
#    `fuzz` preset; run by `./qsddre fuzz [SECONDS]`), and
#  - the replay tests fuzz_replay_<name> (every preset with tests): the seed
#    corpora corpus/<name>/ and the fuzzers' findings regressions/<name>/.
add_library(qsddre_fuzz_entry_points STATIC
  fuzz_require.cpp fuzz_matrix_file.cpp fuzz_scenario.cpp fuzz_campaign.cpp fuzz_riccati.cpp
  fuzz_array_conversion.cpp)
target_include_directories(qsddre_fuzz_entry_points PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(qsddre_fuzz_entry_points PRIVATE qsddre_warnings PUBLIC qsddre_python_converters)
if(QSDDRE_BUILD_TESTS)
  target_link_libraries(qsddre_fuzz_entry_points PUBLIC qsddre::solvers qsddre::experiments)
else()
  # Fuzz-only build (clang + ASan is slow to compile): just the parsers under
  # test from qsddre::experiments, not its ~30 other sources.
  get_target_property(_experiments_sources qsddre_experiments SOURCES)
  list(FILTER _experiments_sources INCLUDE REGEX "experiments/(core/matrix_file|core/scenario|core/readings|core/json_node|monte_carlo/campaign)\\.cpp$")
  find_package(nlohmann_json 3 REQUIRED)
  target_sources(qsddre_fuzz_entry_points PRIVATE ${_experiments_sources})
  target_link_libraries(qsddre_fuzz_entry_points PUBLIC qsddre::solvers qsddre::models nlohmann_json::nlohmann_json)
endif()

set(QSDDRE_FUZZ_TARGETS matrix_file scenario campaign riccati array_conversion)

if(QSDDRE_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "QSDDRE_BUILD_FUZZERS needs clang (libFuzzer); use the `fuzz` preset")
  endif()
  foreach(target IN LISTS QSDDRE_FUZZ_TARGETS)
    add_executable(fuzz_${target} libfuzzer_adapter.cpp)
    target_compile_definitions(fuzz_${target} PRIVATE QSDDRE_FUZZ_ENTRY=fuzz_${target})
    target_link_libraries(fuzz_${target} PRIVATE qsddre_fuzz_entry_points qsddre_warnings)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()

if(QSDDRE_BUILD_TESTS)
  add_executable(replay_fuzz_inputs replay_regressions.cpp)
  target_link_libraries(replay_fuzz_inputs PRIVATE qsddre_fuzz_entry_points qsddre_warnings)
  foreach(target IN LISTS QSDDRE_FUZZ_TARGETS)
    add_test(NAME fuzz_replay_${target}
      COMMAND replay_fuzz_inputs ${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target}
        ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
    # The closing line proves every input ran: a library that calls exit()
    # (LAPACK's xerbla does) would otherwise end the replay early with status 0.
    set_tests_properties(fuzz_replay_${target} PROPERTIES TIMEOUT 300
      PASS_REGULAR_EXPRESSION "every property held")
    # Findings in code being rewritten by its owner (known/README.md): kept
    # visible as a disabled test until fixed, then moved to regressions/.
    if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/known/${target})
      add_test(NAME fuzz_known_${target} COMMAND replay_fuzz_inputs ${target} ${CMAKE_CURRENT_SOURCE_DIR}/known/${target})
      set_tests_properties(fuzz_known_${target} PROPERTIES DISABLED TRUE TIMEOUT 300)
    endif()
  endforeach()
endif()
