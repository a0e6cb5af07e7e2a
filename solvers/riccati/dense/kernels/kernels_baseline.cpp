// The baseline kernel set: small_kernels_body.inc compiled with the project's flags.
// Nothing is included outside the namespace, so the object defines only the
// entry points below (checked by tests/solvers/kernels/check_kernel_symbols.cmake).
namespace qsddre::riccati::kernels::baseline {
#include "solvers/riccati/dense/kernels/small_kernels_body.inc"
#include "solvers/riccati/dense/kernels/small_kernels_declarations.inc"
#include "solvers/riccati/dense/kernels/small_kernels_entry_points.inc"
}  // namespace qsddre::riccati::kernels::baseline
