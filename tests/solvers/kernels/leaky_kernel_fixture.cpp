// A kernel object that breaks both rules check_kernel_symbols.cmake enforces
// (an inline function emitted as a weak symbol, a global outside the kernel
// namespace): the check must reject it (the kernel_symbols_reject_leaks test).
inline double twice(double x) {
  return 2.0 * x;
}
double (*leaked_pointer)(double) = &twice;

namespace qsddre::riccati::kernels::avx2_fma {
double entry_point(double x) {
  return leaked_pointer(x);
}
}  // namespace qsddre::riccati::kernels::avx2_fma
