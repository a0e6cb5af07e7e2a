// CARE by the ordered Schur method and by Newton–Kleinman (see care.hpp).
#include "solvers/riccati/care.hpp"
#include "solvers/common/format.hpp"

#include <cmath>
#include <complex>
#include <sstream>
#include <stdexcept>

#include "solvers/riccati/care_residual.hpp"
#include "solvers/riccati/lapack.hpp"

namespace qsddre::riccati {

namespace {


// dgees selectors: eigenvalues that go to the top-left block T11.
int select_open_left_half_plane(const double* real_part, const double* /*imag_part*/) { return *real_part < 0.0; }
int select_open_right_half_plane(const double* real_part, const double* /*imag_part*/) { return *real_part > 0.0; }

void check_shapes(Eigen::Index n, const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::MatrixXd>& S,
                  const Eigen::Ref<const Eigen::MatrixXd>& Q, Eigen::Index x_rows, Eigen::Index x_cols) {
  if (A.cols() != n || S.rows() != n || S.cols() != n || Q.rows() != n || Q.cols() != n || x_rows != n ||
      x_cols != n)
    throw std::invalid_argument("CareSolver: A, S, Q, X must all be n x n");
}

}  // namespace

void CareSolver::resize(Eigen::Index n) {
  if (n == n_) return;
  n_ = n;
  const Eigen::Index n2 = 2 * n;
  H_.resize(n2, n2);
  T_.resize(n2, n2);
  U_.resize(n2, n2);
  for (Matrix* m : {&U11_, &Xt_, &residual_, &work_nn_, &closed_loop_, &lyap_rhs_, &X_iter_, &X_next_, &A_negated_})
    m->resize(n, n);
  wr_.resize(n2);
  wi_.resize(n2);
  work_.resize(std::max<Eigen::Index>(1, 8 * n2 + 64));  // dgees: >= 3 n2; generous, no query per call
  balance_scale_.resize(n2);
  gecon_work_.resize(std::max<Eigen::Index>(1, 4 * n));
  bwork_.resize(std::max<Eigen::Index>(1, n2));
  ipiv_.resize(std::max<Eigen::Index>(1, n));
  iwork_.resize(std::max<Eigen::Index>(1, n));
  lyapunov_.resize(n);
}

double CareSolver::relative_residual(const Eigen::Ref<const Matrix>& A, const Eigen::Ref<const Matrix>& S,
                                     const Eigen::Ref<const Matrix>& Q, const Eigen::Ref<const Matrix>& X) {
  resize(A.rows());
  return care_relative_residual(A, S, Q, X, work_nn_, residual_);
}

CareReport CareSolver::finish(const Eigen::Ref<const Matrix>& A, const Eigen::Ref<const Matrix>& S,
                              const Eigen::Ref<const Matrix>& Q, const CareOptions& options, Eigen::Ref<Matrix> X,
                              CareReport report) {
  report.relative_residual = relative_residual(A, S, Q, X);
  if (!(report.relative_residual <= options.max_relative_residual)) {
    report.status = RiccatiStatus::InaccurateResult;
    report.message = "CARE relative residual ||A^T X + X A - X S X + Q||_F / ||X||_F = " +
                     format_number(report.relative_residual) + " exceeds " + format_number(options.max_relative_residual);
  }
  return report;
}

CareReport CareSolver::solve_schur(const Eigen::Ref<const Matrix>& A, const Eigen::Ref<const Matrix>& S,
                                   const Eigen::Ref<const Matrix>& Q, const CareOptions& options,
                                   Eigen::Ref<Matrix> X) {
  resize(A.rows());
  check_shapes(n_, A, S, Q, X.rows(), X.cols());
  CareReport report;
  const int n = static_cast<int>(n_);
  const int n2 = 2 * n;
  // H = [[A, -S], [-Q, -A^T]]
  H_.topLeftCorner(n_, n_) = A;
  H_.topRightCorner(n_, n_) = -S;
  H_.bottomLeftCorner(n_, n_) = -Q;
  H_.bottomRightCorner(n_, n_) = -A.transpose();
  const double h_norm = H_.norm();
  // LAPACK must not see Inf/NaN (dgebal stops the process on them): finite
  // input can still overflow in S = B R^-1 B^T.
  if (!H_.allFinite()) {
    report.status = RiccatiStatus::NonFiniteIntermediate;
    report.message = "the Hamiltonian [[A, -S], [-Q, -A^T]] is not finite (S = B R^-1 B^T overflowed: ||S||_F = " +
                     format_number(S.norm()) + ")";
    return report;
  }
  T_ = H_;
  int ilo = 1;
  int ihi = n2;
  int info = 0;
  if (options.balancing == Balancing::On) dgebal_("S", &n2, T_.data(), &n2, &ilo, &ihi, balance_scale_.data(), &info, 1);
  const bool stabilizing = options.root == RootSign::Stabilizing;
  const int lwork = static_cast<int>(work_.size());
  int sdim = 0;
  dgees_("V", "S", stabilizing ? &select_open_left_half_plane : &select_open_right_half_plane, &n2, T_.data(), &n2,
         &sdim, wr_.data(), wi_.data(), U_.data(), &n2, work_.data(), &lwork, bwork_.data(), &info, 1, 1);
  if (info != 0 && info != n2 + 2) {
    report.status = RiccatiStatus::NotConverged;
    report.message = "real Schur decomposition of the Hamiltonian failed (dgees info = " + std::to_string(info) + ")";
    return report;
  }
  // Imaginary-axis test on all 2n eigenvalues.
  Eigen::Index closest = 0;
  (wr_.cwiseAbs()).minCoeff(&closest);
  const double axis_tolerance = options.imaginary_axis_tolerance * h_norm;
  if (std::abs(wr_(closest)) <= axis_tolerance || info == n2 + 2 || sdim != n) {
    report.status = RiccatiStatus::HamiltonianImaginaryAxis;
    report.message = "Hamiltonian eigenvalue " + format_number(wr_(closest)) + (wi_(closest) < 0 ? " - " : " + ") +
                     format_number(std::abs(wi_(closest))) + "i lies within " + format_number(axis_tolerance) +
                     " of the imaginary axis (tolerance " + format_number(options.imaginary_axis_tolerance) +
                     " * ||H||_F); " + std::to_string(sdim) + " of " + std::to_string(n2) +
                     " eigenvalues selected, need " + std::to_string(n);
    return report;
  }
  if (options.balancing == Balancing::On)
    dgebak_("S", "R", &n2, &ilo, &ihi, balance_scale_.data(), &n, U_.data(), &n2, &info, 1, 1);
  // X = U21 U11^-1  <=>  U11^T X^T = U21^T
  U11_ = U_.topLeftCorner(n_, n_);
  const double u11_norm = dlange_("1", &n, &n, U11_.data(), &n, nullptr, 1);
  dgetrf_(&n, &n, U11_.data(), &n, ipiv_.data(), &info);
  report.rcond_u11 = 0.0;
  if (info == 0) {
    dgecon_("1", &n, U11_.data(), &n, &u11_norm, &report.rcond_u11, gecon_work_.data(), iwork_.data(), &info, 1);
  }
  if (!(report.rcond_u11 >= options.min_rcond_u11)) {
    report.status = RiccatiStatus::NoStabilizingSolution;
    report.message = "basis U11 of the " + std::string(stabilizing ? "stable" : "anti-stable") +
                     " invariant subspace is singular: rcond(U11) = " + format_number(report.rcond_u11) + " < " +
                     format_number(options.min_rcond_u11);
    return report;
  }
  Xt_ = U_.bottomLeftCorner(n_, n_).transpose();
  dgetrs_("T", &n, &n, U11_.data(), &n, ipiv_.data(), Xt_.data(), &n, &info, 1);
  X = 0.5 * (Xt_ + Xt_.transpose());
  const auto selected = wr_.head(n_);
  report.closed_loop_spectral_abscissa = stabilizing ? selected.maxCoeff() : -selected.minCoeff();
  return finish(A, S, Q, options, X, std::move(report));
}

CareReport CareSolver::solve_newton(const Eigen::Ref<const Matrix>& A, const Eigen::Ref<const Matrix>& S,
                                    const Eigen::Ref<const Matrix>& Q, const Eigen::Ref<const Matrix>& X0,
                                    const CareOptions& options, Eigen::Ref<Matrix> X) {
  resize(A.rows());
  check_shapes(n_, A, S, Q, X.rows(), X.cols());
  check_shapes(n_, A, S, Q, X0.rows(), X0.cols());
  const bool stabilizing = options.root == RootSign::Stabilizing;
  X_iter_ = X0;
  int iteration = 0;
  bool converged = false;
  double abscissa = std::numeric_limits<double>::quiet_NaN();
  while (iteration < options.max_newton_iterations) {
    ++iteration;
    // Kleinman: (A - S X_k)^T X + X (A - S X_k) + Q + X_k S X_k = 0
    closed_loop_ = A;
    closed_loop_.noalias() -= S * X_iter_;
    work_nn_.noalias() = S * X_iter_;
    lyap_rhs_ = Q;
    lyap_rhs_.noalias() += X_iter_.transpose() * work_nn_;
    work_nn_ = closed_loop_.transpose();
    const LyapunovReport lyap = lyapunov_.solve(work_nn_, lyap_rhs_, X_next_);
    if (!lyap.ok()) break;
    // The Schur form of (A - S X_k)^T gives the closed-loop spectrum of the iterate.
    abscissa = stabilizing ? lyapunov_.eigenvalues_real().maxCoeff() : -lyapunov_.eigenvalues_real().minCoeff();
    if (!(abscissa < 0.0)) break;  // iterate left the requested root's basin: Newton would find another root
    const double step = (X_next_ - X_iter_).norm();
    X_iter_ = X_next_;
    if (!std::isfinite(step)) break;
    if (step <= options.newton_step_tolerance * X_iter_.norm()) {
      converged = true;
      break;
    }
  }
  if (converged) {
    X = X_iter_;
    CareReport report;
    report.iterations = iteration;
    report.closed_loop_spectral_abscissa = abscissa;
    report = finish(A, S, Q, options, X, std::move(report));
    if (report.ok()) return report;
  }
  CareReport report = solve_schur(A, S, Q, options, X);
  report.iterations = iteration;
  report.fell_back = true;
  return report;
}

CareReport CareSolver::solve_negative_root_paper(const Eigen::Ref<const Matrix>& A, const Eigen::Ref<const Matrix>& S,
                                                 const Eigen::Ref<const Matrix>& Q, const CareOptions& options,
                                                 Eigen::Ref<Matrix> X) {
  resize(A.rows());
  A_negated_ = -A;
  CareOptions stabilizing = options;
  stabilizing.root = RootSign::Stabilizing;
  CareReport report = solve_schur(A_negated_, S, Q, stabilizing, X);  // K_n^+
  if (report.ok()) {
    X = -X;  // K_ss^- = -K_n^+
    report.relative_residual = relative_residual(A, S, Q, X);
  }
  return report;
}

}  // namespace qsddre::riccati
