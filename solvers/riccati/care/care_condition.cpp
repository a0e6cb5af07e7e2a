// CARE condition number and forward error bound (see care_condition.hpp).
#include "solvers/riccati/care/care_condition.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "solvers/common/format.hpp"
#include "solvers/riccati/dense/lapack.hpp"

namespace qsddre::riccati {

namespace {

int select_none(const double* /*real_part*/, const double* /*imag_part*/) {
  return 0;
}

double one_norm(const Eigen::MatrixXd& M) {
  return M.cwiseAbs().colwise().sum().maxCoeff();
}

}  // namespace

void CareConditionEstimator::solve_omega(Matrix& Z, bool transposed) {
  // Ac = U T U^T: Omega(Z) = C  <=>  T^T Y + Y T = U^T C U, Z = U Y U^T;
  // the adjoint Ac Z + Z Ac^T = C  <=>  T Y + Y T^T = U^T C U.
  const int n = static_cast<int>(n_), plus = 1;
  scratch_.noalias() = U_.transpose() * Z;
  Z.noalias() = scratch_ * U_;
  double scale = 1.0;
  int info = 0;
  dtrsyl_(transposed ? "N" : "T", transposed ? "T" : "N", &plus, &n, &n, T_.data(), &n, T_.data(), &n, Z.data(), &n,
          &scale, &info, 1, 1);
  scratch_.noalias() = U_ * Z;
  Z.noalias() = scratch_ * U_.transpose();
  if (scale != 1.0) Z /= scale;
  ++solves_;
}

template <class Apply>
double CareConditionEstimator::estimate_norm(Apply&& apply) {
  const int size = static_cast<int>(n_ * n_);
  vector_.resize(n_, n_);
  work_.resize(n_, n_);
  isgn_.resize(size);
  double estimate = 0.0;
  int kase = 0;
  std::array<int, 3> isave{};
  for (;;) {
    dlacn2_(&size, work_.data(), vector_.data(), isgn_.data(), &estimate, &kase, isave.data());
    if (kase == 0) return estimate;
    apply(vector_, kase == 2);
  }
}

CareConditionReport CareConditionEstimator::estimate(const Eigen::Ref<const Matrix>& A,
                                                     const Eigen::Ref<const Matrix>& S,
                                                     const Eigen::Ref<const Matrix>& Q,
                                                     const Eigen::Ref<const Matrix>& X) {
  CareConditionReport report;
  n_ = A.rows();
  solves_ = 0;
  const int n = static_cast<int>(n_);
  const Matrix closed_loop = A - S * X;
  // Residual first: it is reported whatever the conditioning.
  const Matrix residual = A.transpose() * X + X * A + Q - X * S * X;
  report.relative_residual = residual.norm() / std::max({X.norm(), Q.norm(), std::numeric_limits<double>::min()});
  if (!closed_loop.allFinite()) {
    report.message = "closed loop A - S X is not finite";
    return report;
  }
  T_ = closed_loop;
  U_.resize(n_, n_);
  scratch_.resize(n_, n_);
  Eigen::VectorXd wr(n_), wi(n_), dgees_work(std::max<Eigen::Index>(1, 8 * n_ + 64));
  Eigen::VectorXi bwork(std::max<Eigen::Index>(1, n_));
  const int lwork = static_cast<int>(dgees_work.size());
  int sdim = 0, info = 0;
  dgees_("V", "N", &select_none, &n, T_.data(), &n, &sdim, wr.data(), wi.data(), U_.data(), &n, dgees_work.data(),
         &lwork, bwork.data(), &info, 1, 1);
  if (info != 0) {
    report.message =
        "real Schur decomposition of the closed loop A - S X failed (dgees info = " + std::to_string(info) + ")";
    return report;
  }
  Eigen::Index closest = 0;
  wr.cwiseAbs().minCoeff(&closest);
  report.closest_eigenvalue_real = wr(closest);
  report.closest_eigenvalue_imag = wi(closest);
  report.closed_loop_norm = closed_loop.norm();
  // sep = 1 / ||Omega^-1||_1
  const double omega_inverse_norm = estimate_norm([this](Matrix& Z, bool transposed) { solve_omega(Z, transposed); });
  if (!(omega_inverse_norm > 0.0) || !std::isfinite(omega_inverse_norm)) {
    report.message = "the Lyapunov operator of the closed loop is singular (sep = 0): the root is not isolated";
    report.sep = 0.0;
    report.reciprocal_condition = 0.0;
    report.forward_error_bound = 1.0;
    return report;
  }
  report.sep = 1.0 / omega_inverse_norm;
  // ||Theta||: Theta(Z) = Omega^-1(Z^T X + X Z), Theta^T(Y) = X (W + W^T), W = Omega^-T(Y).
  report.theta_norm = estimate_norm([this, &X](Matrix& Z, bool transposed) {
    if (!transposed) {
      Matrix rhs = Z.transpose() * X;
      rhs.noalias() += X * Z;
      Z = rhs;
      solve_omega(Z, false);
    } else {
      solve_omega(Z, true);
      const Matrix symmetric_sum = Z + Z.transpose();
      Z.noalias() = X * symmetric_sum;
    }
  });
  // ||Pi|| over symmetric arguments (a perturbation of S is symmetric; over
  // general ones Omega^-1 on the skew-symmetric part can dominate, CAREX 1.6:
  // 1.4e12 against 1.7e9): Pi(sym(Z)) with sym(Z) = (Z + Z^T) / 2, whose
  // adjoint is sym(X Omega^-T(Y) X).
  report.pi_norm = estimate_norm([this, &X](Matrix& Z, bool transposed) {
    if (!transposed) {
      const Matrix symmetric_part = 0.5 * (Z + Z.transpose());
      Z.noalias() = X * symmetric_part * X;
      solve_omega(Z, false);
    } else {
      solve_omega(Z, true);
      const Matrix product = X * Z * X;
      Z = 0.5 * (product + product.transpose());
    }
  });
  // reciprocal condition = sep ||X|| / (||Q|| + sep ||A|| ||Theta|| + sep ||S|| ||Pi||) (1-norms)
  const double x_norm = one_norm(X), a_norm = one_norm(A), s_norm = one_norm(S), q_norm = one_norm(Q);
  const double denominator = q_norm + report.sep * (a_norm * report.theta_norm + s_norm * report.pi_norm);
  const double numerator = report.sep * x_norm;
  report.reciprocal_condition = numerator >= denominator ? 1.0 : numerator / denominator;
  // FERR: |R| plus the rounding bound E, then || |Omega^-1| w ||_inf.
  constexpr double eps = std::numeric_limits<double>::epsilon();
  const Matrix abs_X = X.cwiseAbs(), abs_closed_loop = closed_loop.cwiseAbs();
  const Matrix weight =
      residual.cwiseAbs() +
      eps * (4.0 * Q.cwiseAbs() +
             static_cast<double>(n + 4) * (abs_closed_loop.transpose() * abs_X + abs_X * abs_closed_loop) +
             static_cast<double>(2 * (n + 1)) * (abs_X * S.cwiseAbs() * abs_X));
  // dlacn2 on B = diag(w) M^T (M = Omega^-1 on vec): B x = w o Omega^-T(x), B^T x = Omega^-1(w o x).
  const double weighted_norm = estimate_norm([this, &weight](Matrix& Z, bool transposed) {
    if (!transposed) {
      solve_omega(Z, true);
      Z = Z.cwiseProduct(weight);
    } else {
      Z = Z.cwiseProduct(weight);
      solve_omega(Z, false);
    }
  });
  const double x_max = abs_X.maxCoeff();
  report.forward_error_bound = x_max > 0.0 ? weighted_norm / x_max : (weighted_norm > 0.0 ? 1.0 : 0.0);
  report.lyapunov_solves = solves_;
  report.ok = std::isfinite(report.forward_error_bound) && std::isfinite(report.reciprocal_condition);
  if (!report.ok) report.message = "condition estimate not finite: FERR " + format_number(report.forward_error_bound);
  return report;
}

}  // namespace qsddre::riccati
