#pragma once
// Symmetry of a matrix, judged relative to its own size:
// ||X - X^T||_F <= tol * max(1, ||X||_F). Inputs (Q, R, F: a user's
// hand-typed or computed symmetric matrix is exactly symmetric up to rounding,
// or it is a mistake) use kInputSymmetryTolerance; the finite-horizon solvers'
// results use their own, looser tolerance.

#include <Eigen/Core>
#include <algorithm>
#include <limits>

namespace qsddre::riccati {

inline constexpr double kInputSymmetryTolerance = 1e3 * std::numeric_limits<double>::epsilon();

template <class Mat>
double relative_asymmetry(const Mat& X) {
  return (X - X.transpose()).norm() / std::max(1.0, X.norm());
}

}  // namespace qsddre::riccati
