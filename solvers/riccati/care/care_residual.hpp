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

/// The relative residual up to which a root counts as solved to the level
/// the least-squares extraction of the sign function reaches on
/// well-conditioned problems (~1e-15 on the quadrotor subsystems, this bound
/// leaving two digits for conditioning): the sign function keeps the roots
/// of its fast extraction below it (sign_function_care.cpp), and the chord
/// warm start accepts an iterate that has stopped improving below it
/// (chord_care_roots.cpp).
inline constexpr double kWellSolvedCareResidual = 1e-13;

//
// At fixed size X must be symmetric (every root the fixed-size methods return
// is symmetrised): A^T X is then formed as (X A)^T, the same products summed
// in the same order, so three plain products (the runtime-dispatched 6 x 6
// kernels, small_product.hpp) instead of two and one through a transposed
// operand. On return work holds S X.
template <class MatA, class MatS, class MatQ, class MatX, class Scratch>
double care_relative_residual(const MatA& A, const MatS& S, const MatQ& Q, const MatX& X, Scratch& work,
                              Scratch& residual) {
  if constexpr (Scratch::RowsAtCompileTime != Eigen::Dynamic) {
    multiply(work, X, A);
    residual = Q + work + work.transpose();
  } else {
    residual = Q;
    multiply_add(residual, A.transpose(), X);
    multiply_add(residual, X, A);
  }
  multiply(work, S, X);
  multiply_subtract(residual, X, work);
  return residual.norm() / std::max({X.norm(), Q.norm(), std::numeric_limits<double>::min()});
}

}  // namespace qsddre::riccati
