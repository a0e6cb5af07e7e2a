#pragma once
// Condition number and forward error bound of a computed CARE root, the way
// SLICOT's SB02QD computes them (Sun's condition number of the CARE; the
// forward error bound of Ghavimi & Laub / Higham):
//
//   CARE  A^T X + X A - X S X + Q = 0 (paper Eq. 16), closed loop Ac = A - S X,
//   Omega(Z) = Ac^T Z + Z Ac                       (the Lyapunov operator),
//   Theta(Z) = Omega^-1(Z^T X + X Z)               (sensitivity to A),
//   Pi(Z)    = Omega^-1(X Z X), Z symmetric        (sensitivity to S),
//   sep      = 1 / ||Omega^-1||_1,
//   cond     = (||Omega^-1|| ||Q|| + ||Theta|| ||A|| + ||Pi|| ||S||) / ||X||,
//   reciprocal_condition = 1 / cond (SB02QD's RCOND, 1-norms).
//
// The three operator norms are estimated with the Hager–Higham 1-norm
// estimator (LAPACK dlacn2): a few Lyapunov solves each, every solve on the
// real Schur form T = U^T Ac U (one dgees, then dtrsyl per solve).
//
// Forward error bound (the max-entry relative error of X):
//   FERR = || |Omega^-1| (|R(X)| + E) ||_max / ||X||_max,
// R(X) the residual, E a bound on the rounding errors in forming it,
//   E = eps (4 |Q| + (n + 4)(|Ac|^T |X| + |X| |Ac|) + 2 (n + 1) |X| |S| |X|),
// and || |M| w ||_inf = || M diag(w) ||_inf estimated by dlacn2 on
// diag(w) M^T (Arioli, Demmel & Duff). As in SB02QD, the bound is first
// order: it neglects the quadratic term X S X of the error equation.

#include <Eigen/Core>
#include <limits>
#include <string>

namespace qsddre::riccati {

struct CareConditionReport {
  bool ok = false;      ///< false: Schur form of Ac failed, or Omega singular (sep = 0)
  std::string message;  ///< why, when !ok
  double sep = std::numeric_limits<double>::quiet_NaN();  ///< estimate of 1 / ||Omega^-1||_1
  double theta_norm = std::numeric_limits<double>::quiet_NaN();
  double pi_norm = std::numeric_limits<double>::quiet_NaN();
  double reciprocal_condition = std::numeric_limits<double>::quiet_NaN();  ///< 1 / cond, in [0, 1]
  double forward_error_bound = std::numeric_limits<double>::quiet_NaN();   ///< FERR: max|dX| / max|X|
  double relative_residual = std::numeric_limits<double>::quiet_NaN();     ///< ||R(X)||_F / max(||X||_F, ||Q||_F)
  /// The closed-loop eigenvalue nearest the imaginary axis (from the Schur form of Ac), and ||Ac||_F.
  double closest_eigenvalue_real = std::numeric_limits<double>::quiet_NaN();
  double closest_eigenvalue_imag = std::numeric_limits<double>::quiet_NaN();
  double closed_loop_norm = std::numeric_limits<double>::quiet_NaN();
  int lyapunov_solves = 0;  ///< the estimators' cost
};

class CareConditionEstimator {
 public:
  using Matrix = Eigen::MatrixXd;

  /// Condition and error bound of the computed root X of A^T X + X A - X S X + Q = 0.
  CareConditionReport estimate(const Eigen::Ref<const Matrix>& A, const Eigen::Ref<const Matrix>& S,
                               const Eigen::Ref<const Matrix>& Q, const Eigen::Ref<const Matrix>& X);

 private:
  /// Z <- Omega^-1(Z) (transposed = false) or Omega^-T(Z) = solution of
  /// Ac Y + Y Ac^T = Z (transposed = true), on the Schur form.
  void solve_omega(Matrix& Z, bool transposed);
  /// dlacn2 on an operator of vec(n x n) given as apply(Z, transposed).
  template <class Apply>
  double estimate_norm(Apply&& apply);

  Eigen::Index n_ = 0;
  Matrix T_, U_, work_, vector_, scratch_;
  Eigen::VectorXi isgn_;
  int solves_ = 0;
};

}  // namespace qsddre::riccati
