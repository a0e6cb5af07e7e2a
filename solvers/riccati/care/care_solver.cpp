// CARE by the ordered Schur method and by Newton–Kleinman (see care_solver.hpp).
#include "solvers/riccati/care/care_solver.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>

#include "solvers/common/format.hpp"
#include "solvers/riccati/care/care_residual.hpp"
#include "solvers/riccati/dense/lapack.hpp"

namespace qsddre::riccati {

std::string_view to_string(CareStatus status) {
  switch (status) {
    case CareStatus::Success:
      return "success";
    case CareStatus::HamiltonianImaginaryAxis:
      return "hamiltonian-imaginary-axis";
    case CareStatus::NoStabilizingSolution:
      return "no-stabilizing-solution";
    case CareStatus::NotConverged:
      return "not-converged";
    case CareStatus::InaccurateResult:
      return "inaccurate-result";
    case CareStatus::NonFiniteIntermediate:
      return "non-finite-intermediate";
  }
  return "unknown";
}

namespace {

// dgees selectors: eigenvalues that go to the top-left block T11.
int select_open_left_half_plane(const double* real_part, const double* /*imag_part*/) {
  return *real_part < 0.0;
}
int select_open_right_half_plane(const double* real_part, const double* /*imag_part*/) {
  return *real_part > 0.0;
}

void check_shapes(Eigen::Index n, const Eigen::Ref<const Eigen::MatrixXd>& A,
                  const Eigen::Ref<const Eigen::MatrixXd>& S, const Eigen::Ref<const Eigen::MatrixXd>& Q,
                  Eigen::Index x_rows, Eigen::Index x_cols) {
  if (A.cols() != n || S.rows() != n || S.cols() != n || Q.rows() != n || Q.cols() != n || x_rows != n || x_cols != n)
    throw std::invalid_argument("CareSolver: A, S, Q, X must all be n x n");
}

std::string residual_refusal(double relative_residual, const CareOptions& options) {
  return "CARE relative residual ||A^T X + X A - X S X + Q||_F / ||X||_F = " + format_number(relative_residual) +
         " exceeds " + format_number(options.max_relative_residual);
}

}  // namespace

void CareSolver::resize(Eigen::Index n) {
  if (n == n_) return;
  n_ = n;
  const Eigen::Index n2 = 2 * n;
  H_.resize(n2, n2);
  T_.resize(n2, n2);
  U_.resize(n2, n2);
  for (Matrix* m : {&U11_, &Xt_, &residual_, &work_nn_, &closed_loop_, &lyap_rhs_, &X_iter_, &X_next_, &A_negated_,
                    &group_A_, &group_S_, &group_Q_, &group_X_, &assembled_X_})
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
    report.status = CareStatus::InaccurateResult;
    report.message = residual_refusal(report.relative_residual, options);
  }
  return report;
}

double CareSolver::closed_loop_lyapunov(const Eigen::Ref<const Matrix>& A, const Eigen::Ref<const Matrix>& S,
                                        const Eigen::Ref<const Matrix>& X, const Eigen::Ref<const Matrix>& C,
                                        RootSign root, Eigen::Ref<Matrix> Y) {
  closed_loop_ = A;
  closed_loop_.noalias() -= S * X;
  work_nn_ = closed_loop_.transpose();
  if (!lyapunov_.solve(work_nn_, C, Y).ok()) return std::numeric_limits<double>::quiet_NaN();
  // The Schur form of Ac^T gives the closed-loop spectrum of X.
  const auto& eigenvalues_real = lyapunov_.eigenvalues_real();
  return root == RootSign::Stabilizing ? eigenvalues_real.maxCoeff() : -eigenvalues_real.minCoeff();
}

CareReport CareSolver::finish_with_refinement(const Eigen::Ref<const Matrix>& A, const Eigen::Ref<const Matrix>& S,
                                              const Eigen::Ref<const Matrix>& Q, const CareOptions& options,
                                              Eigen::Ref<Matrix> X, CareReport report) {
  report = finish(A, S, Q, options, X, std::move(report));
  if (report.status != CareStatus::InaccurateResult || options.max_refinement_steps <= 0) return report;
  // Newton refinement in correction form: with R(X) the residual and
  // Ac = A - S X, R(X + D) = R(X) + Ac^T D + D Ac - D S D, so D from the
  // Lyapunov equation Ac^T D + D Ac + R(X) = 0 removes R to first order. D is
  // computed relative to its own size, not to X's: rounding in the Schur root
  // is removed even where ||X|| is small against ||A|| (CAREX 18). residual_
  // holds R(X) from finish().
  const double unrefined_residual = report.relative_residual;
  double best_residual = unrefined_residual;
  X_iter_ = X;
  for (int step = 1; step <= options.max_refinement_steps; ++step) {
    const double abscissa = closed_loop_lyapunov(A, S, X_iter_, residual_, options.root, X_next_);  // X_next_ = D
    if (!(abscissa < 0.0)) break;  // no solution, or not (no longer) the requested root's closed loop
    X_next_ += X_iter_;            // D and X_iter_ exactly symmetric, so is their sum
    const double residual = relative_residual(A, S, Q, X_next_);  // residual_ = R(X_next_)
    if (!(residual < best_residual)) break;                       // rounding level reached: no further gain
    best_residual = residual;
    X_iter_ = X_next_;
    report.refinement_steps = step;
    report.closed_loop_spectral_abscissa = abscissa;  // of the iterate the step started from
    if (residual <= options.max_relative_residual) break;
  }
  if (report.refinement_steps == 0) return report;
  X = X_iter_;
  report.relative_residual = best_residual;
  if (best_residual <= options.max_relative_residual) {
    report.status = CareStatus::Success;
    report.message.clear();
  } else {
    report.message = residual_refusal(best_residual, options) + " after " + std::to_string(report.refinement_steps) +
                     " Newton refinement steps (" + format_number(unrefined_residual) + " before)";
  }
  return report;
}

CareReport CareSolver::solve_schur(const Eigen::Ref<const Matrix>& A, const Eigen::Ref<const Matrix>& S,
                                   const Eigen::Ref<const Matrix>& Q, const CareOptions& options,
                                   Eigen::Ref<Matrix> X) {
  resize(A.rows());
  check_shapes(n_, A, S, Q, X.rows(), X.cols());
  // i - j coupled where any of A, S, Q has a nonzero (i, j) entry (find() sees (j, i) as well)
  const int groups =
      options.decoupling == Decoupling::On && n_ > 1
          ? groups_.find(
                n_, [&](Eigen::Index i, Eigen::Index j) { return A(i, j) != 0.0 || S(i, j) != 0.0 || Q(i, j) != 0.0; })
          : 1;
  if (groups == 1) {
    CareReport report = schur_core(A, S, Q, options, X);
    return report.ok() ? finish_with_refinement(A, S, Q, options, X, std::move(report)) : report;
  }
  CareReport report;
  report.decoupled_groups = groups;
  report.rcond_u11 = std::numeric_limits<double>::infinity();
  report.closed_loop_spectral_abscissa = -std::numeric_limits<double>::infinity();
  assembled_X_.setZero();
  // A group whose A, S, Q equal an earlier group's entry for entry (the
  // quadrotor's translation axes; the x and y axes of a symmetric airframe)
  // has that group's root: copied, not recomputed.
  for (int g = 0; g < groups; ++g) {
    const auto states = groups_.states(g);
    const Eigen::Index k = states.size();
    int twin = 0;
    while (twin < g && !groups_.same_blocks(g, twin, A, S, Q)) ++twin;
    if (twin < g) {
      groups_.copy_block(g, twin, assembled_X_);
      ++report.repeated_groups;
      continue;
    }
    Eigen::Map<Matrix> group_A(group_A_.data(), k, k), group_S(group_S_.data(), k, k), group_Q(group_Q_.data(), k, k),
        group_X(group_X_.data(), k, k);
    group_A = A(states, states);
    group_S = S(states, states);
    group_Q = Q(states, states);
    CareReport part = schur_core(group_A, group_S, group_Q, options, group_X);
    if (!part.ok()) {
      part.message = groups_.describe(g) + ": " + part.message;
      part.decoupled_groups = groups;
      return part;
    }
    assembled_X_(states, states) = group_X;
    report.rcond_u11 = std::min(report.rcond_u11, part.rcond_u11);
    report.closed_loop_spectral_abscissa =
        std::max(report.closed_loop_spectral_abscissa, part.closed_loop_spectral_abscissa);
  }
  X = assembled_X_;
  return finish_with_refinement(A, S, Q, options, X, std::move(report));
}

CareReport CareSolver::schur_core(const Eigen::Ref<const Matrix>& A, const Eigen::Ref<const Matrix>& S,
                                  const Eigen::Ref<const Matrix>& Q, const CareOptions& options, Eigen::Ref<Matrix> X) {
  CareReport report;
  const Eigen::Index k = A.rows();
  const int n = static_cast<int>(k);
  const int n2 = 2 * n;
  Eigen::Map<Matrix> H(H_.data(), n2, n2), T(T_.data(), n2, n2), U(U_.data(), n2, n2), U11(U11_.data(), k, k),
      Xt(Xt_.data(), k, k);
  const auto wr = wr_.head(n2), wi = wi_.head(n2);
  // H = [[A, -S], [-Q, -A^T]]
  H.topLeftCorner(k, k) = A;
  H.topRightCorner(k, k) = -S;
  H.bottomLeftCorner(k, k) = -Q;
  H.bottomRightCorner(k, k) = -A.transpose();
  const double h_norm = H.norm();
  // LAPACK must not see Inf/NaN (dgebal stops the process on them): finite
  // input can still overflow in S = B R^-1 B^T.
  if (!H.allFinite()) {
    report.status = CareStatus::NonFiniteIntermediate;
    report.message = "the Hamiltonian [[A, -S], [-Q, -A^T]] is not finite (S = B R^-1 B^T overflowed: ||S||_F = " +
                     format_number(S.norm()) + ")";
    return report;
  }
  T = H;
  int ilo = 1;
  int ihi = n2;
  int info = 0;
  if (options.balancing == Balancing::On) dgebal_("S", &n2, T.data(), &n2, &ilo, &ihi, balance_scale_.data(), &info, 1);
  const bool stabilizing = options.root == RootSign::Stabilizing;
  const int lwork = static_cast<int>(work_.size());
  int sdim = 0;
  dgees_("V", "S", stabilizing ? &select_open_left_half_plane : &select_open_right_half_plane, &n2, T.data(), &n2,
         &sdim, wr_.data(), wi_.data(), U.data(), &n2, work_.data(), &lwork, bwork_.data(), &info, 1, 1);
  if (info != 0 && info != n2 + 2) {
    report.status = CareStatus::NotConverged;
    report.message = "real Schur decomposition of the Hamiltonian failed (dgees info = " + std::to_string(info) + ")";
    return report;
  }
  // Imaginary-axis test on all 2n eigenvalues.
  Eigen::Index closest = 0;
  (wr.cwiseAbs()).minCoeff(&closest);
  const double axis_tolerance = options.imaginary_axis_tolerance * h_norm;
  if (std::abs(wr(closest)) <= axis_tolerance || info == n2 + 2 || sdim != n) {
    report.status = CareStatus::HamiltonianImaginaryAxis;
    report.message = "Hamiltonian eigenvalue " + format_number(wr(closest)) + (wi(closest) < 0 ? " - " : " + ") +
                     format_number(std::abs(wi(closest))) + "i lies within " + format_number(axis_tolerance) +
                     " of the imaginary axis (tolerance " + format_number(options.imaginary_axis_tolerance) +
                     " * ||H||_F); " + std::to_string(sdim) + " of " + std::to_string(n2) +
                     " eigenvalues selected, need " + std::to_string(n);
    return report;
  }
  if (options.balancing == Balancing::On)
    dgebak_("S", "R", &n2, &ilo, &ihi, balance_scale_.data(), &n, U.data(), &n2, &info, 1, 1);
  // X = U21 U11^-1  <=>  U11^T X^T = U21^T
  U11 = U.topLeftCorner(k, k);
  const double u11_norm = dlange_("1", &n, &n, U11.data(), &n, nullptr, 1);
  dgetrf_(&n, &n, U11.data(), &n, ipiv_.data(), &info);
  report.rcond_u11 = 0.0;
  if (info == 0) {
    dgecon_("1", &n, U11.data(), &n, &u11_norm, &report.rcond_u11, gecon_work_.data(), iwork_.data(), &info, 1);
  }
  if (!(report.rcond_u11 >= options.min_rcond_u11)) {
    report.status = CareStatus::NoStabilizingSolution;
    report.message = "basis U11 of the " + std::string(stabilizing ? "stable" : "anti-stable") +
                     " invariant subspace is singular: rcond(U11) = " + format_number(report.rcond_u11) + " < " +
                     format_number(options.min_rcond_u11);
    return report;
  }
  Xt = U.bottomLeftCorner(k, k).transpose();
  dgetrs_("T", &n, &n, U11.data(), &n, ipiv_.data(), Xt.data(), &n, &info, 1);
  X = 0.5 * (Xt + Xt.transpose());
  const auto selected = wr.head(k);
  report.closed_loop_spectral_abscissa = stabilizing ? selected.maxCoeff() : -selected.minCoeff();
  return report;
}

CareReport CareSolver::solve_newton(const Eigen::Ref<const Matrix>& A, const Eigen::Ref<const Matrix>& S,
                                    const Eigen::Ref<const Matrix>& Q, const Eigen::Ref<const Matrix>& X0,
                                    const CareOptions& options, Eigen::Ref<Matrix> X) {
  resize(A.rows());
  check_shapes(n_, A, S, Q, X.rows(), X.cols());
  check_shapes(n_, A, S, Q, X0.rows(), X0.cols());
  X_iter_ = X0;
  int iteration = 0;
  bool converged = false;
  double abscissa = std::numeric_limits<double>::quiet_NaN();
  while (iteration < options.max_newton_iterations) {
    ++iteration;
    // Kleinman: (A - S X_k)^T X + X (A - S X_k) + Q + X_k S X_k = 0
    work_nn_.noalias() = S * X_iter_;
    lyap_rhs_ = Q;
    lyap_rhs_.noalias() += X_iter_.transpose() * work_nn_;
    abscissa = closed_loop_lyapunov(A, S, X_iter_, lyap_rhs_, options.root, X_next_);
    if (!(abscissa < 0.0)) break;  // no solution, or the iterate left the requested root's basin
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
