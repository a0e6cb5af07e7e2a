#pragma once
// Continuous Lyapunov equation  A X + X A^T + C = 0  by Bartels–Stewart:
// real Schur form A = V T V^T (LAPACK dgees), then the quasi-triangular
// Sylvester solve T Y + Y T^T = -V^T C V (LAPACK dtrsyl), X = V Y V^T. O(n^3).
//
// The solver object owns its workspace: after the first call at a given n,
// solve() does not allocate. The factorisation is kept, so several right-hand
// sides (or later reuse of V and T by the caller) cost only the triangular solve.

#include <Eigen/Core>
#include <limits>
#include <string>
#include <string_view>

namespace qsddre::riccati {

enum class LyapunovStatus {
  Success,
  SchurNotConverged,      ///< dgees could not compute the real Schur form of A
  SingularOperator,       ///< lambda_i + lambda_j ~ 0: no unique solution, or it overflows
  NonFiniteIntermediate,  ///< A or C (formed by the caller from finite input) is not finite
};

[[nodiscard]] std::string_view to_string(LyapunovStatus status);

struct LyapunovReport {
  LyapunovStatus status = LyapunovStatus::Success;
  std::string message;  ///< empty on success
  double scale = 1.0;   ///< dtrsyl's overflow guard (1 unless X would overflow)
  double relative_residual = std::numeric_limits<double>::quiet_NaN();  ///< only if requested
  [[nodiscard]] bool ok() const { return status == LyapunovStatus::Success; }
};

enum class ResidualCheck { Skip, Compute };

class LyapunovSolver {
 public:
  using Matrix = Eigen::MatrixXd;
  explicit LyapunovSolver(Eigen::Index n = 0) { resize(n); }
  /// Allocates the workspace for order n (done automatically on a size change).
  void resize(Eigen::Index n);

  /// Solves A X + X A^T + C = 0. C symmetric gives X symmetric (symmetrised).
  LyapunovReport solve(const Eigen::Ref<const Matrix>& A, const Eigen::Ref<const Matrix>& C, Eigen::Ref<Matrix> X,
                       ResidualCheck check = ResidualCheck::Skip);

  /// Step 1 alone: A = V T V^T. False if dgees fails (message in report).
  LyapunovReport factorize(const Eigen::Ref<const Matrix>& A);
  /// Step 2 with the stored factorisation: X for A X + X A^T + C = 0.
  LyapunovReport solve_factored(const Eigen::Ref<const Matrix>& C, Eigen::Ref<Matrix> X);
  /// Step 2 in Schur coordinates: T Y + Y T^T + Ct = 0 with Ct = V^T C V given.
  LyapunovReport solve_schur_coordinates(const Eigen::Ref<const Matrix>& C_schur, Eigen::Ref<Matrix> Y);

  [[nodiscard]] const Matrix& schur_vectors() const { return V_; }  ///< V (orthogonal)
  [[nodiscard]] const Matrix& schur_form() const { return T_; }     ///< T (quasi-upper-triangular)
  [[nodiscard]] const Eigen::VectorXd& eigenvalues_real() const { return wr_; }
  [[nodiscard]] const Eigen::VectorXd& eigenvalues_imag() const { return wi_; }

 private:
  Eigen::Index n_ = -1;
  Matrix V_, T_, work_matrix_, Y_;
  Eigen::VectorXd wr_, wi_, work_;
  Eigen::VectorXi bwork_;
};

/// Smallest |lambda_i + lambda_j| over the eigenvalues (wr + i wi): zero means
/// the Lyapunov operator X -> A X + X A^T is singular.
double min_eigenvalue_pair_sum(const Eigen::VectorXd& wr, const Eigen::VectorXd& wi);

}  // namespace qsddre::riccati
