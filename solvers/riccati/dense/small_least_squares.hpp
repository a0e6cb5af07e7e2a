#pragma once
// Least squares min ||A X - B||_F for a small tall matrix A (m x n, m >= n,
// full column rank) by Householder QR, the R diagonal reported for a cheap
// conditioning signal.
//
// Why not Eigen's HouseholderQR at fixed size: its reflector loop works on
// dynamic-size blocks (Block<..., -1, -1>), so the 12 x 6 solves of the sign-
// function CARE paid more in block bookkeeping and in the cache-blocked
// triangular solve of R X = Q^T B than in arithmetic (perf: ~12% of an
// orientation solve). Here the same reflectors (Golub & Van Loan, Alg. 5.2.1;
// the sign of each reflector chosen to avoid cancellation) run as plain loops
// over the fixed-size storage, applied to B as they are formed, then one back
// substitution. Dynamic sizes keep Eigen's HouseholderQR.

#include <Eigen/Core>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <limits>

namespace qsddre::riccati {

/// Solves min ||A X - B|| and returns min |r_ii| / max |r_ii| of A's R factor
/// (0 if A is rank deficient; X is then unspecified). A and B are overwritten
/// (by R and Q^T B) at fixed size; qr is the caller's workspace, used only at
/// dynamic size.
template <class MatA, class MatB, class MatX, class Qr>
double least_squares_solve(MatA& A, MatB& B, MatX& X, Qr& qr) {
  if constexpr (MatA::RowsAtCompileTime == Eigen::Dynamic || MatA::ColsAtCompileTime == Eigen::Dynamic) {
    qr.compute(A);
    X.noalias() = qr.solve(B);
    const auto r_diagonal = qr.matrixQR().diagonal().cwiseAbs();
    return r_diagonal.maxCoeff() > 0.0 ? r_diagonal.minCoeff() / r_diagonal.maxCoeff() : 0.0;
  } else {
    constexpr int kRows = MatA::RowsAtCompileTime;
    constexpr int kCols = MatA::ColsAtCompileTime;
    constexpr int kRhs = MatB::ColsAtCompileTime;
    static_assert(kRows >= kCols && MatB::RowsAtCompileTime == kRows && kRhs != Eigen::Dynamic,
                  "tall fixed-size A and fixed-size B with as many rows");
    double reflector[kRows];
    for (int k = 0; k < kCols; ++k) {
      // Reflector H = I - beta v v^T with H A(k:, k) = alpha e_1.
      double column_norm_squared = 0.0;
      for (int i = k; i < kRows; ++i) column_norm_squared += A(i, k) * A(i, k);
      if (!(column_norm_squared > 0.0) || !std::isfinite(column_norm_squared)) return 0.0;
      const double alpha = A(k, k) > 0.0 ? -std::sqrt(column_norm_squared) : std::sqrt(column_norm_squared);
      for (int i = k; i < kRows; ++i) reflector[i] = A(i, k);
      reflector[k] -= alpha;
      const double v_norm_squared = column_norm_squared - A(k, k) * A(k, k) + reflector[k] * reflector[k];
      const double beta = 2.0 / v_norm_squared;
      A(k, k) = alpha;
      for (int j = k + 1; j < kCols; ++j) {
        double dot = 0.0;
        for (int i = k; i < kRows; ++i) dot += reflector[i] * A(i, j);
        dot *= beta;
        for (int i = k; i < kRows; ++i) A(i, j) -= dot * reflector[i];
      }
      for (int j = 0; j < kRhs; ++j) {
        double dot = 0.0;
        for (int i = k; i < kRows; ++i) dot += reflector[i] * B(i, j);
        dot *= beta;
        for (int i = k; i < kRows; ++i) B(i, j) -= dot * reflector[i];
      }
    }
    // R X = (Q^T B)(0:n, :), back substitution.
    double min_abs_r = std::numeric_limits<double>::infinity(), max_abs_r = 0.0;
    for (int k = 0; k < kCols; ++k) {
      min_abs_r = std::min(min_abs_r, std::abs(A(k, k)));
      max_abs_r = std::max(max_abs_r, std::abs(A(k, k)));
    }
    for (int j = 0; j < kRhs; ++j) {
      for (int k = kCols - 1; k >= 0; --k) {
        double value = B(k, j);
        for (int l = k + 1; l < kCols; ++l) value -= A(k, l) * X(l, j);
        X(k, j) = value / A(k, k);
      }
    }
    return max_abs_r > 0.0 ? min_abs_r / max_abs_r : 0.0;
  }
}

}  // namespace qsddre::riccati
