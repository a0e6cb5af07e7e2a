# Installs qsddre from the build tree into a private prefix, then configures,
# builds and runs tests/consumer against it, as an outside project would.
string(TOUPPER "${BUILD_TYPE}" build_type_upper)
set(config_flags)
if(build_type_upper)
  set(config_flags "-DCMAKE_CXX_FLAGS_${build_type_upper}=${CXX_FLAGS_CONFIG}")
endif()
set(prefix ${CONSUMER_BINARY_DIR}/prefix)
file(REMOVE_RECURSE ${CONSUMER_BINARY_DIR})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${QSDDRE_BINARY_DIR} --prefix ${prefix}
  RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "cmake --install failed (${rc})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${CONSUMER_SOURCE_DIR} -B ${CONSUMER_BINARY_DIR}/build
  -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=${BUILD_TYPE} -DCMAKE_CXX_COMPILER=${CXX_COMPILER}
  "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}" ${config_flags} "-DCMAKE_EXE_LINKER_FLAGS=${LINKER_FLAGS}"
  RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "configuring the consumer project failed (${rc})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${CONSUMER_BINARY_DIR}/build --parallel 2 RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "building the consumer project failed (${rc})")
endif()
execute_process(COMMAND ${CONSUMER_BINARY_DIR}/build/consumer RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "the consumer program failed (${rc})")
endif()
# The installed Python package (when built): importable from the prefix alone
# and working (a CARE with the analytic root [[sqrt 3, 1], [1, sqrt 3]]).
if(PYTHON_EXECUTABLE)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${prefix}/${PYTHON_INSTALL_DIR} PYTHONDONTWRITEBYTECODE=1
    ${PYTHON_EXECUTABLE} -c "import qsddre, numpy as np; assert qsddre.__file__.startswith('${prefix}'), qsddre.__file__; X, _ = qsddre.riccati.care([[0, 1], [0, 0]], [[0], [1]], np.eye(2), [[1]]); assert abs(X[0, 0] - 3 ** 0.5) < 1e-14 and abs(X[0, 1] - 1) < 1e-14, X; print('installed qsddre package:', qsddre.__file__)"
    RESULT_VARIABLE rc)
  if(rc)
    message(FATAL_ERROR "the installed Python package failed (${rc})")
  endif()
endif()
