# The README's solver example must be tests/consumer/consumer.cpp's code
# between README-EXAMPLE-BEGIN and README-EXAMPLE-END (which consumer_package
# compiles and runs). Inputs: README, CONSUMER_SOURCE.
file(READ ${README} readme)
file(READ ${CONSUMER_SOURCE} source)
string(REGEX MATCH "// README-EXAMPLE-BEGIN[^\n]*\n(.*)// README-EXAMPLE-END" _ "${source}")
set(block "${CMAKE_MATCH_1}")
if(block STREQUAL "")
  message(FATAL_ERROR "${CONSUMER_SOURCE}: no README-EXAMPLE-BEGIN ... README-EXAMPLE-END block")
endif()
string(FIND "${readme}" "```cpp\n${block}```" at)
if(at EQUAL -1)
  message(FATAL_ERROR "README.md's solver example differs from ${CONSUMER_SOURCE}'s README-EXAMPLE block; "
    "paste the block into README.md (between ```cpp and ```):\n${block}")
endif()
