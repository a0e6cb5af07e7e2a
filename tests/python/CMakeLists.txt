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

# SciPy as the third CAREX peer (scripts/carex_scipy.py): the CARE driver
# within 10x of the best of SB02MD, SB02OD and SciPy on >= 90 % of the CAREX
# examples with a reference (n <= 100: carex_table --quick), every other one a
# failure status.
if(QSDDRE_BUILD_PYTHON AND QSDDRE_BUILD_EXPERIMENTS)
  set(_carex_dir ${CMAKE_CURRENT_BINARY_DIR}/carex_scipy_peer)
  add_test(NAME carex_scipy_peer
    COMMAND sh -c "\"$0\" --quick --force --out \"$1/carex_table\" >/dev/null && \"$2\" \"$3\" --carex \"$1/carex_table\" --out \"$1/carex_scipy\" --check"
      $<TARGET_FILE:carex_table> ${_carex_dir} ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/carex_scipy.py)
  set_tests_properties(carex_scipy_peer PROPERTIES TIMEOUT 600)
endif()
