// The entry points of one kernel set (declared by kernel_dispatch.hpp's
// KernelTable): thin non-inline wrappers around small_kernels_body.inc, which
// must be included first. Included inside the kernel set's namespace.
int invert_row_major_6(double* a, double* pivots) {
  return invert_row_major<6>(a, pivots);
}
int invert_row_major_12(double* a, double* pivots) {
  return invert_row_major<12>(a, pivots);
}
int invert_row_major_24(double* a, double* pivots) {
  return invert_row_major<24, false>(a, pivots);
}
int solve_column_major_6(double* a, double* b, double* pivots) {
  return solve_column_major<6, 6>(a, b, pivots);
}
void multiply_6(double* dst, const double* a, const double* b) {
  multiply_column_major<6, 0>(dst, a, b);
}
void multiply_add_6(double* dst, const double* a, const double* b) {
  multiply_column_major<6, 1>(dst, a, b);
}
void multiply_subtract_6(double* dst, const double* a, const double* b) {
  multiply_column_major<6, -1>(dst, a, b);
}
void apply_symmetric_operator_6(double* step, const double* inverse_operator, const double* residual) {
  apply_symmetric_operator<6, 24>(step, inverse_operator, residual);
}
