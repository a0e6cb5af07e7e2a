# Python bindings (python/README.md).
#
# qsddre_python_converters: the numpy -> Eigen checks, free of Python, so that
# every preset (sanitize and fuzz included) unit-tests and fuzzes them.
# _qsddre: the pybind11 extension, with the pure-Python package python/qsddre/
# copied beside it into <build>/python/qsddre (PYTHONPATH=<build>/python).
add_library(qsddre_python_converters STATIC converters/array_conversion.cpp)
target_include_directories(qsddre_python_converters PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(qsddre_python_converters PUBLIC Eigen3::Eigen PRIVATE qsddre_warnings)

if(NOT QSDDRE_BUILD_PYTHON)
  return()
endif()

find_package(pybind11 2.6 CONFIG REQUIRED)  # Debian pybind11-dev; uses the Python3 found at the top level

set(QSDDRE_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/qsddre)
pybind11_add_module(_qsddre MODULE NO_EXTRAS
  src/module.cpp
  src/numpy_arrays.cpp
  src/riccati_names.cpp
  src/python_solver.cpp
  src/riccati_bindings.cpp
  src/plant_bindings.cpp
  src/experiment_bindings.cpp)
target_include_directories(_qsddre PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(_qsddre PRIVATE qsddre_experiments qsddre_python_converters qsddre_warnings)
set_target_properties(_qsddre PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${QSDDRE_PYTHON_PACKAGE_DIR})

file(GLOB _qsddre_python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/qsddre/*.py)
set(_qsddre_python_copies)
foreach(source IN LISTS _qsddre_python_sources)
  get_filename_component(name ${source} NAME)
  add_custom_command(OUTPUT ${QSDDRE_PYTHON_PACKAGE_DIR}/${name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${source} ${QSDDRE_PYTHON_PACKAGE_DIR}/${name}
    DEPENDS ${source} VERBATIM)
  list(APPEND _qsddre_python_copies ${QSDDRE_PYTHON_PACKAGE_DIR}/${name})
endforeach()
add_custom_target(qsddre_python ALL DEPENDS _qsddre ${_qsddre_python_copies})

# Installed where the prefix's python3 looks: lib/python3.X/dist-packages on
# Debian (its python3 puts <prefix>/lib/python3.X/dist-packages on sys.path for
# /usr/local), lib/python3.X/site-packages elsewhere.
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import sysconfig; print('dist-packages' if 'dist-packages' in sysconfig.get_path('purelib') else 'site-packages')"
  OUTPUT_VARIABLE _qsddre_site OUTPUT_STRIP_TRAILING_WHITESPACE)
set(QSDDRE_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/${_qsddre_site}"
  CACHE STRING "Where cmake --install puts the qsddre Python package, relative to the prefix")
install(TARGETS _qsddre LIBRARY DESTINATION ${QSDDRE_PYTHON_INSTALL_DIR}/qsddre)
install(FILES ${_qsddre_python_sources} DESTINATION ${QSDDRE_PYTHON_INSTALL_DIR}/qsddre)
