# The runtime-dispatched kernel sets (solvers/riccati/dense/kernels) and the
# ABI rules they keep.
qsddre_add_test(test_vector_kernels SOURCES test_vector_kernels.cpp LIBS qsddre_test_support)

if(TARGET qsddre_kernels_avx2_fma)
  # The AVX2 object defines its six entry points and nothing else.
  add_test(NAME kernel_symbols_avx2_fma
    COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} "-DOBJECTS=$<TARGET_OBJECTS:qsddre_kernels_avx2_fma>"
      -DNAMESPACE=qsddre::riccati::kernels::avx2_fma:: -DEXPECTED_ENTRY_POINTS=8
      -P ${CMAKE_CURRENT_SOURCE_DIR}/check_kernel_symbols.cmake)
  # ... and the check can fail: an object with a weak symbol and a stray global.
  add_library(qsddre_leaky_kernel_fixture OBJECT leaky_kernel_fixture.cpp)
  target_compile_options(qsddre_leaky_kernel_fixture PRIVATE -mavx2 -mfma)
  add_test(NAME kernel_symbols_reject_leaks
    COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} "-DOBJECTS=$<TARGET_OBJECTS:qsddre_leaky_kernel_fixture>"
      -DNAMESPACE=qsddre::riccati::kernels::avx2_fma:: -DEXPECTED_ENTRY_POINTS=1
      "-DEXPECT_REJECTED=twice\\(double\\);leaked_pointer"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/check_kernel_symbols.cmake)

  # The public types' layout with the project's flags and with -mavx2 -mfma.
  foreach(variant baseline avx2)
    add_executable(abi_layout_probe_${variant} abi_layout_probe.cpp)
    target_link_libraries(abi_layout_probe_${variant} PRIVATE qsddre_headers)
  endforeach()
  target_compile_options(abi_layout_probe_avx2 PRIVATE -mavx2 -mfma)
  add_test(NAME abi_layout_avx2
    COMMAND ${CMAKE_COMMAND} -DBASELINE=$<TARGET_FILE:abi_layout_probe_baseline>
      -DAVX2=$<TARGET_FILE:abi_layout_probe_avx2> -P ${CMAKE_CURRENT_SOURCE_DIR}/check_abi_layout.cmake)
  set_tests_properties(abi_layout_avx2 PROPERTIES SKIP_REGULAR_EXPRESSION "SKIP: ")
endif()
