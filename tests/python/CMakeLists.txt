# The Python binding layer: its converters in C++ (every preset, sanitizers
# included) and, when the extension is built, the pytest suite of
# python/tests (needs the experiment binaries for the agreement tests).
qsddre_add_test(test_array_conversion SOURCES test_array_conversion.cpp LIBS qsddre_python_converters)

if(QSDDRE_BUILD_PYTHON AND QSDDRE_BUILD_EXPERIMENTS)
  add_test(NAME python_pytest
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/python/tests)
  set_tests_properties(python_pytest PROPERTIES TIMEOUT 900
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;QSDDRE_BIN_DIR=${CMAKE_RUNTIME_OUTPUT_DIRECTORY};MPLBACKEND=Agg")
endif()
