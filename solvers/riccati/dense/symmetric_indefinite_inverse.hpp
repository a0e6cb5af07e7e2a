#pragma once
// In-place inverse of a symmetric indefinite matrix by the Bunch–Kaufman
// factorisation P^T Y P = L D L^T (L unit lower triangular, D block diagonal
// with 1 x 1 and 2 x 2 blocks; Bunch & Kaufman 1977, LAPACK's dsytf2 with the
// interchanges applied to L as well) and
//
//     Y^-1 = P L^-T D^-1 L^-1 P^T,
//
// formed on the lower triangle only: the factorisation, L^-1 and the
// symmetric product L^-T (D^-1 L^-1) cost n^3 / 3 each, n^3 in all, against
// 2 n^3 for Gauss–Jordan on the full matrix (small_inverse.hpp).
//
// Why it is here: the Newton steps of the sign iteration (sign_function_care.hpp)
// invert a Hamiltonian Z, and J Z is symmetric for J = [[0, I], [-I, 0]]; so
// Z^-1 = (J Z)^-1 J needs only a symmetric inverse, and the computed Z^-1
// is Hamiltonian to the last bit. J Z has zero or tiny diagonal entries where
// the quadrotor's S = B R^-1 B^T and Q vanish, so a diagonal-pivoting LDL^T
// (Cholesky-like) would break down; Bunch–Kaufman's 2 x 2 pivots keep the
// element growth bounded (by 2.57^(n-1), alpha = (1 + sqrt 17) / 8) with no
// condition on the diagonal.
//
// The report gives what the callers of the Gauss–Jordan inverse use: a cheap
// singularity signal (the spread of |eigenvalue| over the blocks of D, the
// analogue of LU's pivot spread) and log|det Y| = sum of log|det D_k|.
// Plain loops on row-major storage, no allocation at fixed size.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>

namespace qsddre::riccati {

struct SymmetricInverseReport {
  double min_abs_eigenvalue = 0.0;  ///< over the 1 x 1 and 2 x 2 blocks of D
  double max_abs_eigenvalue = 0.0;
  double log_abs_determinant = 0.0;  ///< log|det Y| = sum of log|det D_k|
  int two_by_two_pivots = 0;
  bool singular = false;  ///< a singular (or non-finite) block of D: the result is unspecified
  [[nodiscard]] double eigenvalue_ratio() const {
    return max_abs_eigenvalue > 0.0 ? min_abs_eigenvalue / max_abs_eigenvalue : 0.0;
  }
};

/// Scratch of invert_symmetric_indefinite: fixed arrays at fixed size kN,
/// resized (once per size) at Eigen::Dynamic.
template <int kN>
struct SymmetricInverseWorkspace {
  using Square = Eigen::Matrix<double, kN, kN, Eigen::RowMajor>;
  using Vector = Eigen::Matrix<double, kN, 1>;
  using Index = Eigen::Matrix<int, kN, 1>;
  Square scaled;   ///< D^-1 L^-1 (lower part)
  Square product;  ///< L^-T D^-1 L^-1 (lower part)
  Vector diagonal, subdiagonal, row;
  Index permutation, block_size;
  void resize(int n) {
    if constexpr (kN == Eigen::Dynamic) {
      scaled.resize(n, n);
      product.resize(n, n);
      for (Vector* v : {&diagonal, &subdiagonal, &row}) v->resize(n);
      permutation.resize(n);
      block_size.resize(n);
    }
  }
};

namespace detail {
// Records the blocks of D: |eigenvalues| and log|det|.
class DiagonalBlockRecord {
 public:
  explicit DiagonalBlockRecord(SymmetricInverseReport& report) : report_(report) {
    report_ = SymmetricInverseReport{};
    report_.min_abs_eigenvalue = std::numeric_limits<double>::infinity();
  }
  bool add_one(double d) { return add_eigenvalues(std::abs(d), std::abs(d), std::log(std::abs(d))); }
  /// [[a, b], [b, c]] with |b| the largest entry (a Bunch–Kaufman 2 x 2 pivot),
  /// determinant b^2 (a c / b^2 - 1): no cancellation, since |a c| <= alpha^2 b^2.
  bool add_two(double a, double b, double c) {
    const double det_over_b2 = (a / b) * (c / b) - 1.0;
    const double half_gap = std::hypot(0.5 * (a - c), b);
    const double mean = 0.5 * (a + c);
    const double larger = std::abs(mean) + half_gap;  // |eigenvalue| of the larger magnitude
    const double smaller = std::abs(det_over_b2) * b * b / larger;
    ++report_.two_by_two_pivots;
    return add_eigenvalues(smaller, larger, 2.0 * std::log(std::abs(b)) + std::log(std::abs(det_over_b2)));
  }

 private:
  bool add_eigenvalues(double smaller, double larger, double log_abs_det) {
    if (!(smaller > 0.0) || !std::isfinite(larger) || !std::isfinite(log_abs_det)) {
      report_.singular = true;
      report_.min_abs_eigenvalue = 0.0;
      return false;
    }
    report_.min_abs_eigenvalue = std::min(report_.min_abs_eigenvalue, smaller);
    report_.max_abs_eigenvalue = std::max(report_.max_abs_eigenvalue, larger);
    report_.log_abs_determinant += log_abs_det;
    return true;
  }
  SymmetricInverseReport& report_;
};
}  // namespace detail

/// y <- y^-1 for a symmetric y (n x n, fixed size kN or Eigen::Dynamic).
/// Reads the lower triangle, writes the full symmetric inverse. On a
/// singular report y is left partly overwritten.
template <class Mat>
SymmetricInverseReport invert_symmetric_indefinite(Mat& y, SymmetricInverseWorkspace<Mat::RowsAtCompileTime>& work) {
  constexpr int kN = Mat::RowsAtCompileTime;
  const int n = kN == Eigen::Dynamic ? static_cast<int>(y.rows()) : kN;
  work.resize(n);
  // The factorisation runs on a row-major copy: row i of the lower triangle
  // is contiguous, so every update below runs along a contiguous row.
  typename SymmetricInverseWorkspace<kN>::Square& a = work.product;
  a = y;
  auto& permutation = work.permutation;
  auto& block_size = work.block_size;
  auto& column = work.row;
  for (int i = 0; i < n; ++i) permutation(i) = i;
  SymmetricInverseReport report;
  detail::DiagonalBlockRecord blocks(report);
  const double alpha = (1.0 + std::sqrt(17.0)) / 8.0;

  // Symmetric interchange of rows and columns r < s of the trailing matrix
  // (lower triangle from column k), and of rows r, s of L's columns < k.
  const auto interchange = [&](int k, int r, int s) {
    for (int j = 0; j < k; ++j) std::swap(a(r, j), a(s, j));
    for (int i = s + 1; i < n; ++i) std::swap(a(i, r), a(i, s));
    for (int j = r + 1; j < s; ++j) std::swap(a(j, r), a(s, j));
    std::swap(a(r, r), a(s, s));
    for (int j = k; j < r; ++j) std::swap(a(r, j), a(s, j));
    std::swap(permutation(r), permutation(s));
  };

  for (int k = 0; k < n;) {
    const double abs_akk = std::abs(a(k, k));
    int imax = k;
    double colmax = 0.0;
    for (int i = k + 1; i < n; ++i)
      if (std::abs(a(i, k)) > colmax) colmax = std::abs(a(i, k)), imax = i;
    int pivot_row = k;
    int step = 1;
    if (!(std::max(abs_akk, colmax) > 0.0)) {  // zero (or NaN) column: singular
      blocks.add_one(0.0);
      return report;
    }
    if (abs_akk < alpha * colmax) {
      double rowmax = 0.0;  // largest off-diagonal |entry| in row/column imax of the trailing matrix
      for (int j = k; j < imax; ++j) rowmax = std::max(rowmax, std::abs(a(imax, j)));
      for (int i = imax + 1; i < n; ++i) rowmax = std::max(rowmax, std::abs(a(i, imax)));
      if (abs_akk * rowmax >= alpha * colmax * colmax) {
        pivot_row = k;  // a(k, k) is large enough after all
      } else if (std::abs(a(imax, imax)) >= alpha * rowmax) {
        pivot_row = imax;
      } else {
        pivot_row = imax;
        step = 2;
      }
    }
    const int last = k + step - 1;  // row that pivot_row moves to
    if (pivot_row != last) interchange(k, last, pivot_row);
    if (step == 1) {
      const double d = a(k, k);
      if (!blocks.add_one(d)) return report;
      // Trailing update A22 -= a21 a21^T / d on the lower triangle, then L21 = a21 / d.
      for (int i = k + 1; i < n; ++i) column(i) = a(i, k);
      for (int i = k + 1; i < n; ++i) {
        const double l_ik = column(i) / d;
        for (int j = k + 1; j <= i; ++j) a(i, j) -= l_ik * column(j);
        a(i, k) = l_ik;
      }
      work.diagonal(k) = d;
      work.subdiagonal(k) = 0.0;
      block_size(k) = 1;
    } else {
      const double d11 = a(k, k), d21 = a(k + 1, k), d22 = a(k + 1, k + 1);
      if (!blocks.add_two(d11, d21, d22)) return report;
      // D^-1 = [[d22, -d21], [-d21, d11]] / det, det = d21^2 (d11 d22 / d21^2 - 1).
      const double t = 1.0 / ((d11 / d21) * (d22 / d21) - 1.0);
      const double inv11 = t * (d22 / d21) / d21, inv22 = t * (d11 / d21) / d21, inv21 = -t / d21;
      auto& second = work.scaled;  // column k + 1 of the trailing matrix (scratch row 0)
      for (int i = k + 2; i < n; ++i) column(i) = a(i, k), second(0, i) = a(i, k + 1);
      for (int i = k + 2; i < n; ++i) {
        // [l_i1, l_i2] = [a_ik, a_i,k+1] D^-1
        const double l1 = column(i) * inv11 + second(0, i) * inv21;
        const double l2 = column(i) * inv21 + second(0, i) * inv22;
        for (int j = k + 2; j <= i; ++j) a(i, j) -= l1 * column(j) + l2 * second(0, j);
        a(i, k) = l1;
        a(i, k + 1) = l2;
      }
      work.diagonal(k) = d11;
      work.diagonal(k + 1) = d22;
      work.subdiagonal(k) = d21;
      work.subdiagonal(k + 1) = 0.0;
      block_size(k) = 2;
      block_size(k + 1) = 0;
      a(k + 1, k) = 0.0;  // L(k + 1, k) = 0 inside a 2 x 2 block
    }
    k += step;
  }

  // M = L^-1 in place, row by row: M(i, :) = e_i - sum_{m < i} L(i, m) M(m, :).
  for (int i = 1; i < n; ++i) {
    for (int m = 0; m < i; ++m) column(m) = a(i, m);
    for (int j = 0; j < i; ++j) a(i, j) = -column(j);
    for (int m = 0; m < i; ++m) {
      const double l_im = column(m);
      if (l_im == 0.0) continue;
      for (int j = 0; j < m; ++j) a(i, j) -= l_im * a(m, j);
    }
  }
  // T = D^-1 M (rows; M has unit diagonal, T's row k of a 2 x 2 block reaches column k + 1).
  auto& scaled = work.scaled;
  for (int k = 0; k < n;) {
    if (block_size(k) == 1) {
      const double inverse = 1.0 / work.diagonal(k);
      for (int j = 0; j < k; ++j) scaled(k, j) = a(k, j) * inverse;
      scaled(k, k) = inverse;
      ++k;
    } else {
      const double d11 = work.diagonal(k), d21 = work.subdiagonal(k), d22 = work.diagonal(k + 1);
      const double t = 1.0 / ((d11 / d21) * (d22 / d21) - 1.0);
      const double inv11 = t * (d22 / d21) / d21, inv22 = t * (d11 / d21) / d21, inv21 = -t / d21;
      for (int j = 0; j < k; ++j) {
        const double m1 = a(k, j), m2 = a(k + 1, j);
        scaled(k, j) = inv11 * m1 + inv21 * m2;
        scaled(k + 1, j) = inv21 * m1 + inv22 * m2;
      }
      scaled(k, k) = inv11;  // M(k, k) = 1, M(k + 1, k) = 0, M(k + 1, k + 1) = 1
      scaled(k + 1, k) = inv21;
      scaled(k + 1, k + 1) = inv22;
      k += 2;
    }
  }
  // X = M^T T on the lower triangle: X(i, 0..i) = sum_{m >= i} M(m, i) T(m, 0..i).
  // (T(m, j) is read only for j <= m.) M's unit diagonal is implicit in a.
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j <= i; ++j) column(j) = scaled(i, j);  // m = i, M(i, i) = 1
    for (int m = i + 1; m < n; ++m) {
      const double m_mi = a(m, i);
      if (m_mi == 0.0) continue;
      for (int j = 0; j <= i; ++j) column(j) += m_mi * scaled(m, j);
    }
    // Y^-1 = P X P^T: X(i, j) is entry (p_i, p_j) of the inverse.
    for (int j = 0; j <= i; ++j) {
      y(permutation(i), permutation(j)) = column(j);
      y(permutation(j), permutation(i)) = column(j);
    }
  }
  return report;
}

}  // namespace qsddre::riccati
