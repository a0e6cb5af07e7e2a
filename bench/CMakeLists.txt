find_package(benchmark REQUIRED)

# qsddre_add_bench(NAME SOURCES... [LIBS ...]): one Google Benchmark binary in
# build/<preset>/bin, run by `./qsddre bench` (see bench/README.md).
function(qsddre_add_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} qsddre_warnings benchmark::benchmark benchmark::benchmark_main)
endfunction()

qsddre_add_bench(bench_core SOURCES bench_core.cpp LIBS qsddre::experiments)
qsddre_add_bench(bench_plant SOURCES bench_plant.cpp LIBS qsddre::experiments)
qsddre_add_bench(bench_controllers SOURCES bench_controllers.cpp LIBS qsddre::experiments)
qsddre_add_bench(bench_integrators SOURCES bench_integrators.cpp LIBS qsddre::solvers)
