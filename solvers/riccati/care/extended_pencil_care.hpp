#pragma once
// CARE A^T X + X A - X B R^-1 B^T X + Q = 0 (paper Eq. 16) by the
// generalized Schur method on the extended (2n + m) pencil (Van Dooren 1981;
// the method of SLICOT's SB02OD), which never forms S = B R^-1 B^T and so
// keeps its accuracy when R is ill conditioned:
//
//   optimality conditions of the LQ problem, z = (x, lambda, u):
//       s x      = A x + B u
//       s lambda = -Q x - A^T lambda
//       0        = B^T lambda + R u
//   i.e. (M - s N) z = 0 with
//       M = [[A, 0, B], [-Q, -A^T, 0], [0, B^T, R]],   N = diag(I_n, I_n, 0_m).
//
// 0. Scaling (as SB02OD): Q and R divided by sigma = ||Q||_1 + ||R||_1
//    (the costate scaled by 1 / sigma), X multiplied back by sigma at the end.
// 1. Compression: the QR factorisation [B; 0; R] = P [R_w; 0] (Householder,
//    P orthogonal); the last 2n rows of P^T (M, N) have zeros in the u
//    columns, so their first 2n columns form a 2n x 2n pencil (Me, Ne) with
//    the finite eigenvalues of (M, N) and the same (x, lambda) deflating
//    subspaces. Needs [B; R] of full column rank m, not R invertible.
// 2. QZ with ordering (LAPACK dgges, an eigenvalue selector): the n
//    eigenvalues with Re < 0 (stabilising root) or Re > 0 (anti-stabilising)
//    first; Z's first n columns [U11; U21] span the deflating subspace.
// 3. X = U21 U11^-1 (LU of U11, rcond by dgecon), symmetrised.
//
// Failure statuses name what fails: an eigenvalue within tolerance of the
// imaginary axis (HamiltonianImaginaryAxis; also when the selection does not
// count n eigenvalues, e.g. infinite ones where [B; R] loses rank), the
// subspace not being a graph over x (NoStabilizingSolution: U11 singular or
// ill conditioned), a QZ failure (NotConverged), non-finite data
// (NonFiniteIntermediate). No residual check here: the CARE driver
// (care_driver.hpp) judges the root by its forward error bound.

#include <Eigen/Core>

#include "solvers/riccati/care/care_solver.hpp"

namespace qsddre::riccati {

class ExtendedPencilCare {
 public:
  using Matrix = Eigen::MatrixXd;

  /// options: root, imaginary_axis_tolerance (relative: |Re lambda| <= tol *
  /// ||Me||_F / ||Ne||_F counts as on the axis), min_rcond_u11. X (n x n)
  /// written on success. Throws std::invalid_argument on inconsistent shapes.
  CareReport solve(const Eigen::Ref<const Matrix>& A, const Eigen::Ref<const Matrix>& B,
                   const Eigen::Ref<const Matrix>& Q, const Eigen::Ref<const Matrix>& R, const CareOptions& options,
                   Eigen::Ref<Matrix> X);

 private:
  Matrix extended_, compressed_M_, compressed_N_, right_vectors_, U11_, Xt_;
  Eigen::VectorXd alpha_real_, alpha_imag_, beta_, work_, gecon_work_;
  Eigen::VectorXi bwork_, ipiv_, iwork_;
};

}  // namespace qsddre::riccati
