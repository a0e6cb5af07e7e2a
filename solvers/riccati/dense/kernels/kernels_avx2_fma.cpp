// The avx2_fma kernel set: small_kernels_body.inc compiled with -mavx2 -mfma (solvers/riccati/CMakeLists.txt).
// Nothing is included outside the namespace, so the object defines only the
// entry points below (checked by tests/solvers/kernels/check_kernel_symbols.cmake).
namespace qsddre::riccati::kernels::avx2_fma {
#include "solvers/riccati/dense/kernels/small_kernels_body.inc"
#include "solvers/riccati/dense/kernels/small_kernels_declarations.inc"
#include "solvers/riccati/dense/kernels/small_kernels_entry_points.inc"
}  // namespace qsddre::riccati::kernels::avx2_fma
