// Both CARE roots from the matrix sign function (see sign_function_care.hpp).
#include "solvers/riccati/care/sign_function_care.hpp"

#include <algorithm>
#include <cmath>

#include "solvers/common/format.hpp"
#include "solvers/riccati/care/care_residual.hpp"
#include "solvers/riccati/dense/small_inverse.hpp"
#include "solvers/riccati/dense/small_least_squares.hpp"
#include "solvers/riccati/dense/small_product.hpp"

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
// Measured on the orientation subsystem: a step of 0.25 ||Z|| still left
// ||Z^2 - I||_1 = 6 (outside the ball: the test was wasted), one of 0.009
// left 0.09 (inside); on translation 0.06 left 5e-15.
constexpr double kTryNewtonSchulz = 0.1;
// A measured ||Z^2 - I||_1 within this factor of the rounding level (2n u)
// is the floor the iteration attains: another step could not lower it, and
// would move Z by at most ||Z|| ||Z^2 - I|| / 2 (~30 u relative), so Z is
// taken as it is. Measured before the last step: orientation 1.4e-14
// (5.3 x 2n u) at hover, translation 7e-16 (after its second Newton step).
constexpr double kDefectFloor = 10.0;
// Residual up to which the roots from W12 alone are kept
// (kWellSolvedCareResidual, care_residual.hpp); above it the least-squares
// extraction is run.
constexpr double kFastExtractionResidual = kWellSolvedCareResidual;

// Quadrant (i, j) of a 2n x 2n matrix and the top / bottom n rows of a
// 2n x n one, as fixed-size blocks when N is fixed: Eigen then unrolls and
// vectorises the expressions on them, where with the run-time size n it
// builds generic loops (the effect, with the same session's other per-step
// changes: bench/README.md, "6 x 6 products through the kernel table").
template <int N, class Mat>
auto quadrant(Mat& Z, int i, int j) {
  if constexpr (N == Eigen::Dynamic) {
    const auto n = Z.rows() / 2;
    return Z.block(i * n, j * n, n, n);
  } else {
    return Z.template block<N, N>(i * N, j * N);
  }
}
template <int N, class Mat>
auto half_rows(Mat& basis, int i) {
  if constexpr (N == Eigen::Dynamic) {
    const auto n = basis.rows() / 2;
    return basis.middleRows(i * n, n);
  } else {
    return basis.template middleRows<N>(i * N);
  }
}

}  // namespace

// E, F, G: the Hamiltonian part of Z = [[E, F], [G, -E^T]] (F, G symmetric).
template <int N>
void SignFunctionCare<N>::read_hamiltonian_blocks() {
  E_ = 0.5 * (quadrant<N>(Z_, 0, 0) - quadrant<N>(Z_, 1, 1).transpose());
  F_ = 0.5 * (quadrant<N>(Z_, 0, 1) + quadrant<N>(Z_, 0, 1).transpose());
  G_ = 0.5 * (quadrant<N>(Z_, 1, 0) + quadrant<N>(Z_, 1, 0).transpose());
}

// One scaled Newton step Z <- (c Z + Z^-1 / c) / 2, c = |det Z|^(-1/2n)
// (Byers' determinant scaling, from the pivots); sets change = ||Z_new - Z||_1.
// Gauss–Jordan at fixed size, Eigen's LU at dynamic size (small_inverse.hpp).
// A structured step was measured and not kept: Z^-1 = (J Z)^-1 J with the
// symmetric J Z inverted by a Bunch–Kaufman LDL^T (half the flops) was slower
// than the unrolled Gauss–Jordan at 12 x 12, 20-35 % faster than the LU at
// 2n = 12..96, but its roots were 100-280x less accurate on the stress
// family's lightly damped problems (1e-14 -> 2e-12 against the oracle).
template <int N>
SmallInverseReport SignFunctionCare<N>::newton_step(double& change) {
  const SmallInverseReport inverse = invert_with_pivots(Z_, Z_next_, lu_);  // Z_next_ = Z^-1
  if (inverse.singular) return inverse;
  const double scale = std::exp(-inverse.log_abs_determinant / static_cast<double>(Z_.rows()));
  Z_next_ = Z_next_ * (0.5 / scale) + (0.5 * scale) * Z_;  // one pass
  change = (Z_next_ - Z_).template lpNorm<1>();
  Z_ = Z_next_;  // a copy: swapping fixed-size matrices exchanges their entries
  return inverse;
}

// Z from its Hamiltonian blocks E, F, G (read_hamiltonian_blocks() reversed).
template <int N>
void SignFunctionCare<N>::write_hamiltonian_blocks() {
  quadrant<N>(Z_, 0, 0) = E_;
  quadrant<N>(Z_, 0, 1) = F_;
  quadrant<N>(Z_, 1, 0) = G_;
  quadrant<N>(Z_, 1, 1) = -E_.transpose();
}

// ||Z||_1 (the sum of |entries|, as lpNorm<1>) of Z = [[E, F], [G, -E^T]].
template <int N>
double SignFunctionCare<N>::hamiltonian_norm() const {
  return 2.0 * E_.template lpNorm<1>() + F_.template lpNorm<1>() + G_.template lpNorm<1>();
}

// M, N, K of Z^2 - I from the Hamiltonian blocks E, F, G of Z; returns
// ||Z^2 - I||_1 (column sums of [[M, N], [K, M^T]]).
template <int N>
double SignFunctionCare<N>::square_minus_identity() {
  multiply(M_, E_, E_);
  multiply_add(M_, F_, G_);  // M = E^2 + F G - I
  M_.diagonal().array() -= 1.0;
  multiply(product_, E_, F_);
  N_ = product_ - product_.transpose();  // N = E F - F E^T
  multiply(product_, G_, E_);
  K_ = product_ - product_.transpose();  // K = G E - E^T G
  const auto n = E_.rows();
  double norm = 0.0;
  for (Eigen::Index j = 0; j < n; ++j) {
    norm = std::max(norm, M_.col(j).template lpNorm<1>() + K_.col(j).template lpNorm<1>());
    norm = std::max(norm, N_.col(j).template lpNorm<1>() + M_.row(j).template lpNorm<1>());
  }
  return norm;
}

// Z <- Z - Z (Z^2 - I) / 2 on the blocks E, F, G (needs square_minus_identity()
// of this Z; Z_ itself is not written: write_hamiltonian_blocks()); returns
// ||Z_new - Z||_1. The update of each block is symmetric where the block is
// (F, G: an entry and its mirror are the same sum), so the blocks stay exactly
// Hamiltonian and reading them back from Z would return them unchanged.
template <int N>
double SignFunctionCare<N>::newton_schulz_step() {
  // Z (Z^2 - I) = [[E M + F K, E N + F M^T], [G M - E^T K, -(E M + F K)^T]]
  multiply(product_, G_, M_);
  multiply_subtract(product_, E_.transpose(), K_);
  delta_ = -0.25 * (product_ + product_.transpose());
  double change = delta_.template lpNorm<1>();
  G_ += delta_;  // G is not read below
  multiply(product_, E_, N_);
  multiply_add(product_, F_, M_.transpose());
  delta_f_ = -0.25 * (product_ + product_.transpose());
  multiply(product_, E_, M_);
  multiply_add(product_, F_, K_);
  delta_ = -0.5 * product_;
  change += 2.0 * delta_.template lpNorm<1>() + delta_f_.template lpNorm<1>();
  E_ += delta_;
  F_ += delta_f_;
  return change;
}

template <int N>
bool SignFunctionCare<N>::iterate_sign(SignCareReport& report, const CareOptions& options) {
  // Stopping rule of the Newton–Schulz phase: from an iterate with
  // ||Z^2 - I||_1 = d, one step leaves Z^2 - I = -3/4 D^2 + D^3/4 (D = Z^2 - I),
  // so its defect is at most 3/4 d^2 + d^3/4; once that bound is at rounding
  // level (2n u), the step just taken is the last one that can change Z.
  // Measured: translation 4 -> 3 steps, orientation unchanged (6); the
  // floor test (kDefectFloor) then saves one more: translation 2, orientation
  // 5 (6 on 42 % of the benchmark trajectory's samples). A level
  // relative to ||Z||^2 (the worst-case rounding of Z^2) would save the
  // orientation's last step too, but it is not a floor the iteration must
  // reach: the sign of a non-normal H has ||Z|| >> 1 (4e3 on the orientation
  // subsystem, so 2n u ||Z||^2 = 5e-8), and stopping there leaves defects far
  // above what the iteration attains (4e-14 on the orientation subsystem).
  //
  // After a Newton–Schulz step the iterate lives in its blocks E, F, G (the
  // steps update only them) and Z_ is written from them when a Newton step
  // needs it or the iteration ends. A Newton step after blocks were only
  // read (Z outside the Newton–Schulz ball) inverts Z_ itself, unprojected.
  const double rounding_level = static_cast<double>(Z_.rows()) * kUnitRoundoff;
  bool final_step = false;
  bool blocks_hold_z = false;
  const auto converged = [&] {  // Z_ current on success
    if (blocks_hold_z) write_hamiltonian_blocks();
    return true;
  };
  double change = std::numeric_limits<double>::infinity();
  for (int k = 0; k < options.max_sign_iterations; ++k) {
    report.iterations = k + 1;
    const double z_norm = blocks_hold_z ? hamiltonian_norm() : Z_.template lpNorm<1>();
    // Z^2 - I is only worth forming once Newton's steps have become small.
    double involution_defect = std::numeric_limits<double>::infinity();
    if (change <= kTryNewtonSchulz * z_norm) {
      if (!blocks_hold_z) read_hamiltonian_blocks();
      involution_defect = square_minus_identity();
    }
    if (involution_defect <= kDefectFloor * rounding_level) {  // Z^2 = I to rounding: Z is sign(H)
      report.iterations = k;
      return converged();
    }
    if (involution_defect < kSchulzBall) {  // Newton–Schulz: Z <- Z - Z (Z^2 - I) / 2
      change = newton_schulz_step();
      blocks_hold_z = true;
      const double d = involution_defect;
      if (std::isfinite(change) && 0.75 * d * d + 0.25 * d * d * d <= rounding_level) return converged();
    } else {
      if (blocks_hold_z) write_hamiltonian_blocks();
      blocks_hold_z = false;
      const SmallInverseReport inverse = newton_step(change);
      const double pivot_ratio = inverse.pivot_ratio();
      // Cheap singularity signal (pivot spread of U; the 1-norm rcond
      // estimate would cost as much as the inverse itself).
      if (!(pivot_ratio > 1e2 * kUnitRoundoff)) {  // 0 for a singular report
        report.status = CareStatus::HamiltonianImaginaryAxis;
        report.message = "sign iteration: Z_" + std::to_string(k) + " is singular (pivot ratio " +
                         format_number(pivot_ratio) + "): a Hamiltonian eigenvalue on or near the imaginary axis";
        return false;
      }
    }
    if (!std::isfinite(change)) break;
    if (final_step) return converged();
    if (change <= kQuadraticRegime * z_norm) final_step = true;
  }
  report.status = CareStatus::NotConverged;
  report.message = "sign iteration of the Hamiltonian did not converge in " + std::to_string(report.iterations) +
                   " steps (max_sign_iterations); slow convergence means eigenvalues close to the imaginary axis";
  return false;
}

template <int N>
double SignFunctionCare<N>::extract_root(double s, MatN& X) {
  // s = +1: stabilising root, null space of W + I; s = -1: anti-stabilising, of W - I.
  half_rows<N>(basis_, 0) = quadrant<N>(Z_, 0, 1);
  half_rows<N>(basis_, 1) = quadrant<N>(Z_, 1, 1);
  half_rows<N>(basis_, 1).diagonal().array() += s;
  half_rows<N>(rhs_, 0) = -quadrant<N>(Z_, 0, 0);
  half_rows<N>(rhs_, 0).diagonal().array() -= s;
  half_rows<N>(rhs_, 1) = -quadrant<N>(Z_, 1, 0);
  const double conditioning = least_squares_solve(basis_, rhs_, X, qr_);
  work_ = 0.5 * (X + X.transpose());
  X = work_;
  return conditioning;
}

// Both roots from W11 and W12 (see sign_function_care.hpp); returns the Frobenius
// rcond of W12, 0 if W12 is singular (the roots are then unspecified).
template <int N>
double SignFunctionCare<N>::extract_roots_from_top_blocks(const CareOptions& options) {
  work_ = quadrant<N>(Z_, 0, 1);
  const double rcond = invert_with_reciprocal_condition(work_, w12_inverse_, lu_top_);
  if (!(rcond >= options.min_rcond_u11)) return rcond;
  residual_ = quadrant<N>(Z_, 0, 0);
  residual_.diagonal().array() += 1.0;
  multiply(work_, w12_inverse_, residual_);  // W12^-1 (W11 + I)
  stabilizing_ = -0.5 * (work_ + work_.transpose());
  anti_stabilizing_ = stabilizing_ + (w12_inverse_ + w12_inverse_.transpose());
  return rcond;
}

template <int N>
void SignFunctionCare<N>::compute_residuals(const MatN& A, const MatN& S, const MatN& Q, SignCareReport& report) {
  report.stabilizing_relative_residual = care_relative_residual(A, S, Q, stabilizing_, work_, residual_);
  report.anti_stabilizing_relative_residual = care_relative_residual(A, S, Q, anti_stabilizing_, work_, residual_);
}

template <int N>
SignCareReport SignFunctionCare<N>::solve(const MatN& A, const MatN& S, const MatN& Q, const CareOptions& options) {
  const auto n = A.rows();
  Z_.resize(2 * n, 2 * n);
  Z_next_.resize(2 * n, 2 * n);
  for (MatN* block : {&E_, &F_, &G_, &M_, &N_, &K_, &product_, &delta_, &delta_f_}) block->resize(n, n);
  basis_.resize(2 * n, n);
  rhs_.resize(2 * n, n);
  stabilizing_.resize(n, n);
  anti_stabilizing_.resize(n, n);
  // H = [[A, -S], [-Q, -A^T]]
  quadrant<N>(Z_, 0, 0) = A;
  quadrant<N>(Z_, 0, 1) = -S;
  quadrant<N>(Z_, 1, 0) = -Q;
  quadrant<N>(Z_, 1, 1) = -A.transpose();
  SignCareReport report;
  if (!iterate_sign(report, options)) return report;
  inverse_root_gap_.resize(n, n);
  inverse_root_gap_ = -0.25 * (quadrant<N>(Z_, 0, 1) + quadrant<N>(Z_, 0, 1).transpose());
  report.basis_conditioning = extract_roots_from_top_blocks(options);
  bool accepted =
      report.basis_conditioning >= options.min_rcond_u11 && stabilizing_.allFinite() && anti_stabilizing_.allFinite();
  if (accepted) {
    compute_residuals(A, S, Q, report);
    accepted = std::max(report.stabilizing_relative_residual, report.anti_stabilizing_relative_residual) <=
               kFastExtractionResidual;
  }
  if (!accepted) {  // least squares on the full bases
    report.least_squares_extraction = true;
    report.basis_conditioning = std::min(extract_root(+1.0, stabilizing_), extract_root(-1.0, anti_stabilizing_));
    compute_residuals(A, S, Q, report);
  }
  if (!(report.basis_conditioning >= options.min_rcond_u11) || !stabilizing_.allFinite() ||
      !anti_stabilizing_.allFinite()) {
    report.status = CareStatus::NoStabilizingSolution;
    report.message = "sign-function CARE: a basis of an invariant subspace is singular (conditioning " +
                     format_number(report.basis_conditioning) + "): one of the two roots does not exist";
    return report;
  }
  for (const double* residual : {&report.stabilizing_relative_residual, &report.anti_stabilizing_relative_residual}) {
    if (report.ok() && !(*residual <= options.max_relative_residual)) {
      report.status = CareStatus::InaccurateResult;
      report.message = "sign-function CARE roots: relative residual " + format_number(*residual) + " exceeds " +
                       format_number(options.max_relative_residual) + " (basis conditioning " +
                       format_number(report.basis_conditioning) + ")";
    }
  }
  return report;
}

template class SignFunctionCare<Eigen::Dynamic>;
template class SignFunctionCare<6>;
template class SignFunctionCare<1>;  // DecoupledClosedForm's group sizes
template class SignFunctionCare<2>;
template class SignFunctionCare<3>;

}  // namespace qsddre::riccati
