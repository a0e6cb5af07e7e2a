#pragma once
// Runtime choice of the small fixed-size kernels (Gauss–Jordan inverses and
// solves; the plain 6 x 6 products of small_product.hpp) between a baseline build (x86-64 SSE2, or whatever
// the project is compiled for) and an AVX2 + FMA build, by CPUID, once per
// process. Both are compiled from one body (small_kernels_body.inc) on raw
// double storage, so no public type or Eigen header is ever compiled with
// -mavx2: the layout of every public type is the one the caller's flags give
// (docs/architecture.md, section "Vector kernels").
//
// Override (tests, benchmarks): the environment variable QSDDRE_KERNELS
// (auto | baseline | avx2_fma, read at first use; an unknown value or an
// unsupported set stops the process with exit status 2 and a message naming
// the valid choices), or set_kernel_set() from C++.

#include <atomic>
#include <string>
#include <string_view>
#include <vector>

namespace qsddre::riccati::kernels {

enum class KernelSet { Baseline, Avx2Fma };

/// The entry points of one kernel set. Storage conventions: row-major for
/// invert_row_major_*, column-major (Eigen's default) for the rest.
/// invert/solve return the matrix order on success, else the index k of the
/// first zero or non-finite pivot; pivots[0..k] receive the pivots.
struct KernelTable {
  KernelSet set;
  int (*invert_row_major_6)(double* a, double* pivots);
  int (*invert_row_major_12)(double* a, double* pivots);
  int (*invert_row_major_24)(double* a, double* pivots);  ///< the chord's padded operator (chord_care_roots.hpp)
  int (*solve_column_major_6)(double* a, double* b, double* pivots);  ///< b <- a^-1 b, b 6 x 6
  void (*multiply_6)(double* dst, const double* a, const double* b);
  void (*multiply_add_6)(double* dst, const double* a, const double* b);
  void (*multiply_subtract_6)(double* dst, const double* a, const double* b);
  /// One chord step of the 6 x 6 CARE (chord_care_roots.hpp): step = -L^-1(residual)
  /// on symmetric 6 x 6 matrices, L^-1 24 x 21 (rows 21-23 zero)
  void (*apply_symmetric_operator_6)(double* step, const double* inverse_operator, const double* residual);
};

/// "baseline", "avx2_fma"
[[nodiscard]] std::string_view to_string(KernelSet set);
/// Whether this build contains the set and this CPU can run it.
[[nodiscard]] bool kernel_set_supported(KernelSet set);
/// The sets kernel_set_supported() accepts, baseline first.
[[nodiscard]] std::vector<KernelSet> supported_kernel_sets();
/// What "auto" picks: avx2_fma when supported, else baseline.
[[nodiscard]] KernelSet best_kernel_set();
/// "auto" (best_kernel_set()), "baseline" or "avx2_fma"; throws
/// std::invalid_argument naming the valid choices for anything else, or for
/// a set this build or CPU cannot run.
[[nodiscard]] KernelSet parse_kernel_set(std::string_view name);

/// QSDDRE_KERNELS parsed (unset or empty: auto); a bad value ends the
/// process with exit status 2 and parse_kernel_set()'s message on stderr,
/// since the first kernel call can sit deep inside a solve that has no way to
/// report it.
[[nodiscard]] KernelSet kernel_set_from_environment();
namespace detail {
extern std::atomic<const KernelTable*> active_table;  ///< null until the first call
const KernelTable& choose_kernels();                  ///< sets active_table from the environment
}  // namespace detail

/// The table in use (chosen at the first call: kernel_set_from_environment()).
/// Inline: one load and a predictable branch before the indirect call.
[[nodiscard]] inline const KernelTable& active_kernels() {
  const KernelTable* table = detail::active_table.load(std::memory_order_acquire);
  return table != nullptr ? *table : detail::choose_kernels();
}
/// Switches every later kernel call to set (throws std::invalid_argument if
/// unsupported). Not meant to race with running solves: tests and benchmarks
/// call it between them.
void set_kernel_set(KernelSet set);

}  // namespace qsddre::riccati::kernels
