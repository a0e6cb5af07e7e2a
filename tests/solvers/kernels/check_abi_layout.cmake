# The layout of the public types (abi_layout_probe.cpp) is the same in a TU
# built with the project's flags and in one built with -mavx2 -mfma. Run:
# cmake -DBASELINE=probe -DAVX2=probe_avx2 -P check_abi_layout.cmake
execute_process(COMMAND ${BASELINE} --cpu-runs-avx2-fma OUTPUT_VARIABLE cpu OUTPUT_STRIP_TRAILING_WHITESPACE
  RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "${BASELINE} failed (${rc})")
endif()
if(NOT cpu STREQUAL "yes")
  message("SKIP: this CPU cannot run the -mavx2 -mfma probe")
  return()
endif()
execute_process(COMMAND ${BASELINE} OUTPUT_VARIABLE baseline RESULT_VARIABLE rc1)
execute_process(COMMAND ${AVX2} OUTPUT_VARIABLE avx2 RESULT_VARIABLE rc2)
if(rc1 OR rc2)
  message(FATAL_ERROR "a layout probe failed (${rc1}, ${rc2})")
endif()
string(REGEX MATCHALL "\n" lines "${baseline}")
list(LENGTH lines count)
if(count LESS 10)
  message(FATAL_ERROR "the baseline probe printed ${count} types:\n${baseline}")
endif()
if(NOT baseline STREQUAL avx2)
  message(FATAL_ERROR "public type layouts differ between the project's flags and -mavx2 -mfma:\n"
    "project flags:\n${baseline}\n-mavx2 -mfma:\n${avx2}")
endif()
message(STATUS "${count} public types, same sizeof and alignof with and without -mavx2 -mfma:\n${baseline}")
