// Bartels–Stewart Lyapunov solver (lyapunov_solver.hpp).
#include "solvers/riccati/lyapunov/lyapunov_solver.hpp"

#include <cmath>
#include <complex>
#include <limits>
#include <sstream>

#include "solvers/common/format.hpp"
#include "solvers/riccati/dense/lapack.hpp"

namespace qsddre::riccati {

std::string_view to_string(LyapunovStatus status) {
  switch (status) {
    case LyapunovStatus::Success:
      return "success";
    case LyapunovStatus::SchurNotConverged:
      return "schur-not-converged";
    case LyapunovStatus::SingularOperator:
      return "singular-lyapunov-operator";
    case LyapunovStatus::NonFiniteIntermediate:
      return "non-finite-intermediate";
  }
  return "unknown";
}

double min_eigenvalue_pair_sum(const Eigen::VectorXd& wr, const Eigen::VectorXd& wi) {
  double smallest = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < wr.size(); ++i)
    for (Eigen::Index j = i; j < wr.size(); ++j)
      smallest = std::min(smallest, std::abs(std::complex<double>(wr(i) + wr(j), wi(i) + wi(j))));
  return smallest;
}

void LyapunovSolver::resize(Eigen::Index n) {
  if (n == n_) return;
  n_ = n;
  V_.resize(n, n);
  T_.resize(n, n);
  work_matrix_.resize(n, n);
  Y_.resize(n, n);
  wr_.resize(n);
  wi_.resize(n);
  bwork_.resize(std::max<Eigen::Index>(n, 1));
  // dgees workspace: 3n is the documented minimum; a generous fixed size
  // avoids a workspace query per call.
  work_.resize(std::max<Eigen::Index>(1, 8 * n + 64));
}

LyapunovReport LyapunovSolver::factorize(const Eigen::Ref<const Matrix>& A) {
  resize(A.rows());
  LyapunovReport report;
  if (!A.allFinite()) {  // LAPACK must not see Inf/NaN
    report.status = LyapunovStatus::NonFiniteIntermediate;
    report.message = "the Lyapunov matrix is not finite (||A||_F = " + format_number(A.norm()) + ")";
    return report;
  }
  T_ = A;
  const int n = static_cast<int>(n_);
  const int lwork = static_cast<int>(work_.size());
  int sdim = 0;
  int info = 0;
  dgees_("V", "N", nullptr, &n, T_.data(), &n, &sdim, wr_.data(), wi_.data(), V_.data(), &n, work_.data(), &lwork,
         bwork_.data(), &info, 1, 1);
  if (info != 0) {
    report.status = LyapunovStatus::SchurNotConverged;
    report.message =
        "real Schur decomposition of the Lyapunov matrix failed (dgees info = " + std::to_string(info) + ")";
  }
  return report;
}

LyapunovReport LyapunovSolver::solve_schur_coordinates(const Eigen::Ref<const Matrix>& C_schur, Eigen::Ref<Matrix> Y) {
  LyapunovReport report;
  Y = -C_schur;
  const int n = static_cast<int>(n_);
  const int isgn = 1;
  int info = 0;
  // T Y + Y T^T = scale * (-Ct)
  dtrsyl_("N", "T", &isgn, &n, &n, T_.data(), &n, T_.data(), &n, Y.data(), &n, &report.scale, &info, 1, 1);
  if (info == 1) {
    report.status = LyapunovStatus::SingularOperator;
    report.message = "Lyapunov operator is singular: min |lambda_i + lambda_j| of A = " +
                     format_number(min_eigenvalue_pair_sum(wr_, wi_));
    return report;
  }
  if (report.scale != 1.0) Y /= report.scale;
  if (report.scale < 1.0 || !Y.allFinite()) {
    report.status = LyapunovStatus::SingularOperator;
    report.message = "Lyapunov solution overflows: dtrsyl scale = " + format_number(report.scale) +
                     ", min |lambda_i + lambda_j| of A = " + format_number(min_eigenvalue_pair_sum(wr_, wi_));
  }
  return report;
}

LyapunovReport LyapunovSolver::solve_factored(const Eigen::Ref<const Matrix>& C, Eigen::Ref<Matrix> X) {
  if (!C.allFinite()) {
    LyapunovReport report;
    report.status = LyapunovStatus::NonFiniteIntermediate;
    report.message = "the Lyapunov right-hand side is not finite (||C||_F = " + format_number(C.norm()) + ")";
    return report;
  }
  work_matrix_.noalias() = C * V_;
  Y_.noalias() = V_.transpose() * work_matrix_;
  LyapunovReport report = solve_schur_coordinates(Y_, Y_);
  if (!report.ok()) return report;
  work_matrix_.noalias() = V_ * Y_;
  X.noalias() = work_matrix_ * V_.transpose();
  work_matrix_ = 0.5 * (X + X.transpose());
  X = work_matrix_;
  return report;
}

LyapunovReport LyapunovSolver::solve(const Eigen::Ref<const Matrix>& A, const Eigen::Ref<const Matrix>& C,
                                     Eigen::Ref<Matrix> X, ResidualCheck check) {
  if (A.rows() != A.cols() || C.rows() != A.rows() || C.cols() != A.rows() || X.rows() != A.rows() ||
      X.cols() != A.rows())
    throw std::invalid_argument("LyapunovSolver::solve: A, C, X must be square of the same order");
  LyapunovReport report = factorize(A);
  if (!report.ok()) return report;
  report = solve_factored(C, X);
  if (report.ok() && check == ResidualCheck::Compute) {
    const Matrix residual = A * X + X * A.transpose() + C;
    report.relative_residual =
        residual.norm() / std::max(2.0 * A.norm() * X.norm() + C.norm(), std::numeric_limits<double>::min());
  }
  return report;
}

}  // namespace qsddre::riccati
