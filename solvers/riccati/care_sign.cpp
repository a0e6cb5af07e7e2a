// Both CARE roots from the matrix sign function (see care_sign.hpp).
#include "solvers/riccati/care_sign.hpp"

#include <cmath>

#include "solvers/common/format.hpp"
#include "solvers/riccati/care_residual.hpp"
#include "solvers/riccati/small_inverse.hpp"
#include "solvers/riccati/small_least_squares.hpp"
#include "solvers/riccati/small_product.hpp"

namespace qsddre::riccati {

namespace {
constexpr double kUnitRoundoff = std::numeric_limits<double>::epsilon();
// Newton–Schulz converges (quadratically) for ||I - Z^2|| < 1; a quarter
// leaves margin for the 1-norm not being the norm the bound holds in.
constexpr double kSchulzBall = 0.25;
// Below this relative update the iteration is in its quadratic regime: one
// more step reaches rounding level (1e-8 squared), then it stops.
constexpr double kQuadraticRegime = 1e-8;
// Relative Newton step below which Z is tested for the Newton–Schulz ball.
constexpr double kTryNewtonSchulz = 0.3;

}  // namespace

template <int N>
bool SignFunctionCare<N>::iterate_sign(SignCareReport& report, const CareOptions& options) {
  const auto n2 = Z_.rows();
  bool final_step = false;
  double change = std::numeric_limits<double>::infinity();
  for (int k = 0; k < options.max_sign_iterations; ++k) {
    report.iterations = k + 1;
    const double z_norm = Z_.template lpNorm<1>();
    // Z^2 - I is only worth forming once Newton's steps have become small.
    double involution_defect = std::numeric_limits<double>::infinity();
    if (change <= kTryNewtonSchulz * z_norm) {
      multiply(Z_square_, Z_, Z_);
      Z_square_.diagonal().array() -= 1.0;
      involution_defect = Z_square_.template lpNorm<1>();
    }
    if (involution_defect < kSchulzBall) {  // Newton–Schulz: Z <- Z - Z (Z^2 - I) / 2
      multiply(Z_next_, Z_, Z_square_);
      Z_next_ *= -0.5;
      change = Z_next_.template lpNorm<1>();
      Z_ += Z_next_;
    } else {  // scaled Newton: Z <- (c Z + Z^-1 / c) / 2
      const SmallInverseReport inverse = invert_with_pivots(Z_, Z_next_, lu_);  // Z_next_ = Z^-1
      const double pivot_ratio = inverse.pivot_ratio();
      // Cheap singularity signal (pivot spread of U; the 1-norm rcond
      // estimate would cost as much as the inverse itself).
      if (!(pivot_ratio > 1e2 * kUnitRoundoff)) {
        report.status = RiccatiStatus::HamiltonianImaginaryAxis;
        report.message = "sign iteration: Z_" + std::to_string(k) + " is singular (pivot ratio " +
                         format_number(pivot_ratio) + "): a Hamiltonian eigenvalue on or near the imaginary axis";
        return false;
      }
      // Determinant scaling c = |det Z|^(-1/2n) (Byers), from the pivots.
      const double scale = std::exp(-inverse.log_abs_determinant / static_cast<double>(n2));
      Z_next_ *= 0.5 / scale;
      Z_next_ += (0.5 * scale) * Z_;
      change = (Z_next_ - Z_).template lpNorm<1>();
      Z_.swap(Z_next_);
    }
    if (!std::isfinite(change)) break;
    if (final_step) return true;
    if (change <= kQuadraticRegime * z_norm) final_step = true;
  }
  report.status = RiccatiStatus::NotConverged;
  report.message = "sign iteration of the Hamiltonian did not converge in " + std::to_string(report.iterations) +
                   " steps (max_sign_iterations); slow convergence means eigenvalues close to the imaginary axis";
  return false;
}

template <int N>
double SignFunctionCare<N>::extract_root(double s, MatN& X) {
  // s = +1: stabilising root, null space of W + I; s = -1: anti-stabilising, of W - I.
  const auto n = X.rows();
  basis_.topRows(n) = Z_.topRightCorner(n, n);
  basis_.bottomRows(n) = Z_.bottomRightCorner(n, n);
  basis_.bottomRows(n).diagonal().array() += s;
  rhs_.topRows(n) = -Z_.topLeftCorner(n, n);
  rhs_.topRows(n).diagonal().array() -= s;
  rhs_.bottomRows(n) = -Z_.bottomLeftCorner(n, n);
  const double conditioning = least_squares_solve(basis_, rhs_, X, qr_);
  work_ = 0.5 * (X + X.transpose());
  X = work_;
  return conditioning;
}

template <int N>
SignCareReport SignFunctionCare<N>::solve(const MatN& A, const MatN& S, const MatN& Q, const CareOptions& options) {
  const auto n = A.rows();
  Z_.resize(2 * n, 2 * n);
  Z_next_.resize(2 * n, 2 * n);
  Z_square_.resize(2 * n, 2 * n);
  basis_.resize(2 * n, n);
  rhs_.resize(2 * n, n);
  stabilizing_.resize(n, n);
  anti_stabilizing_.resize(n, n);
  // H = [[A, -S], [-Q, -A^T]]
  Z_.topLeftCorner(n, n) = A;
  Z_.topRightCorner(n, n) = -S;
  Z_.bottomLeftCorner(n, n) = -Q;
  Z_.bottomRightCorner(n, n) = -A.transpose();
  SignCareReport report;
  if (!iterate_sign(report, options)) return report;
  report.basis_conditioning = std::min(extract_root(+1.0, stabilizing_), extract_root(-1.0, anti_stabilizing_));
  if (!(report.basis_conditioning >= options.min_rcond_u11) || !stabilizing_.allFinite() ||
      !anti_stabilizing_.allFinite()) {
    report.status = RiccatiStatus::NoStabilizingSolution;
    report.message = "sign-function CARE: a basis of an invariant subspace is singular (conditioning " +
                     format_number(report.basis_conditioning) + "): one of the two roots does not exist";
    return report;
  }
  const MatN* roots[] = {&stabilizing_, &anti_stabilizing_};
  double* residuals[] = {&report.stabilizing_relative_residual, &report.anti_stabilizing_relative_residual};
  for (int i = 0; i < 2; ++i) {
    *residuals[i] = care_relative_residual(A, S, Q, *roots[i], work_, residual_);
    if (report.ok() && !(*residuals[i] <= options.max_relative_residual)) {
      report.status = RiccatiStatus::InaccurateResult;
      report.message = "sign-function CARE roots: relative residual " + format_number(*residuals[i]) + " exceeds " +
                       format_number(options.max_relative_residual) + " (basis conditioning " +
                       format_number(report.basis_conditioning) + ")";
    }
  }
  return report;
}

template class SignFunctionCare<Eigen::Dynamic>;
template class SignFunctionCare<6>;

}  // namespace qsddre::riccati
