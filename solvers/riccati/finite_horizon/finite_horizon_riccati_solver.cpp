// Validation and result checks shared by every finite-horizon Riccati solver.
#include "solvers/riccati/finite_horizon/finite_horizon_riccati_solver.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdint>
#include <sstream>

#include "solvers/common/format.hpp"
#include "solvers/riccati/dense/small_cholesky.hpp"
#include "solvers/riccati/dense/symmetry.hpp"

namespace qsddre::riccati {

namespace {

// Fast sufficient test for positive semidefiniteness: a pivoted LDL^T
// factorisation of the symmetric part with no negative pivot (exact for the
// factorised matrix up to rounding). Callers fall back to the eigenvalue test
// (the definition) when it does not certify, so decisions are unchanged; it
// only saves the 6x6 eigensolver (~1-2 us) on the common, clearly-PSD path.
// A Cholesky factorisation that succeeds certifies definiteness more cheaply
// still (no pivot search), and is tried first: results are usually definite.
template <class Mat>
bool certainly_psd(const Mat& X) {
  using Plain = Eigen::Matrix<double, Mat::RowsAtCompileTime, Mat::ColsAtCompileTime>;
  const Plain symmetric_part = 0.5 * (X + X.transpose());
  if constexpr (Mat::RowsAtCompileTime != Eigen::Dynamic) {
    if (certainly_positive_definite(symmetric_part)) return true;
  } else if (Eigen::LLT<Plain>(symmetric_part).info() == Eigen::Success) {
    return true;
  }
  Eigen::LDLT<Plain> ldlt(symmetric_part);
  return ldlt.info() == Eigen::Success && ldlt.isPositive() && (ldlt.vectorD().array() >= 0.0).all();
}

template <class Mat>
double min_symmetric_eigenvalue(const Mat& X) {
  using Plain = Eigen::Matrix<double, Mat::RowsAtCompileTime, Mat::ColsAtCompileTime>;
  Eigen::SelfAdjointEigenSolver<Plain> eig(Plain(0.5 * (X + X.transpose())), Eigen::EigenvaluesOnly);
  return eig.eigenvalues().minCoeff();
}

template <class Mat>
bool all_finite(const Mat& X) {
  return X.allFinite();
}

// Results: 1e-8 relative asymmetry (dense/symmetry.hpp; solvers symmetrise,
// an asymmetry this large means the method lost it).
constexpr double kResultSymmetryTolerance = 1e-8;
// PSD check: min eigenvalue >= -tol * max(1, ||X||); 1e-10 leaves room for
// rounding in symmetrised products at the sizes used (n <= 48).
constexpr double kPsdTolerance = 1e-10;

template <int N>
bool fail_validation(RiccatiResult<N>& r, RiccatiStatus s, std::string message) {
  r.status = s;
  r.message = std::move(message);
  return false;
}

template <int N>
bool validate_horizon(double horizon_s, RiccatiResult<N>& r) {
  if (!std::isfinite(horizon_s))
    return fail_validation(r, RiccatiStatus::NonFiniteInput, "horizon_s is " + format_number(horizon_s));
  if (horizon_s < 0.0)
    return fail_validation(r, RiccatiStatus::NegativeHorizon,
                           "horizon_s = " + format_number(horizon_s) + " is negative (need tf - t >= 0)");
  return true;
}

template <int N, int M>
bool validate_finite_dynamics(const RiccatiProblem<N, M>& p, RiccatiResult<N>& r) {
  if (!all_finite(p.A)) return fail_validation(r, RiccatiStatus::NonFiniteInput, "A has a non-finite entry");
  if (!all_finite(p.B)) return fail_validation(r, RiccatiStatus::NonFiniteInput, "B has a non-finite entry");
  return true;
}

/// Same shapes of every matrix and bitwise-equal Q, R, F.
template <int N, int M>
bool same_shapes_and_weights(const RiccatiProblem<N, M>& a, const RiccatiProblem<N, M>& b) {
  auto same_shape = [](const auto& x, const auto& y) { return x.rows() == y.rows() && x.cols() == y.cols(); };
  return same_shape(a.A, b.A) && same_shape(a.B, b.B) && same_shape(a.Q, b.Q) && same_shape(a.R, b.R) &&
         same_shape(a.F, b.F) && a.Q == b.Q && a.R == b.R && a.F == b.F;
}

}  // namespace

template <int N, int M>
bool validate_problem(const RiccatiProblem<N, M>& p, double horizon_s, RiccatiResult<N>& r) {
  auto fail = [&r](RiccatiStatus s, std::string msg) { return fail_validation(r, s, std::move(msg)); };
  const auto n = p.A.rows();
  if (p.A.cols() != n || p.B.rows() != n || p.Q.rows() != n || p.Q.cols() != n || p.F.rows() != n || p.F.cols() != n ||
      p.R.rows() != p.B.cols() || p.R.cols() != p.B.cols() || n == 0 || p.B.cols() == 0) {
    std::ostringstream os;
    os << "dimension mismatch: A is " << p.A.rows() << "x" << p.A.cols() << ", B " << p.B.rows() << "x" << p.B.cols()
       << ", Q " << p.Q.rows() << "x" << p.Q.cols() << ", R " << p.R.rows() << "x" << p.R.cols() << ", F " << p.F.rows()
       << "x" << p.F.cols() << " (need A, Q, F n x n, B n x m, R m x m, n, m >= 1)";
    return fail(RiccatiStatus::DimensionMismatch, os.str());
  }
  if (!validate_horizon(horizon_s, r)) return false;
  if (!validate_finite_dynamics(p, r)) return false;
  const char* names[] = {"Q", "R", "F"};
  const bool finite[] = {all_finite(p.Q), all_finite(p.R), all_finite(p.F)};
  for (int i = 0; i < 3; ++i)
    if (!finite[i]) return fail(RiccatiStatus::NonFiniteInput, std::string(names[i]) + " has a non-finite entry");
  if (relative_asymmetry(p.R) > kInputSymmetryTolerance)
    return fail(RiccatiStatus::RNotPositiveDefinite,
                "R is not symmetric: ||R - R^T||_F / ||R||_F = " + format_number(relative_asymmetry(p.R)));
  Eigen::LLT<Eigen::Matrix<double, M, M>> llt(p.R);
  if (llt.info() != Eigen::Success)
    return fail(RiccatiStatus::RNotPositiveDefinite,
                "R is not positive definite: min eigenvalue " + format_number(min_symmetric_eigenvalue(p.R)));
  auto check_psd = [&](const Eigen::Matrix<double, N, N>& X, const char* name, RiccatiStatus s) {
    const double asym = relative_asymmetry(X);
    if (asym > kInputSymmetryTolerance)
      return fail(s, std::string(name) + " is not symmetric: ||X - X^T||_F / ||X||_F = " + format_number(asym));
    if (certainly_psd(X)) return true;
    const double lmin = min_symmetric_eigenvalue(X);
    if (lmin < -kPsdTolerance * std::max(1.0, X.norm()))
      return fail(s, std::string(name) + " is not positive semidefinite: min eigenvalue " + format_number(lmin) +
                         " (the finite-horizon solvers need Q, F >= 0 so that the cost of Eq. 13 is bounded below and "
                         "K(t) of Eq. 15 exists on every horizon; the CARE alone accepts an indefinite Q)");
    return true;
  };
  return check_psd(p.Q, "Q", RiccatiStatus::QNotSymmetricPsd) && check_psd(p.F, "F", RiccatiStatus::FNotSymmetricPsd);
}

template bool validate_problem(const DynamicProblem&, double, RiccatiResult<Eigen::Dynamic>&);
template bool validate_problem(const SubsystemProblem&, double, RiccatiResult<6>&);

namespace {

template <int N>
void check_result(RiccatiResult<N>& r) {
  if (!r.ok()) return;
  if (!r.K.allFinite()) {
    r.status = RiccatiStatus::ExponentialOverflow;
    r.message = "K has a non-finite entry";
    return;
  }
  const double asym = relative_asymmetry(r.K);
  if (asym > kResultSymmetryTolerance) {
    r.status = RiccatiStatus::LossOfSymmetry;
    r.message = "K lost symmetry: ||K - K^T||_F / ||K||_F = " + format_number(asym);
    return;
  }
  if (certainly_psd(r.K)) return;
  const double lmin = min_symmetric_eigenvalue(r.K);
  if (lmin < -1e-8 * std::max(1.0, r.K.norm())) {
    r.status = RiccatiStatus::LossOfDefiniteness;
    r.message = "K lost definiteness: min eigenvalue " + format_number(lmin);
  }
}

}  // namespace

template <int N, int M>
typename FiniteHorizonRiccatiSolver<N, M>::Result FiniteHorizonRiccatiSolver<N, M>::solve(const Problem& problem,
                                                                                          double horizon_s) {
  Result result;
  ++counters_.calls;
  const bool known_valid = have_last_valid_problem_ && same_shapes_and_weights(problem, last_valid_problem_);
  const bool valid = known_valid ? validate_horizon(horizon_s, result) && validate_finite_dynamics(problem, result)
                                 : validate_problem(problem, horizon_s, result);
  if (valid && !known_valid) {
    last_valid_problem_ = problem;
    have_last_valid_problem_ = true;
  }
  if (valid) {
    do_solve(problem, horizon_s, result);
    check_result(result);
    if (result.ok()) {
      const VerificationRequest request = verification_wanted(problem, result);
      if (request.wanted) verify(problem, horizon_s, result, request.max_error_estimate);
    }
    // K is stored in double: after its last operations it carries a relative
    // rounding error of ~n u however exact the method, so no estimate is lower.
    if (result.ok() && horizon_s > 0.0) {
      const double rounding = static_cast<double>(result.K.rows()) * std::numeric_limits<double>::epsilon();
      double& estimate = result.diagnostics.error_estimate;
      if (std::isfinite(estimate) && estimate < rounding) estimate = rounding;
    }
  }
  if (!result.ok()) ++counters_.failures;
  if (result.diagnostics.warm_started) ++counters_.warm_starts;
  if (result.diagnostics.fell_back) ++counters_.fallbacks;
  return result;
}

namespace {

// Relative size of the perturbation check's perturbations: 2^-50 ~ 4 u.
constexpr double kPerturbation = 0x1p-50;

// The sign (+-1) of entry `index` of sample `sample`: a fixed hash, so that
// the check is deterministic (the same answer for the same problem).
double perturbation_sign(int sample, Eigen::Index matrix, Eigen::Index index) {
  std::uint64_t h = 0x9E3779B97F4A7C15ull * static_cast<std::uint64_t>(sample + 1) +
                    0xBF58476D1CE4E5B9ull * static_cast<std::uint64_t>(matrix + 1) +
                    0x94D049BB133111EBull * static_cast<std::uint64_t>(index + 1);
  h ^= h >> 31;
  h *= 0xD6E8FEB86659FD93ull;
  h ^= h >> 32;
  return (h & 1u) ? 1.0 : -1.0;
}

// X (1 + kPerturbation s_ij) entrywise; symmetric matrices get a symmetric sign pattern.
template <class Mat>
void perturb(const Mat& X, Mat& out, int sample, Eigen::Index matrix, bool symmetric) {
  out = X;
  for (Eigen::Index j = 0; j < X.cols(); ++j)
    for (Eigen::Index i = 0; i < X.rows(); ++i) {
      const Eigen::Index a = symmetric ? std::min(i, j) : i, b = symmetric ? std::max(i, j) : j;
      out(i, j) = X(i, j) * (1.0 + kPerturbation * perturbation_sign(sample, matrix, a + b * X.rows()));
    }
}

}  // namespace

template <int N, int M>
void FiniteHorizonRiccatiSolver<N, M>::verify(const Problem& problem, double horizon_s, Result& result,
                                              double max_error_estimate) {
  double spread = 0.0;
  const double k_norm = std::max(result.K.norm(), std::numeric_limits<double>::min());
  for (int sample = 0; sample < kVerificationSamples; ++sample) {
    perturb(problem.A, perturbed_.A, sample, 0, false);
    perturb(problem.B, perturbed_.B, sample, 1, false);
    perturb(problem.Q, perturbed_.Q, sample, 2, true);
    perturb(problem.R, perturbed_.R, sample, 3, true);
    perturb(problem.F, perturbed_.F, sample, 4, true);
    Result trial;
    do_solve(perturbed_, horizon_s, trial);
    if (!trial.ok() || !trial.K.allFinite()) {
      result.status = RiccatiStatus::InaccurateResult;
      result.message = std::string(name()) +
                       ": perturbation check: the solve with the data perturbed by a relative 2^-50 gave " +
                       std::string(to_string(trial.status)) + (trial.message.empty() ? "" : " (" + trial.message + ")");
      return;
    }
    spread = std::max(spread, (trial.K - result.K).norm() / k_norm);
  }
  // The perturbed solves replaced what the solver keeps of the last problem
  // (warm start, "only tau changed" reuse): solve the problem itself again so
  // that the next call finds its own state.
  if (remembers_last_problem()) {
    Result restored;
    do_solve(problem, horizon_s, restored);
  }
  const double own = result.diagnostics.error_estimate;
  const double checked = kVerificationSafety * spread;
  result.diagnostics.error_estimate = std::isnan(own) ? checked : std::max(own, checked);
  if (!(result.diagnostics.error_estimate <= max_error_estimate)) {
    result.status = RiccatiStatus::InaccurateResult;
    result.message = std::string(name()) + ": perturbation check: K changes by " + format_number(spread) +
                     " (relative) when the data change by a relative 2^-50; estimated error " +
                     format_number(result.diagnostics.error_estimate) + " exceeds max_error_estimate " +
                     format_number(max_error_estimate) + " at tau = " + format_number(horizon_s) + " s";
  }
}

template class FiniteHorizonRiccatiSolver<Eigen::Dynamic, Eigen::Dynamic>;
template class FiniteHorizonRiccatiSolver<6, 3>;
template class FiniteHorizonRiccatiSolver<1, 3>;  // DecoupledClosedForm's group sizes
template class FiniteHorizonRiccatiSolver<2, 3>;
template class FiniteHorizonRiccatiSolver<3, 3>;

}  // namespace qsddre::riccati
