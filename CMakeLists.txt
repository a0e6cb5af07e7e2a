cmake_minimum_required(VERSION 3.25)
project(qsddre VERSION 0.1.0 LANGUAGES C CXX)

# qsddre: finite-horizon, state-dependent Riccati control toolkit.
# Dependency direction (docs/architecture.md, section 1): experiments -> models -> solvers.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(QSDDRE_WERROR "Treat compiler warnings in project code as errors (CI)" OFF)
option(QSDDRE_BUILD_TESTS "Build the GoogleTest suites" ON)
option(QSDDRE_BUILD_BENCH "Build the Google Benchmark suites" ON)
option(QSDDRE_BUILD_EXPERIMENTS "Build the experiment binaries" ON)
option(QSDDRE_BUILD_FUZZERS "Build the libFuzzer targets (clang; the fuzz preset)" OFF)
option(QSDDRE_SANITIZE "Built with ASan/UBSan (set by the sanitize preset): tests that replace the allocator are skipped" OFF)
option(QSDDRE_BUILD_PYTHON "Build the qsddre Python package (pybind11; on in the release and debug presets)" OFF)
option(QSDDRE_NATIVE "Compile everything for this machine's CPU (-march=native): not portable, and every consumer and plugin must then be built with the same flag (docs/architecture.md, Vector kernels)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS 6.4 REQUIRED COMPONENTS cvode nvecserial sunmatrixdense sunlinsoldense)
find_package(LAPACK REQUIRED)

if(QSDDRE_BUILD_PYTHON AND QSDDRE_SANITIZE)
  # An ASan-instrumented extension cannot be loaded by an uninstrumented
  # python3 (the ASan runtime must come first, which only LD_PRELOAD gives);
  # the binding layer's converters are unit-tested and fuzzed under the
  # sanitizers instead (tests/python, tests/fuzz).
  message(STATUS "qsddre: QSDDRE_BUILD_PYTHON is ignored with QSDDRE_SANITIZE (ASan cannot load into python3)")
  set(QSDDRE_BUILD_PYTHON OFF)
endif()
if(QSDDRE_BUILD_PYTHON)
  # Debian's interpreter (where python3-numpy, python3-pytest live), not
  # whichever python3 is first on PATH (a pyenv shim, a virtualenv), unless
  # the caller names one with -DPython3_EXECUTABLE=...
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the bindings and their tests")
  endif()
  find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module NumPy)
endif()

# Warning flags for project targets only (never for third-party headers,
# which are included as SYSTEM through their imported targets).
add_library(qsddre_warnings INTERFACE)
target_compile_options(qsddre_warnings INTERFACE -Wall -Wextra -Wpedantic
  $<$<BOOL:${QSDDRE_WERROR}>:-Werror>)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# qsddre::headers: the include directories and Eigen, without any library:
# what a plugin compiles against (qsddre_add_plugin, cmake/qsddreConfig.cmake.in).
add_library(qsddre_headers INTERFACE)
add_library(qsddre::headers ALIAS qsddre_headers)
set_target_properties(qsddre_headers PROPERTIES EXPORT_NAME headers)
target_include_directories(qsddre_headers INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/qsddre>)
target_link_libraries(qsddre_headers INTERFACE Eigen3::Eigen)
target_compile_features(qsddre_headers INTERFACE cxx_std_20)
# Eigen aligns fixed-size members to at most 16 bytes whatever the ISA flags
# of the TU (its default follows them: 32 under -mavx2), so a type holding a
# fixed-size Eigen matrix has one layout in the library, its consumers and
# plugins (Eigen's documented use of EIGEN_MAX_ALIGN_BYTES; the
# abi_layout_avx2 test). At the baseline ISA this is Eigen's default: nothing
# changes. Eigen's heap allocator still follows the ISA flags, hence the rule
# of docs/architecture.md, section 6: one set of ISA flags for everything.
target_compile_definitions(qsddre_headers INTERFACE EIGEN_MAX_ALIGN_BYTES=16)
# QSDDRE_NATIVE: -march=native on qsddre::headers, so it reaches every target
# here and, through the installed package, every consumer and plugin (the ABI
# rule: Eigen's alignment, hence the layout of the public types, follows the
# ISA flags; one flag set for everything that shares those types).
if(QSDDRE_NATIVE)
  target_compile_options(qsddre_headers INTERFACE -march=native)
endif()

# qsddre_accept_plugins(TARGET): an executable that loads plugins
# (solvers/common/plugin.hpp: dlopen'd shared libraries that register into its
# registries). It exports its symbols (ENABLE_EXPORTS) and contains every
# object of the three qsddre archives (--whole-archive), whatever a plugin
# calls; plugins link none of them (qsddre_add_plugin), so there is one copy
# of each registry: the executable's.
function(qsddre_accept_plugins target)
  set_target_properties(${target} PROPERTIES ENABLE_EXPORTS ON)
  set(archives)
  foreach(archive qsddre_experiments qsddre_models qsddre_solvers)
    list(APPEND archives $<TARGET_FILE:${archive}>)
  endforeach()
  target_link_options(${target} PRIVATE "LINKER:--whole-archive" ${archives} "LINKER:--no-whole-archive")
  target_link_libraries(${target} PRIVATE qsddre_experiments)
endfunction()

add_subdirectory(solvers)
add_subdirectory(models)
add_subdirectory(experiments)
add_subdirectory(python)

if(QSDDRE_BUILD_TESTS OR QSDDRE_BUILD_BENCH)
  add_subdirectory(tests/support)  # fixtures and test doubles for tests/ and bench/
endif()
if(QSDDRE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)  # includes tests/fuzz (replay of the fuzz regressions)
elseif(QSDDRE_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
if(QSDDRE_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# ---- installation and package export (find_package(qsddre)) ----
install(TARGETS qsddre_headers qsddre_solvers qsddre_models qsddre_experiments qsddre_warnings
  EXPORT qsddreTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY solvers models experiments
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/qsddre
  FILES_MATCHING PATTERN "*.hpp" PATTERN "*.inc")
# What users run: the experiment binaries (experiments/apps), and next to
# them the scenario and campaign files they read (<prefix>/share/qsddre/,
# found relative to the installed binary) and the docs.
install(DIRECTORY experiments/scenarios experiments/campaigns DESTINATION ${CMAKE_INSTALL_DATADIR}/qsddre)
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES solvers/riccati/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR} RENAME riccati_solver_contract.md)
install(EXPORT qsddreTargets NAMESPACE qsddre:: FILE qsddreTargets.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/qsddre)
configure_package_config_file(cmake/qsddreConfig.cmake.in
  ${PROJECT_BINARY_DIR}/qsddreConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/qsddre
  PATH_VARS CMAKE_INSTALL_BINDIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/qsddreConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/qsddreConfig.cmake
  ${PROJECT_BINARY_DIR}/qsddreConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/qsddre)
