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
// The pivot sequence is that of LU with partial pivoting (the rows below the
// pivot hold the same Schur complement), so the pivots give what callers used
// the LU for: their spread as a cheap singularity signal and log|det A| as
// their sum of logs. Numerically the two are equally backward stable in
// practice for inversion (Higham, Accuracy and Stability, section 14.4).
// invert_with_pivots() is what callers use: Gauss–Jordan at fixed size,
// Eigen's LU at dynamic size (where the blocked kernels pay off), with the
// same report either way.

#include <Eigen/Core>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>

namespace qsddre::riccati {

struct SmallInverseReport {
  double min_abs_pivot = 0.0;
  double max_abs_pivot = 0.0;
  double log_abs_determinant = 0.0;  ///< sum of log |pivot|
  bool singular = false;             ///< a zero (or non-finite) pivot: the result is unspecified
  [[nodiscard]] double pivot_ratio() const { return max_abs_pivot > 0.0 ? min_abs_pivot / max_abs_pivot : 0.0; }
};

namespace detail {
// The pivot bookkeeping both eliminations share: min/max |pivot| and
// log|det| = log(mantissa product) + exponent sum * ln 2, the product
// renormalised by frexp at every pivot (no overflow or underflow; one log
// per elimination instead of one per pivot).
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
    mantissa_product_ = std::frexp(mantissa_product_ * abs_pivot, &exponent);
    exponent_sum_ += exponent;
    return true;
  }
  [[nodiscard]] SmallInverseReport report() const {
    SmallInverseReport report = report_;
    if (!report.singular)
      report.log_abs_determinant = std::log(mantissa_product_) + static_cast<double>(exponent_sum_) * std::log(2.0);
    return report;
  }

 private:
  SmallInverseReport report_;
  double mantissa_product_ = 1.0;
  long exponent_sum_ = 0;
};

// Gauss–Jordan on row-major storage: the row interchanges, the pivot-row
// scaling and the rank-1 updates all run along contiguous rows (on the
// column-major 12 x 12 the strided row scaling alone was 5% of a sign solve).
template <int kN>
SmallInverseReport invert_row_major_in_place(Eigen::Matrix<double, kN, kN, Eigen::RowMajor>& a) {
  using Column = Eigen::Matrix<double, kN, 1>;
  using Row = Eigen::Matrix<double, 1, kN>;
  PivotRecord pivots;
  int row_of_pivot[kN];
  for (int k = 0; k < kN; ++k) {
    int p = k;
    a.col(k).tail(kN - k).cwiseAbs().maxCoeff(&p);
    p += k;
    row_of_pivot[k] = p;
    if (p != k) a.row(k).swap(a.row(p));
    const double pivot = a(k, k);
    if (!pivots.add(pivot)) return pivots.report();
    // Row k becomes the pivot row of the inverse; every other row loses its
    // multiple of it (column k turns into the k-th column of the inverse).
    a(k, k) = 1.0;
    a.row(k) /= pivot;
    Column multipliers = a.col(k);
    multipliers(k) = 0.0;
    const double pivot_entry = a(k, k);
    a.col(k).setZero();
    a(k, k) = pivot_entry;
    const Row pivot_row = a.row(k);
    a.noalias() -= multipliers * pivot_row;
  }
  // Undo the row interchanges as column interchanges, last first.
  for (int k = kN - 1; k >= 0; --k)
    if (row_of_pivot[k] != k) a.col(k).swap(a.col(row_of_pivot[k]));
  return pivots.report();
}
}  // namespace detail

/// a <- a^-1 (a fixed-size square Eigen matrix).
template <class Mat>
SmallInverseReport invert_in_place(Mat& a) {
  constexpr int kN = Mat::RowsAtCompileTime;
  static_assert(kN != Eigen::Dynamic && kN == Mat::ColsAtCompileTime, "fixed-size square matrices only");
  Eigen::Matrix<double, kN, kN, Eigen::RowMajor> row_major = a;
  const SmallInverseReport report = detail::invert_row_major_in_place<kN>(row_major);
  if (!report.singular) a = row_major;
  return report;
}

/// b <- a^-1 b for a fixed-size square a (destroyed: workspace)
/// and a right-hand side b with a's row count, by Gauss–Jordan elimination
/// with partial pivoting on [a | b]. The pivots of LU with partial pivoting,
/// as in invert_in_place (see the header comment); on a singular report a and b are
/// left partly overwritten. Cheaper than invert_in_place and a product: no
/// column interchanges, and b is updated by the same full-width rank-1 steps.
template <class Mat, class Rhs>
SmallInverseReport solve_in_place(Mat& a, Rhs& b) {
  constexpr int kN = Mat::RowsAtCompileTime;
  static_assert(kN != Eigen::Dynamic && kN == Mat::ColsAtCompileTime, "fixed-size square matrices only");
  static_assert(Rhs::RowsAtCompileTime == kN && Rhs::ColsAtCompileTime != Eigen::Dynamic,
                "fixed-size right-hand side with a's row count");
  using Column = Eigen::Matrix<double, kN, 1>;
  using RowTail = Eigen::Matrix<double, 1, Eigen::Dynamic, Eigen::RowMajor, 1, kN>;  // no allocation
  detail::PivotRecord pivots;
  for (int k = 0; k < kN; ++k) {
    int p = k;
    a.col(k).tail(kN - k).cwiseAbs().maxCoeff(&p);
    p += k;
    if (p != k) {
      a.row(k).swap(a.row(p));
      b.row(k).swap(b.row(p));
    }
    const double pivot = a(k, k);
    if (!pivots.add(pivot)) return pivots.report();
    // Normalise pivot row k, then remove its multiples from every other row.
    // Column k of a becomes e_k and columns < k are already zero in row k, so
    // only columns > k of a are updated (a ends as the identity only there:
    // the caller's a is workspace). Multiplying by the reciprocal, as LAPACK's
    // dgetf2 does: one rounding more than a division, so the pivots agree with
    // invert_in_place's to rounding.
    const double inverse_pivot = 1.0 / pivot;
    const int right = kN - 1 - k;
    a.row(k).tail(right) *= inverse_pivot;
    b.row(k) *= inverse_pivot;
    Column multipliers = a.col(k);
    multipliers(k) = 0.0;
    const RowTail pivot_row = a.row(k).tail(right);
    const Eigen::Matrix<double, 1, Rhs::ColsAtCompileTime> pivot_row_b = b.row(k);
    a.rightCols(right).noalias() -= multipliers * pivot_row;
    b.noalias() -= multipliers * pivot_row_b;
  }
  return pivots.report();
}

/// inverse = a^-1, with the pivots of a's LU (partial pivoting). lu is the
/// caller's workspace, used only at dynamic size. On a singular report the
/// content of inverse is unspecified.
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
