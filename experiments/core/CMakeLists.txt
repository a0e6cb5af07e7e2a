find_package(Git QUIET)
set(QSDDRE_GIT_REVISION "unknown")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE QSDDRE_GIT_REVISION
    OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
endif()
string(TOUPPER "${CMAKE_BUILD_TYPE}" _qsddre_bt)
set_source_files_properties(provenance.cpp PROPERTIES COMPILE_DEFINITIONS
  "QSDDRE_GIT_REVISION=\"${QSDDRE_GIT_REVISION}\";QSDDRE_BUILD_TYPE=\"${CMAKE_BUILD_TYPE}\";QSDDRE_CXX_FLAGS=\"${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_qsddre_bt}}\"")

target_sources(qsddre_experiments PRIVATE
  output_files.cpp
  provenance.cpp
  table.cpp)
