// Declarations of one kernel set's entry points (small_kernels_entry_points.inc
// defines them), included inside the set's namespace by kernel_dispatch.cpp.
int invert_row_major_6(double* a, double* pivots);
int invert_row_major_12(double* a, double* pivots);
int invert_row_major_24(double* a, double* pivots);
int solve_column_major_6(double* a, double* b, double* pivots);
void multiply_6(double* dst, const double* a, const double* b);
void multiply_add_6(double* dst, const double* a, const double* b);
void multiply_subtract_6(double* dst, const double* a, const double* b);
void apply_symmetric_operator_6(double* step, const double* inverse_operator, const double* residual);
