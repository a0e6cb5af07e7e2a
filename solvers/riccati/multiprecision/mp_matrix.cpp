// Multiprecision exponential and Lyapunov solve (see mp_matrix.hpp).
#include "solvers/riccati/multiprecision/mp_matrix.hpp"

#include <algorithm>
#include <limits>

namespace qsddre::riccati::multiprecision {

MpMatrix to_mp(const Eigen::MatrixXd& X) {
  return X.unaryExpr([](double v) { return mpreal(v); });
}

Eigen::MatrixXd to_double(const MpMatrix& X) {
  return X.unaryExpr([](const mpreal& v) { return v.toDouble(); });
}

mpreal one_norm(const MpMatrix& X) {
  mpreal best = 0;
  for (Eigen::Index j = 0; j < X.cols(); ++j) best = mpfr::max(best, X.col(j).cwiseAbs().sum());
  return best;
}

double relative_difference(const MpMatrix& X, const MpMatrix& Y) {
  const mpreal denominator = mpfr::max(Y.norm(), mpreal(std::numeric_limits<double>::min()));
  return mpreal((X - Y).norm() / denominator).toDouble();
}

MpMatrix exponential(const MpMatrix& X) {
  const Eigen::Index n = X.rows();
  const mpreal norm = one_norm(X);
  int squarings = 0;
  if (norm > mpreal(0.5)) squarings = static_cast<int>(mpfr::ceil(mpfr::log2(norm / mpreal(0.5))).toLong());
  const MpMatrix scaled = X / mpfr::pow(mpreal(2), squarings);
  const mpreal stop = mpfr::pow(mpreal(2), -static_cast<long>(mpreal::get_default_prec()) - 8);
  MpMatrix sum = MpMatrix::Identity(n, n);
  MpMatrix term = MpMatrix::Identity(n, n);
  for (int k = 1; k < 1000; ++k) {
    term = (term * scaled) / mpreal(k);
    sum += term;
    if (one_norm(term) <= stop * one_norm(sum)) break;
  }
  for (int i = 0; i < squarings; ++i) sum = (sum * sum).eval();
  return sum;
}

KroneckerLyapunov::KroneckerLyapunov(const MpMatrix& A) : n_(A.rows()) {
  // vec(A X + X A^T) = (I (x) A + A (x) I) vec(X), column-major vec.
  const Eigen::Index n2 = n_ * n_;
  MpMatrix L = MpMatrix::Zero(n2, n2);
  for (Eigen::Index j = 0; j < n_; ++j)
    for (Eigen::Index i = 0; i < n_; ++i) {
      const Eigen::Index row = i + j * n_;  // entry (i, j) of A X + X A^T
      for (Eigen::Index k = 0; k < n_; ++k) {
        L(row, k + j * n_) += A(i, k);  // (A X)(i, j) = sum_k A(i, k) X(k, j)
        L(row, i + k * n_) += A(j, k);  // (X A^T)(i, j) = sum_k X(i, k) A(j, k)
      }
    }
  lu_.compute(L);
  const auto diagonal = lu_.matrixLU().diagonal().cwiseAbs();
  const mpreal largest = diagonal.maxCoeff();
  pivot_ratio_ = largest > 0 ? mpreal(diagonal.minCoeff() / largest).toDouble() : 0.0;
}

MpMatrix KroneckerLyapunov::solve(const MpMatrix& C) const {
  const MpMatrix vec_c = C.reshaped(n_ * n_, 1);
  const MpMatrix vec_x = lu_.solve(vec_c);
  MpMatrix X = vec_x.reshaped(n_, n_);
  return 0.5 * (X + X.transpose());
}

}  // namespace qsddre::riccati::multiprecision
