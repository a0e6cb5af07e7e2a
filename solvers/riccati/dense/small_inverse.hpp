#pragma once
// In-place inverse of a small fixed-size matrix by Gauss–Jordan elimination
// with partial (row) pivoting.
//
// Why not Eigen's PartialPivLU::inverse(): at 6 x 6 and 12 x 12 it solves
// against the identity through the cache-blocked triangular-solve kernels,
// whose packing costs more than the arithmetic (profile of the sign-function
// CARE and of Eq. (21): ~20% of a solve in triangular_solve_matrix, gebp and
// gemm_pack). Gauss–Jordan does the same n^3 flops as rank-1 updates of a
// fixed-size matrix, which the compiler vectorises and unrolls.
//
// The pivot sequence is that of LU with partial pivoting of the matrix the
// elimination sees (the rows below the pivot hold the same Schur complement):
// A^T for Eigen's column-major storage (see invert_in_place), A itself for
// row-major. The pivots give what callers used the LU for: their spread as a
// cheap singularity signal and log|det A| = log|det A^T| as their sum of logs.
// Numerically the two are equally backward stable in practice for inversion
// (Higham, Accuracy and Stability, section 14.4). invert_with_pivots() is
// what callers use: Gauss–Jordan at fixed size, Eigen's LU of A at dynamic
// size (where the blocked kernels pay off), with the same log|det A| either
// way and each size's own pivot spread.

#include <Eigen/Core>
#include <Eigen/LU>
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "solvers/riccati/dense/kernels/kernel_dispatch.hpp"

namespace qsddre::riccati {

struct SmallInverseReport {
  double min_abs_pivot = 0.0;
  double max_abs_pivot = 0.0;
  double log_abs_determinant = 0.0;  ///< sum of log |pivot|
  bool singular = false;             ///< a zero (or non-finite) pivot: the result is unspecified
  [[nodiscard]] double pivot_ratio() const { return max_abs_pivot > 0.0 ? min_abs_pivot / max_abs_pivot : 0.0; }
};

namespace detail {
// std::frexp(x, &exponent) read off the bits where x is normal (the same
// mantissa in [0.5, 1) and exponent), std::frexp itself otherwise. The
// library call is not inlined: one per pivot was 4 % of the instructions of
// the sign iteration's 12 x 12 inverses (callgrind, the 10 s Cobra).
inline double split_binary_exponent(double x, int& exponent) {
  const auto bits = std::bit_cast<std::uint64_t>(x);
  const int biased_exponent = static_cast<int>((bits >> 52) & 0x7ff);
  if (biased_exponent == 0 || biased_exponent == 0x7ff) return std::frexp(x, &exponent);
  exponent = biased_exponent - 1022;
  return std::bit_cast<double>((bits & 0x800fffffffffffffULL) | (std::uint64_t{1022} << 52));
}

// The pivot bookkeeping both eliminations share: min/max |pivot| and
// log|det| = log(mantissa product) + exponent sum * ln 2, with one log per
// elimination instead of one per pivot. Each pivot is split into its
// mantissa in [0.5, 1) and exponent (split_binary_exponent) on its own, so
// the splits do not wait on each other; the product of k mantissas stays in
// [2^-k, 1), normal for the fixed sizes this serves (report_of_pivots), and
// is renormalised once at the end. Scaling by powers of two is exact, so the
// result equals that of renormalising the running product at every pivot,
// bit for bit for normal pivots (and is more accurate for subnormal ones,
// whose product with the running mantissa would round in the subnormal range).
class PivotRecord {
 public:
  PivotRecord() { report_.min_abs_pivot = std::numeric_limits<double>::infinity(); }
  /// false (and the report marked singular) for a zero or non-finite pivot
  bool add(double pivot) {
    const double abs_pivot = std::abs(pivot);
    if (!(abs_pivot > 0.0) || !std::isfinite(abs_pivot)) {
      report_.singular = true;
      report_.min_abs_pivot = 0.0;
      return false;
    }
    report_.min_abs_pivot = std::min(report_.min_abs_pivot, abs_pivot);
    report_.max_abs_pivot = std::max(report_.max_abs_pivot, abs_pivot);
    int exponent = 0;
    mantissa_product_ *= split_binary_exponent(abs_pivot, exponent);
    exponent_sum_ += exponent;
    return true;
  }
  [[nodiscard]] SmallInverseReport report() const {
    SmallInverseReport report = report_;
    if (!report.singular) {
      int exponent = 0;
      const double mantissa = split_binary_exponent(mantissa_product_, exponent);
      report.log_abs_determinant = std::log(mantissa) + static_cast<double>(exponent_sum_ + exponent) * std::log(2.0);
    }
    return report;
  }

 private:
  SmallInverseReport report_;
  double mantissa_product_ = 1.0;
  long exponent_sum_ = 0;
};

// The elimination itself is small_kernels_body.inc's (raw row-major storage,
// the rank-1 updates along contiguous rows), at 6 x 6 and 12 x 12 through the
// runtime-dispatched kernel set (kernel_dispatch.hpp), at other fixed sizes
// inline from the same body, compiled with the caller's flags.
namespace inline_kernels {
#include "solvers/riccati/dense/kernels/small_kernels_body.inc"
}  // namespace inline_kernels

// The report of an elimination that stopped after pivots [0, count) were
// accepted (count == kN) or at the unusable pivots[count].
template <int kN>
SmallInverseReport report_of_pivots(const double* pivots, int count) {
  static_assert(kN < 1000, "PivotRecord: the product of kN + 1 mantissas (>= 2^-(kN + 1)) must stay normal");
  PivotRecord record;
  for (int k = 0; k < count; ++k) record.add(pivots[k]);
  if (count < kN) record.add(pivots[count]);
  return record.report();
}

// a <- a^-1 for kN x kN row-major storage a, pivots[k] the k-th pivot; the
// count of accepted pivots (kN on success). At 6, 12 and 24 (the chord's
// padded operator, chord_care_roots.hpp) through the runtime-dispatched
// kernels, at other sizes inline.
template <int kN>
int eliminate_row_major(double* a, double* pivots) {
  if constexpr (kN == 6)
    return kernels::active_kernels().invert_row_major_6(a, pivots);
  else if constexpr (kN == 12)
    return kernels::active_kernels().invert_row_major_12(a, pivots);
  else if constexpr (kN == 24)
    return kernels::active_kernels().invert_row_major_24(a, pivots);
  else
    return inline_kernels::invert_row_major<kN>(a, pivots);
}

template <int kN>
SmallInverseReport invert_row_major_storage(double* a) {
  double pivots[kN];
  const int count = eliminate_row_major<kN>(a, pivots);
  return report_of_pivots<kN>(pivots, count);
}
}  // namespace detail

/// a <- a^-1 (a fixed-size square Eigen matrix).
/// On a singular report a is left partly overwritten. A column-major a is
/// inverted in its own storage read as row-major, which is a^T: the
/// elimination leaves (a^T)^-1 = (a^-1)^T row-major, that is a^-1 column-major,
/// with no copies (two transposing copies were 4 % of the instructions of the
/// Monte Carlo campaign, callgrind). Its pivots are then those of a^T's LU.
template <class Mat>
SmallInverseReport invert_in_place(Mat& a) {
  constexpr int kN = Mat::RowsAtCompileTime;
  static_assert(kN != Eigen::Dynamic && kN == Mat::ColsAtCompileTime, "fixed-size square matrices only");
  using RowMajor = Eigen::Matrix<double, kN, kN, Eigen::RowMajor>;
  if constexpr (std::is_same_v<Mat, RowMajor> || std::is_same_v<Mat, Eigen::Matrix<double, kN, kN>>) {
    return detail::invert_row_major_storage<kN>(a.data());
  } else {  // other storage (maps, blocks): through a row-major copy
    RowMajor row_major = a;
    const SmallInverseReport report = detail::invert_row_major_storage<kN>(row_major.data());
    if (!report.singular) a = row_major;
    return report;
  }
}

/// b <- a^-1 b for a fixed-size square a (destroyed: workspace)
/// and a right-hand side b with a's row count, by Gauss–Jordan elimination
/// with partial pivoting on [a | b]. The pivots of a's LU with partial
/// pivoting (see the header comment); on a singular report a and b are
/// left partly overwritten. Cheaper than invert_in_place and a product: no
/// column interchanges, and b is updated by the same full-width rank-1 steps.
template <class Mat, class Rhs>
SmallInverseReport solve_in_place(Mat& a, Rhs& b) {
  constexpr int kN = Mat::RowsAtCompileTime;
  constexpr int kRhs = Rhs::ColsAtCompileTime;
  static_assert(kN != Eigen::Dynamic && kN == Mat::ColsAtCompileTime, "fixed-size square matrices only");
  static_assert(Rhs::RowsAtCompileTime == kN && kRhs != Eigen::Dynamic,
                "fixed-size right-hand side with a's row count");
  double pivots[kN];
  const auto eliminate = [&pivots](double* a_data, double* b_data) {
    if constexpr (kN == 6 && kRhs == 6)
      return kernels::active_kernels().solve_column_major_6(a_data, b_data, pivots);
    else
      return detail::inline_kernels::solve_column_major<kN, kRhs>(a_data, b_data, pivots);
  };
  using ColumnMajorA = Eigen::Matrix<double, kN, kN>;
  using ColumnMajorB = Eigen::Matrix<double, kN, kRhs>;
  int count = 0;
  if constexpr (std::is_same_v<Mat, ColumnMajorA> && std::is_same_v<Rhs, ColumnMajorB>) {
    count = eliminate(a.data(), b.data());
  } else {  // the kernels' storage (contiguous, column-major) through copies
    ColumnMajorA a_work = a;
    ColumnMajorB b_work = b;
    count = eliminate(a_work.data(), b_work.data());
    a = a_work;
    b = b_work;
  }
  return detail::report_of_pivots<kN>(pivots, count);
}

/// inverse = a^-1, with the pivots of an LU with partial pivoting (of a^T at
/// fixed size: invert_in_place). lu is the caller's workspace, used only at
/// dynamic size. On a singular report the content of inverse is unspecified.
template <class Mat, class Lu>
SmallInverseReport invert_with_pivots(const Mat& a, Mat& inverse, Lu& lu) {
  if constexpr (Mat::RowsAtCompileTime != Eigen::Dynamic) {
    inverse = a;
    return invert_in_place(inverse);
  } else {
    lu.compute(a);
    const auto pivots = lu.matrixLU().diagonal().cwiseAbs();
    SmallInverseReport report;
    report.min_abs_pivot = pivots.minCoeff();
    report.max_abs_pivot = pivots.maxCoeff();
    report.log_abs_determinant = pivots.array().log().sum();
    report.singular = !(report.min_abs_pivot > 0.0) || !std::isfinite(report.max_abs_pivot);
    if (report.singular) report.min_abs_pivot = 0.0;
    inverse = lu.inverse();
    return report;
  }
}

/// inverse = a^-1 and returns 1 / (||a||_F ||a^-1||_F), the reciprocal of
/// a's Frobenius-norm condition number (0 if a is singular): exact for the
/// computed inverse, and never larger than the 2-norm rcond, so it is the
/// stricter test.
template <class Mat, class Lu>
double invert_with_reciprocal_condition(const Mat& a, Mat& inverse, Lu& lu) {
  if (invert_with_pivots(a, inverse, lu).singular) return 0.0;
  const double condition = a.norm() * inverse.norm();
  return std::isfinite(condition) && condition > 0.0 ? 1.0 / condition : 0.0;
}

}  // namespace qsddre::riccati
