# Writes OUTPUT = `#define QSDDRE_GIT_REVISION "<git describe --always --dirty>"`
# at every build (target qsddre_git_revision), rewriting the file only when
# the revision changed, so provenance.json names the commit a binary was
# built from, not the one CMake was configured at.
# cmake -DSOURCE_DIR=... -DOUTPUT=... -P git_revision.cmake
find_package(Git QUIET)
set(revision "unknown")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty
    WORKING_DIRECTORY ${SOURCE_DIR} OUTPUT_VARIABLE described RESULT_VARIABLE status
    OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(status EQUAL 0 AND NOT described STREQUAL "")
    set(revision "${described}")
  endif()
endif()
set(content "#define QSDDRE_GIT_REVISION \"${revision}\"\n")
set(previous "")
if(EXISTS "${OUTPUT}")
  file(READ "${OUTPUT}" previous)
endif()
if(NOT previous STREQUAL content)
  file(WRITE "${OUTPUT}" "${content}")
endif()
