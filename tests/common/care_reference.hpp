#pragma once
// A high-precision reference root of the CARE A^T X + X A - X B R^-1 B^T X + Q = 0
// (paper Eq. 16) for examples without an analytic solution: Newton–Kleinman
// in correction form, started from a double-precision root, with the
// residual evaluated in binary128 (__float128, 113-bit significand; R^-1 by
// Gaussian elimination in the same precision, so an ill-conditioned R costs
// no accuracy). Each step solves Ac^T D + D Ac = -R(X), Ac = A - B R^-1 B^T X,
// in double: the correction D is then accurate to ~cond * eps relative to
// itself, so the error contracts by that factor per step (mixed-precision
// iterative refinement). Converged when max|D| <= 8 eps max|X|: the reference
// is then the true root rounded to double to within a few ulps of max|X|.
// Test-and-experiment-only.

#include <Eigen/Core>
#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "solvers/riccati/lyapunov/lyapunov_solver.hpp"

namespace qsddre::testing {

/// R(X) = A^T X + X A + Q - (X B) R^-1 (B^T X), every operation in binary128, rounded to double at the end.
inline Eigen::MatrixXd quad_care_residual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                                          const Eigen::MatrixXd& R, const Eigen::MatrixXd& X) {
  using quad = __float128;
  const Eigen::Index n = A.rows(), m = B.cols();
  std::vector<quad> XB(static_cast<std::size_t>(n * m)), Y(static_cast<std::size_t>(m * n)),
      Rq(static_cast<std::size_t>(m * m));
  auto at = [](std::vector<quad>& v, Eigen::Index rows, Eigen::Index i, Eigen::Index j) -> quad& {
    return v[static_cast<std::size_t>(i + rows * j)];
  };
  for (Eigen::Index j = 0; j < m; ++j)
    for (Eigen::Index i = 0; i < n; ++i) {
      quad sum = 0;
      for (Eigen::Index k = 0; k < n; ++k) sum += static_cast<quad>(X(i, k)) * static_cast<quad>(B(k, j));
      at(XB, n, i, j) = sum;
      at(Y, m, j, i) = sum;  // right-hand side (X B)^T = B^T X
    }
  for (Eigen::Index j = 0; j < m; ++j)
    for (Eigen::Index i = 0; i < m; ++i) at(Rq, m, i, j) = R(i, j);
  // R Y = B^T X by Gaussian elimination with partial pivoting, in binary128.
  for (Eigen::Index k = 0; k < m; ++k) {
    Eigen::Index pivot = k;
    for (Eigen::Index i = k + 1; i < m; ++i) {
      const quad a = at(Rq, m, i, k), b = at(Rq, m, pivot, k);
      if ((a < 0 ? -a : a) > (b < 0 ? -b : b)) pivot = i;
    }
    if (pivot != k) {
      for (Eigen::Index j = 0; j < m; ++j) std::swap(at(Rq, m, k, j), at(Rq, m, pivot, j));
      for (Eigen::Index j = 0; j < n; ++j) std::swap(at(Y, m, k, j), at(Y, m, pivot, j));
    }
    const quad diagonal = at(Rq, m, k, k);
    for (Eigen::Index i = k + 1; i < m; ++i) {
      const quad factor = at(Rq, m, i, k) / diagonal;
      if (factor == 0) continue;
      for (Eigen::Index j = k; j < m; ++j) at(Rq, m, i, j) -= factor * at(Rq, m, k, j);
      for (Eigen::Index j = 0; j < n; ++j) at(Y, m, i, j) -= factor * at(Y, m, k, j);
    }
  }
  for (Eigen::Index k = m - 1; k >= 0; --k)
    for (Eigen::Index j = 0; j < n; ++j) {
      quad sum = at(Y, m, k, j);
      for (Eigen::Index l = k + 1; l < m; ++l) sum -= at(Rq, m, k, l) * at(Y, m, l, j);
      at(Y, m, k, j) = sum / at(Rq, m, k, k);
    }
  Eigen::MatrixXd residual(n, n);
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = 0; i < n; ++i) {
      quad sum = Q(i, j);
      for (Eigen::Index k = 0; k < n; ++k)
        sum += static_cast<quad>(A(k, i)) * static_cast<quad>(X(k, j)) +
               static_cast<quad>(X(i, k)) * static_cast<quad>(A(k, j));
      for (Eigen::Index k = 0; k < m; ++k) sum -= at(XB, n, i, k) * at(Y, m, k, j);
      residual(i, j) = static_cast<double>(sum);
    }
  return residual;
}

struct CareReference {
  Eigen::MatrixXd X;
  bool converged = false;
  int steps = 0;
  double last_relative_step = std::numeric_limits<double>::quiet_NaN();  ///< max|D| / max|X| of the last step
};

/// Refines X0 (a double-precision root) to the reference root (see the top of this file).
inline CareReference refine_care_reference(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                                           const Eigen::MatrixXd& R, const Eigen::MatrixXd& X0, int max_steps = 12) {
  CareReference ref;
  ref.X = 0.5 * (X0 + X0.transpose());
  const Eigen::Index n = A.rows();
  const Eigen::MatrixXd S = B * R.lu().solve(B.transpose());
  qsddre::riccati::LyapunovSolver lyapunov(n);
  Eigen::MatrixXd D(n, n);
  double previous_step = std::numeric_limits<double>::infinity();
  for (int step = 1; step <= max_steps; ++step) {
    const Eigen::MatrixXd residual = quad_care_residual(A, B, Q, R, ref.X);
    const Eigen::MatrixXd closed_loop_transposed = (A - S * ref.X).transpose();
    // lyapunov.solve(M, C, D): M D + D M^T + C = 0 with M = Ac^T.
    if (!lyapunov.solve(closed_loop_transposed, residual, D).ok()) return ref;
    D = 0.5 * (D + D.transpose());
    const double relative_step = D.cwiseAbs().maxCoeff() / ref.X.cwiseAbs().maxCoeff();
    if (!std::isfinite(relative_step) || relative_step > previous_step) return ref;  // diverging: no reference
    ref.X += D;
    ref.steps = step;
    ref.last_relative_step = relative_step;
    previous_step = relative_step;
    if (relative_step <= 8.0 * std::numeric_limits<double>::epsilon()) {
      ref.converged = true;
      return ref;
    }
  }
  return ref;
}

}  // namespace qsddre::testing
