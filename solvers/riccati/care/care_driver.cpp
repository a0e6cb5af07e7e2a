// The CARE driver: method choice, condition, FERR acceptance (see care_driver.hpp).
#include "solvers/riccati/care/care_driver.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "solvers/common/format.hpp"
#include "solvers/riccati/dense/symmetry.hpp"

namespace qsddre::riccati {

std::string_view to_string(CareAlgorithm algorithm) {
  switch (algorithm) {
    case CareAlgorithm::Auto:
      return "auto";
    case CareAlgorithm::Schur:
      return "schur";
    case CareAlgorithm::Pencil:
      return "pencil";
    case CareAlgorithm::Sign:
      return "sign";
  }
  return "unknown";
}

std::optional<CareAlgorithm> care_algorithm_from_string(std::string_view name) {
  for (CareAlgorithm a : {CareAlgorithm::Auto, CareAlgorithm::Schur, CareAlgorithm::Pencil, CareAlgorithm::Sign})
    if (name == to_string(a)) return a;
  return std::nullopt;
}

namespace {

// Symmetry of input weights: the finite-horizon solvers' input test (dense/symmetry.hpp).
void check_symmetric(const Eigen::Ref<const Eigen::MatrixXd>& M, const char* name) {
  const double asymmetry = relative_asymmetry(M);
  if (asymmetry > kInputSymmetryTolerance)
    throw std::invalid_argument(std::string(name) + " is not symmetric: ||" + name + " - " + name + "^T||_F / ||" +
                                name + "||_F = " + format_number(asymmetry));
}

void check_data(const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::MatrixXd>& B,
                const Eigen::Ref<const Eigen::MatrixXd>& Q, const Eigen::Ref<const Eigen::MatrixXd>& R) {
  const Eigen::Index n = A.rows(), m = B.cols();
  if (n == 0 || m == 0 || A.cols() != n || B.rows() != n || Q.rows() != n || Q.cols() != n || R.rows() != m ||
      R.cols() != m)
    throw std::invalid_argument("CARE dimension mismatch: A is " + std::to_string(A.rows()) + "x" +
                                std::to_string(A.cols()) + ", B " + std::to_string(B.rows()) + "x" +
                                std::to_string(B.cols()) + ", Q " + std::to_string(Q.rows()) + "x" +
                                std::to_string(Q.cols()) + ", R " + std::to_string(R.rows()) + "x" +
                                std::to_string(R.cols()) + " (need A, Q n x n, B n x m, R m x m, n, m >= 1)");
  const std::pair<const char*, const Eigen::Ref<const Eigen::MatrixXd>*> all[] = {
      {"A", &A}, {"B", &B}, {"Q", &Q}, {"R", &R}};
  for (const auto& [name, M] : all)
    if (!M->allFinite()) throw std::invalid_argument(std::string(name) + " has a non-finite entry");
  check_symmetric(Q, "Q");
  check_symmetric(R, "R");
}

// Keep the first of two attempts (the method the rule chose) unless the
// second succeeded where it did not, or computed a root where it did not, or
// (both inaccurate) has a forward error bound 10x smaller.
bool keep_first(const CareSolution& first, const CareSolution& second) {
  if (first.ok() != second.ok()) return first.ok();
  if (first.has_root() != second.has_root()) return first.has_root();
  if (first.has_root()) return !(10.0 * second.forward_error_bound() < first.forward_error_bound());
  return true;
}

}  // namespace

CareSolution CareDriver::run(CareAlgorithm method, const Eigen::Ref<const Matrix>& A, const Eigen::Ref<const Matrix>& B,
                             const Eigen::Ref<const Matrix>& Q, const Eigen::Ref<const Matrix>& R,
                             const CareDriverOptions& options) {
  CareSolution solution;
  solution.method = method;
  const Eigen::Index n = A.rows();
  CareOptions kernel = options.kernel;
  kernel.root = options.root;
  Matrix X(n, n);
  bool root_computed = false;
  if (method == CareAlgorithm::Pencil) {
    solution.report = pencil_.solve(A, B, Q, R, kernel, X);
    root_computed = solution.report.ok();
  } else if (!have_S_) {
    solution.report.status = CareStatus::NoStabilizingSolution;
    solution.report.message = "R is singular (rcond_1(R) = " + format_number(0.0) +
                              "): S = B R^-1 B^T does not exist, only the pencil method applies";
  } else if (method == CareAlgorithm::Schur) {
    solution.report = schur_.solve_schur(A, S_, Q, kernel, X);
    // The Schur kernel returns its root also when its residual check refuses
    // it: the forward error bound decides here.
    root_computed = solution.report.ok() || solution.report.status == CareStatus::InaccurateResult;
  } else {
    const SignCareReport sign = sign_.solve(A, S_, Q, kernel);
    solution.report.status = sign.status;
    solution.report.message = sign.message;
    solution.report.iterations = sign.iterations;
    solution.report.rcond_u11 = sign.basis_conditioning;
    root_computed = sign.ok();
    if (root_computed) X = options.root == RootSign::Stabilizing ? sign_.stabilizing() : sign_.anti_stabilizing();
  }
  if (!root_computed) return solution;
  // Newton refinement of every root, a step kept only if it halves the
  // residual. The Schur kernel refines only the roots its residual check
  // refuses, and a root it accepts can sit far above rounding level (CAREX
  // 2.1, B = [1e-6; 0]: residual 1e-9 and error 5e-10 after the kernel, 1e-16
  // after one more step; SciPy's balanced pencil reaches 2e-12).
  if (have_S_) solution.report.refinement_steps += refine(A, Q, options.kernel.max_refinement_steps, X);
  solution.X = X;
  if (!have_S_) {  // pencil root of a CARE with singular R: no Riccati operator to bound it with
    solution.report.status = CareStatus::InaccurateResult;
    solution.report.message = "R is singular: the pencil root has no condition estimate or forward error bound";
    return solution;
  }
  solution.condition = estimator_.estimate(A, S_, Q, X);
  CareReport& report = solution.report;
  report.relative_residual = solution.condition.relative_residual;
  if (!solution.condition.ok) {
    report.status = CareStatus::InaccurateResult;
    report.message =
        "no forward error bound for the " + std::string(to_string(method)) + " root: " + solution.condition.message;
    return solution;
  }
  // Near the imaginary axis (see closed_loop_axis_tolerance): accepted only
  // when FERR shows the root did not move with the rounding (FERR <= the same
  // tolerance); else the failure names the axis, and the root is still returned.
  const CareConditionReport& c = solution.condition;
  const double axis_distance = options.closed_loop_axis_tolerance * c.closed_loop_norm;
  const bool near_axis = std::abs(c.closest_eigenvalue_real) <= axis_distance;
  const double ferr = c.forward_error_bound;
  const std::string ferr_text =
      "forward error bound FERR = " + format_number(ferr) + " of the " + std::string(to_string(method)) + " root";
  const std::string condition_text = "condition number " + format_number(solution.condition_number()) +
                                     ", relative residual " + format_number(report.relative_residual);
  if (ferr <= options.forward_error_tolerance && !(near_axis && ferr > options.closed_loop_axis_tolerance)) {
    report.status = CareStatus::Success;
    report.message.clear();
  } else if (near_axis) {
    report.status = CareStatus::HamiltonianImaginaryAxis;
    report.message =
        "closed-loop eigenvalue " + format_number(c.closest_eigenvalue_real) +
        (c.closest_eigenvalue_imag < 0 ? " - " : " + ") + format_number(std::abs(c.closest_eigenvalue_imag)) +
        "i lies within " + format_number(axis_distance) + " of the imaginary axis (" +
        format_number(options.closed_loop_axis_tolerance) + " * ||A - S X||_F) and the root's " + ferr_text + " (" +
        condition_text + "): indistinguishable from a Hamiltonian eigenvalue on the axis, where no " +
        (options.root == RootSign::Stabilizing ? "stabilising" : "anti-stabilising") + " root exists";
  } else {
    report.status = CareStatus::InaccurateResult;
    report.message = ferr_text + " exceeds the tolerance " + format_number(options.forward_error_tolerance) + " (" +
                     condition_text + ")";
    if (report.rcond_u11 < 1e3 * std::numeric_limits<double>::epsilon())
      report.message += "; the basis U11 of the invariant subspace is ill conditioned: rcond(U11) = " +
                        format_number(report.rcond_u11);
  }
  return solution;
}

int CareDriver::refine(const Eigen::Ref<const Matrix>& A, const Eigen::Ref<const Matrix>& Q, int max_steps, Matrix& X) {
  // Newton's method in correction form: R(X + D) = R(X) + Ac^T D + D Ac - D S D
  // with Ac = A - S X, so D from Ac^T D + D Ac + R(X) = 0 removes R to first
  // order; a step is kept only if it lowers the residual.
  auto residual_of = [&](const Matrix& Y, Matrix& residual) {
    residual = A.transpose() * Y + Y * A + Q - Y * S_ * Y;
    return residual.norm();
  };
  Matrix residual, next_residual, correction(X.rows(), X.cols());
  double norm = residual_of(X, residual);
  // The residual's own rounding level (each of its terms formed to ~eps
  // relative): below it a step only reshuffles rounding errors.
  const double x_norm = X.norm();
  const double rounding_level = 16.0 * std::numeric_limits<double>::epsilon() *
                                (2.0 * A.norm() * x_norm + Q.norm() + x_norm * x_norm * S_.norm());
  int steps = 0;
  for (int step = 1; step <= max_steps && norm > rounding_level; ++step) {
    const Matrix closed_loop_transposed = (A - S_ * X).transpose();
    if (!lyapunov_.solve(closed_loop_transposed, residual, correction).ok()) break;  // M D + D M^T + R = 0
    const Matrix candidate = X + 0.5 * (correction + correction.transpose());
    const double candidate_norm = residual_of(candidate, next_residual);
    if (!(candidate_norm < 0.5 * norm)) break;  // rounding level: no further gain
    X = candidate;
    residual.swap(next_residual);
    norm = candidate_norm;
    steps = step;
  }
  return steps;
}

CareSolution CareDriver::solve(const Eigen::Ref<const Matrix>& A, const Eigen::Ref<const Matrix>& B,
                               const Eigen::Ref<const Matrix>& Q, const Eigen::Ref<const Matrix>& R,
                               const CareDriverOptions& options) {
  check_data(A, B, Q, R);
  return solve_validated(A, B, Q, R, options);
}

CareSolution CareDriver::solve_validated(const Eigen::Ref<const Matrix>& A, const Eigen::Ref<const Matrix>& B,
                                         const Eigen::Ref<const Matrix>& Q, const Eigen::Ref<const Matrix>& R,
                                         const CareDriverOptions& options) {
  const Eigen::PartialPivLU<Matrix> r_lu(R);
  const double rcond_r = r_lu.rcond();
  have_S_ = rcond_r > 0.0 && std::isfinite(rcond_r);
  if (have_S_) {
    S_ = B * r_lu.solve(B.transpose());
    S_ = 0.5 * (S_ + S_.transpose());
    have_S_ = S_.allFinite();
  }
  if (rcond_r > 0.0 && std::isfinite(rcond_r) && !have_S_) {  // finite data, unrepresentable quadratic term
    CareSolution overflow;
    overflow.rcond_r = rcond_r;
    overflow.method = options.algorithm;
    overflow.report.status = CareStatus::NonFiniteIntermediate;
    overflow.report.message = "S = B R^-1 B^T overflowed (||B||_F = " + format_number(B.norm()) +
                              ", rcond_1(R) = " + format_number(rcond_r) + "): the CARE's quadratic term is not finite";
    return overflow;
  }
  CareAlgorithm first = options.algorithm;
  if (first == CareAlgorithm::Auto)
    first = rcond_r >= options.min_rcond_r_for_schur ? CareAlgorithm::Schur : CareAlgorithm::Pencil;
  CareSolution solution = run(first, A, B, Q, R, options);
  solution.rcond_r = rcond_r;
  if (options.algorithm != CareAlgorithm::Auto || solution.ok()) return solution;
  const CareAlgorithm second = first == CareAlgorithm::Schur ? CareAlgorithm::Pencil : CareAlgorithm::Schur;
  CareSolution other = run(second, A, B, Q, R, options);
  other.rcond_r = rcond_r;
  const std::string first_message = std::string(to_string(first)) + ": " + solution.report.message;
  const std::string second_message = std::string(to_string(second)) + ": " + other.report.message;
  CareSolution kept = keep_first(solution, other) ? std::move(solution) : std::move(other);
  kept.tried_both = true;
  if (!kept.ok()) kept.report.message = "both methods failed; " + first_message + "; " + second_message;
  return kept;
}

}  // namespace qsddre::riccati
