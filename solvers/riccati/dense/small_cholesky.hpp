#pragma once
// Whether a small fixed-size symmetric matrix is positive definite to working
// precision: Cholesky without pivoting, every pivot positive (NaN fails).
// Written out at fixed size because Eigen's LLT goes through its blocked
// path, several times the instructions at 6 x 6 (callgrind: the
// finite-horizon solvers' check of every K). Reads the lower triangle.

#include <Eigen/Core>
#include <cmath>

namespace qsddre::riccati {

template <int N>
bool certainly_positive_definite(const Eigen::Matrix<double, N, N>& d) {
  static_assert(N != Eigen::Dynamic, "fixed sizes only");
  Eigen::Matrix<double, N, N> l = d;
  for (int j = 0; j < N; ++j) {
    double pivot = l(j, j);
    for (int k = 0; k < j; ++k) pivot -= l(j, k) * l(j, k);
    if (!(pivot > 0.0)) return false;
    const double root = std::sqrt(pivot);
    l(j, j) = root;
    for (int i = j + 1; i < N; ++i) {
      double entry = l(i, j);
      for (int k = 0; k < j; ++k) entry -= l(i, k) * l(j, k);
      l(i, j) = entry / root;
    }
  }
  return true;
}

}  // namespace qsddre::riccati
