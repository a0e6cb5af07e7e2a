find_package(benchmark REQUIRED)

# qsddre_add_bench(NAME SOURCES... [LIBS ...]): one Google Benchmark binary in
# build/<preset>/bin, run by `./qsddre bench` (see bench/README.md).
# bench_main.cpp: main() with counters in plain scientific notation.
add_library(qsddre_bench_main OBJECT bench_main.cpp)
target_link_libraries(qsddre_bench_main PRIVATE benchmark::benchmark qsddre_warnings)
function(qsddre_add_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES} $<TARGET_OBJECTS:qsddre_bench_main>)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} qsddre_warnings benchmark::benchmark)
endfunction()

qsddre_add_bench(bench_core SOURCES bench_core.cpp LIBS qsddre::experiments)
qsddre_add_bench(bench_plant SOURCES bench_plant.cpp LIBS qsddre::experiments)

# Riccati building blocks and registered solvers, with SLICOT (SB02MD, SB03MD,
# and the peers' whole finite-horizon step: SB02MD + SB03MD + MB05OD) on the
# same inputs for the ratio (bench/README.md).
find_library(QSDDRE_BENCH_SLICOT_LIBRARY NAMES libslicot.a slicot REQUIRED)
find_package(BLAS REQUIRED)
qsddre_add_bench(bench_riccati_core SOURCES bench_riccati_core.cpp bench_riccati_peer_step.cpp
  LIBS qsddre_test_support ${QSDDRE_BENCH_SLICOT_LIBRARY} ${LAPACK_LIBRARIES} ${BLAS_LIBRARIES} gfortran)
qsddre_add_bench(bench_integrators SOURCES bench_integrators.cpp LIBS qsddre_test_support)
qsddre_add_bench(bench_matrix_exponential SOURCES bench_matrix_exponential.cpp LIBS qsddre_test_support)
# A measured lead: the doubling algorithm for both CARE roots against the sign function.
qsddre_add_bench(bench_care_doubling SOURCES bench_care_doubling.cpp LIBS qsddre_test_support)
qsddre_add_bench(bench_controllers SOURCES bench_controllers.cpp LIBS qsddre::experiments)
qsddre_add_bench(bench_campaign SOURCES bench_campaign.cpp LIBS qsddre::experiments)
