#pragma once
// The CARE residual every CARE method reports (one formula, one place):
//
//     ||A^T X + X A - X S X + Q||_F / max(||X||_F, ||Q||_F, DBL_MIN)
//
// work and residual are caller-owned n x n scratch matrices (no allocation
// once they have the right size).

#include <algorithm>
#include <limits>

#include "solvers/riccati/dense/small_product.hpp"

namespace qsddre::riccati {

template <class MatA, class MatS, class MatQ, class MatX, class Scratch>
double care_relative_residual(const MatA& A, const MatS& S, const MatQ& Q, const MatX& X, Scratch& work,
                              Scratch& residual) {
  multiply(work, S, X);
  residual = Q;
  multiply_add(residual, A.transpose(), X);
  multiply_add(residual, X, A);
  multiply_subtract(residual, X, work);
  return residual.norm() / std::max({X.norm(), Q.norm(), std::numeric_limits<double>::min()});
}

}  // namespace qsddre::riccati
