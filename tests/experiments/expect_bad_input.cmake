# Runs BINARY --out OUT ARGS and requires exit code 2, a message on stderr
# and no output directory (a rejected run writes nothing).
file(REMOVE_RECURSE "${OUT}")
execute_process(COMMAND "${BINARY}" --out "${OUT}" ${ARGS} RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_VARIABLE out)
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "expected exit code 2, got ${rc}\nstderr: ${err}")
endif()
if(err STREQUAL "")
  message(FATAL_ERROR "expected an error message on stderr")
endif()
if(EXISTS "${OUT}")
  message(FATAL_ERROR "rejected run wrote ${OUT}")
endif()
message(STATUS "rejected as expected: ${err}")
