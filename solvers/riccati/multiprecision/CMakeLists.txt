# qsddre_multiprecision: the MPFR Riccati oracle (riccati_oracle.hpp). Linked
# only by the tests and the solver study, so the product library
# (qsddre_solvers) does not depend on MPFR. Not installed.
find_path(MPREAL_INCLUDE_DIR mpreal.h REQUIRED)
find_library(MPFR_LIBRARY mpfr REQUIRED)
find_library(GMP_LIBRARY gmp REQUIRED)
add_library(qsddre_multiprecision STATIC EXCLUDE_FROM_ALL mp_matrix.cpp riccati_oracle.cpp)
target_include_directories(qsddre_multiprecision PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(qsddre_multiprecision SYSTEM PUBLIC ${MPREAL_INCLUDE_DIR})
target_link_libraries(qsddre_multiprecision PUBLIC qsddre_solvers ${MPFR_LIBRARY} ${GMP_LIBRARY}
  PRIVATE qsddre_warnings)
