// CARE by the extended-pencil generalized Schur method (see extended_pencil_care.hpp).
#include "solvers/riccati/care/extended_pencil_care.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "solvers/common/format.hpp"
#include "solvers/riccati/dense/lapack.hpp"

namespace qsddre::riccati {

namespace {

// dgges selectors: a generalized eigenvalue alpha / beta goes to the top-left
// block when its real part has the requested sign (beta = 0, an infinite
// eigenvalue, is never selected).
int select_stable(const double* alpha_real, const double* /*alpha_imag*/, const double* beta) {
  return *alpha_real * *beta < 0.0;
}
int select_anti_stable(const double* alpha_real, const double* /*alpha_imag*/, const double* beta) {
  return *alpha_real * *beta > 0.0;
}

}  // namespace

CareReport ExtendedPencilCare::solve(const Eigen::Ref<const Matrix>& A, const Eigen::Ref<const Matrix>& B,
                                     const Eigen::Ref<const Matrix>& Q, const Eigen::Ref<const Matrix>& R,
                                     const CareOptions& options, Eigen::Ref<Matrix> X) {
  const Eigen::Index n = A.rows(), m = B.cols(), n2 = 2 * n, size = n2 + m;
  if (A.cols() != n || B.rows() != n || Q.rows() != n || Q.cols() != n || R.rows() != m || R.cols() != m ||
      X.rows() != n || X.cols() != n)
    throw std::invalid_argument("ExtendedPencilCare: need A, Q, X n x n, B n x m, R m x m");
  CareReport report;
  // Scaling (as SB02OD): Q and R divided by sigma = ||Q||_1 + ||R||_1 scale the
  // costate, lambda' = lambda / sigma, so the pencil's root is X / sigma.
  auto one_norm = [](const auto& M) { return M.cwiseAbs().colwise().sum().maxCoeff(); };
  double sigma = one_norm(Q) + one_norm(R);
  if (!(sigma > 0.0) || !std::isfinite(sigma)) sigma = 1.0;
  // M = [[A, 0, B], [-Q, -A^T, 0], [0, B^T, R]] (Q, R scaled)
  extended_.setZero(size, size);
  extended_.topLeftCorner(n, n) = A;
  extended_.block(0, n2, n, m) = B;
  extended_.block(n, 0, n, n) = -Q / sigma;
  extended_.block(n, n, n, n) = -A.transpose();
  extended_.block(n2, n, m, n) = B.transpose();
  extended_.block(n2, n2, m, m) = R / sigma;
  if (!extended_.allFinite()) {
    report.status = CareStatus::NonFiniteIntermediate;
    report.message = "the extended pencil [[A, 0, B], [-Q, -A^T, 0], [0, B^T, R]] is not finite";
    return report;
  }
  // Compression: P^T [B; 0; R] = [R_w; 0]; rows m.. of P^T (M, N), first 2n columns.
  const Eigen::HouseholderQR<Matrix> qr(extended_.rightCols(m));
  const Matrix rotated_M = qr.householderQ().transpose() * extended_.leftCols(n2);
  Matrix N_columns = Matrix::Zero(size, n2);
  N_columns.topRows(n2).setIdentity();
  const Matrix rotated_N = qr.householderQ().transpose() * N_columns;
  compressed_M_ = rotated_M.bottomRows(n2);
  compressed_N_ = rotated_N.bottomRows(n2);
  const double m_norm = compressed_M_.stableNorm(), n_norm = compressed_N_.stableNorm();  // no overflow in the squares
  // QZ with the requested eigenvalues first.
  const bool stabilizing = options.root == RootSign::Stabilizing;
  const int order = static_cast<int>(n2), kn = static_cast<int>(n);
  right_vectors_.resize(n2, n2);
  alpha_real_.resize(n2);
  alpha_imag_.resize(n2);
  beta_.resize(n2);
  work_.resize(std::max<Eigen::Index>(8 * n2 + 16, 64) + 4 * n2 * 8);
  bwork_.resize(std::max<Eigen::Index>(1, n2));
  const int lwork = static_cast<int>(work_.size());
  int sdim = 0, info = 0, one = 1;
  double left_dummy = 0.0;
  dgges_("N", "V", "S", stabilizing ? &select_stable : &select_anti_stable, &order, compressed_M_.data(), &order,
         compressed_N_.data(), &order, &sdim, alpha_real_.data(), alpha_imag_.data(), beta_.data(), &left_dummy, &one,
         right_vectors_.data(), &order, work_.data(), &lwork, bwork_.data(), &info, 1, 1, 1);
  if (info != 0 && info != order + 2 && info != order + 3) {
    report.status = CareStatus::NotConverged;
    report.message =
        "QZ decomposition of the compressed extended pencil failed (dgges info = " + std::to_string(info) + ")";
    return report;
  }
  // Imaginary-axis test on every finite eigenvalue: |Re lambda| relative to ||Me|| / ||Ne||.
  const double axis_tolerance = options.imaginary_axis_tolerance * m_norm / std::max(n_norm, 1e-300);
  double closest_real = std::numeric_limits<double>::infinity(), closest_imag = 0.0;
  int infinite = 0;
  for (Eigen::Index i = 0; i < n2; ++i) {
    if (beta_(i) == 0.0) {
      ++infinite;
      continue;
    }
    const double real_part = alpha_real_(i) / beta_(i);
    if (std::abs(real_part) < std::abs(closest_real)) {
      closest_real = real_part;
      closest_imag = alpha_imag_(i) / beta_(i);
    }
  }
  if (std::abs(closest_real) <= axis_tolerance || info == order + 2 || info == order + 3 || sdim != kn) {
    report.status = CareStatus::HamiltonianImaginaryAxis;
    report.message = "extended Hamiltonian pencil: eigenvalue " + format_number(closest_real) +
                     (closest_imag < 0 ? " - " : " + ") + format_number(std::abs(closest_imag)) +
                     "i is the closest to the imaginary axis (tolerance " + format_number(axis_tolerance) + "); " +
                     std::to_string(sdim) + " of " + std::to_string(n2) + " eigenvalues selected, need " +
                     std::to_string(n) + (infinite > 0 ? ", " + std::to_string(infinite) + " infinite" : "") +
                     (info > order ? " (dgges info = " + std::to_string(info) + ": reordering failed)" : "");
    return report;
  }
  // X = U21 U11^-1  <=>  U11^T X^T = U21^T
  U11_ = right_vectors_.topLeftCorner(n, n);
  const double u11_norm = dlange_("1", &kn, &kn, U11_.data(), &kn, nullptr, 1);
  ipiv_.resize(n);
  iwork_.resize(n);
  gecon_work_.resize(4 * n);
  dgetrf_(&kn, &kn, U11_.data(), &kn, ipiv_.data(), &info);
  report.rcond_u11 = 0.0;
  if (info == 0)
    dgecon_("1", &kn, U11_.data(), &kn, &u11_norm, &report.rcond_u11, gecon_work_.data(), iwork_.data(), &info, 1);
  if (!(report.rcond_u11 >= options.min_rcond_u11)) {
    report.status = CareStatus::NoStabilizingSolution;
    report.message = "the " + std::string(stabilizing ? "stable" : "anti-stable") +
                     " deflating subspace of the extended pencil is not a graph over x: rcond(U11) = " +
                     format_number(report.rcond_u11) + " < " + format_number(options.min_rcond_u11);
    return report;
  }
  Xt_ = right_vectors_.block(n, 0, n, n).transpose();
  dgetrs_("T", &kn, &kn, U11_.data(), &kn, ipiv_.data(), Xt_.data(), &kn, &info, 1);
  X = (0.5 * sigma) * (Xt_ + Xt_.transpose());
  double abscissa = -std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < n; ++i) {
    const double real_part = alpha_real_(i) / beta_(i);
    abscissa = std::max(abscissa, stabilizing ? real_part : -real_part);
  }
  report.closed_loop_spectral_abscissa = abscissa;
  return report;
}

}  // namespace qsddre::riccati
