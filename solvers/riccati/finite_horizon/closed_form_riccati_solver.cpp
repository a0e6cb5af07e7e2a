// Closed-form finite-horizon solver, paper Section 5 (see closed_form_riccati_solver.hpp).
#include "solvers/riccati/finite_horizon/closed_form_riccati_solver.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "solvers/common/format.hpp"
#include "solvers/riccati/dense/small_inverse.hpp"
#include "solvers/riccati/dense/small_product.hpp"
#include "solvers/riccati/exponential/matrix_exponential.hpp"
#include "solvers/riccati/finite_horizon/decoupled_closed_form.hpp"
#include "solvers/riccati/finite_horizon/kernel_status.hpp"

namespace qsddre::riccati {

namespace {
constexpr double kUnitRoundoff = std::numeric_limits<double>::epsilon();
constexpr int kHardSignIterations = 12;
constexpr double kHardDeparture = 1.0;
constexpr double kHardRootSpread = 1e6;
constexpr double kHardTerminalRcond = 1e-6;
constexpr double kHardLyapunovRatio = 100.0;
}  // namespace

bool ClosedFormHardness::hard() const {
  // Any one flags the problem. The thresholds leave the quadrotor's
  // closed-loop problems unflagged (4-6 sign steps; bench_riccati_core's
  // orientation warm row with and without the indicators) and flag the
  // stress family's hard classes (papers/solver-study, "Stress family"):
  // lightly damped oscillators have Lyapunov ratios of 1e2..1e4. The
  // departure from normality flags only far-from-normal closed loops: the
  // quadrotor's orientation Acl has 0.88 (a double integrator's closed loop)
  // with accurate answers from both roots. The positive root's other
  // non-normal failure, its growing exp(-Acl tau) (A = [[-1, 5], [0, -20]]:
  // departure 0.33, error 3e-3 at 1 s), is caught by evaluate()'s cross-check
  // against the decaying form, which every such call then pays for instead of
  // four solves (bench_riccati_core, lyapunov-positive rows).
  return !sign_function || care_iterations > kHardSignIterations || departure > kHardDeparture ||
         root_spread > kHardRootSpread || terminal_rcond < kHardTerminalRcond ||
         !(lyapunov_ratio <= kHardLyapunovRatio) || root_cancellation > kCancellationRatio;
}

template <int N, int M>
ClosedFormRiccatiSolver<N, M>::ClosedFormRiccatiSolver(RootSign root, const RiccatiSolverOptions& options)
    : root_(root), options_(options), tracker_(root, options) {
  if constexpr (N == 6 && M == 3)
    if (options.decoupling == Decoupling::On) decoupled_ = std::make_unique<DecoupledClosedForm>(root, options);
}

template <int N, int M>
ClosedFormRiccatiSolver<N, M>::~ClosedFormRiccatiSolver() = default;

template <int N, int M>
std::string_view ClosedFormRiccatiSolver<N, M>::name() const {
  return root_ == RootSign::AntiStabilizing ? "lyapunov-negative" : "lyapunov-positive";
}

template <int N, int M>
void ClosedFormRiccatiSolver<N, M>::reset() {
  tracker_.reset();
  coupling_.forget();
  cache_valid_ = false;
  if (decoupled_) decoupled_->reset();
}

// E of Eq. (22), Acl E + E Acl^T = S: from both roots when the CARE method
// gave them, else by Bartels–Stewart. Also the coordinates Eq. (21) is
// evaluated in: for the positive root exp(-Acl tau) grows and P = E + M D M^T
// is evaluated in the real Schur coordinates of Acl = V T V^T (M = e^{-T tau}
// quasi-triangular keeps its rounding structured, which the error estimate in
// evaluate() models); for the negative root M decays and the original
// coordinates are as accurate (tests/solvers: 1e-8 against the reference up
// to 1e4 s) and save a Schur decomposition per problem.
template <int N, int M>
bool ClosedFormRiccatiSolver<N, M>::solve_equation_22(Result& result) {
  schur_coordinates_ = root_ == RootSign::Stabilizing;
  bool have_e = false;
  if (const MatN* root_gap_inverse = tracker_.root_gap_inverse()) {
    E_ = *root_gap_inverse;  // (K_other - K_ss)^-1 from the sign function
    have_e = true;
  }
  if (!have_e || schur_coordinates_) {
    work_ = -exponent_;  // Acl
    LyapunovReport lyap = lyapunov_.factorize(work_);
    if (lyap.ok() && !have_e) {
      work2_ = -coupling_.S();
      E_.resize(work2_.rows(), work2_.cols());  // dynamic size: E_ may never have been sized
      lyap = lyapunov_.solve_factored(work2_, E_);
    }
    if (!lyap.ok()) {
      result.diagnostics = care_diagnostics_;
      result.status = to_riccati_status(lyap.status);
      result.message = "Lyapunov equation (22) for E: " + lyap.message;
      return false;
    }
    if (schur_coordinates_) V_ = lyapunov_.schur_vectors();
  }
  return true;
}

template <int N, int M>
bool ClosedFormRiccatiSolver<N, M>::prepare(const Problem& p, Result& result) {
  cache_valid_ = false;
  const MatN& S = coupling_.compute(p.B, p.R);  // S = B R^-1 B^T
  // K_ss, the chosen root of the CARE (Eq. 16)
  const CareReport care = tracker_.solve(p, S);
  care_diagnostics_ = to_riccati_diagnostics(care);
  if (!care.ok()) {
    result.diagnostics = care_diagnostics_;
    result.status = to_riccati_status(care.status);
    result.message = care.message;
    return false;
  }
  K_ss_ = tracker_.root();
  stabilising_form_ = root_ == RootSign::AntiStabilizing && needs_stabilising_form(p, S);
  if (stabilising_form_) return prepare_stabilising_form(p, S, result);
  // -Acl = S K_ss - A (exponent_ becomes -T if Eq. 21 is evaluated in Schur coordinates)
  exponent_ = -p.A;
  multiply_add(exponent_, S, K_ss_);
  const double root_cancellation = hardness_.root_cancellation;
  hardness_ = ClosedFormHardness{};
  hardness_.root_cancellation = root_cancellation;
  if (options_.verification == Verification::Auto) {  // only Auto uses them
    hardness_.sign_function = options_.care_method == CareMethod::SignFunction && !care.fell_back;
    // the sign function's steps on this problem or on the one its chord warm start descends from
    hardness_.care_iterations = tracker_.sign_iterations();
    multiply(work_, exponent_.transpose(), exponent_);
    multiply(work2_, exponent_, exponent_.transpose());
    const double acl_norm2 = exponent_.squaredNorm();
    hardness_.parts.closed_loop = acl_norm2;
    hardness_.parts.commutator = (work_ - work2_).squaredNorm();
    hardness_.departure = acl_norm2 > 0.0 ? std::sqrt(hardness_.parts.commutator) / acl_norm2 : 0.0;
    const auto root_diagonal = K_ss_.diagonal().cwiseAbs();
    hardness_.parts.root_diagonal_max = root_diagonal.maxCoeff();
    hardness_.parts.root_diagonal_min = root_diagonal.minCoeff();
    hardness_.root_spread = hardness_.parts.root_diagonal_max /
                            std::max(hardness_.parts.root_diagonal_min, std::numeric_limits<double>::min());
  }
  if (!solve_equation_22(result)) return false;
  work_ = 0.5 * (E_ + E_.transpose());
  E_ = work_;
  e_norm_ = E_.norm();
  if (root_ == RootSign::Stabilizing) {  // the decaying form of the cross-check (see evaluate)
    K_plus_ = K_ss_;
    stable_exponent_ = -exponent_;  // Acl, stable
    G_ = -E_;                       // Acl G + G Acl^T + S = 0
    g_norm_ = e_norm_;
    acl_norm_ = exponent_.norm();
    X0_ = p.F - K_ss_;
  }
  if (options_.verification == Verification::Auto) {
    hardness_.lyapunov_ratio =
        exponent_.norm() * e_norm_ / std::max(coupling_.S().norm(), std::numeric_limits<double>::min());
    hardness_.parts.gap_inverse = e_norm_ * e_norm_;
    hardness_.parts.input_weight = coupling_.S().squaredNorm();
  }
  // Pf = (F - K_ss)^-1
  work_ = p.F - K_ss_;
  const double zero_tolerance = std::max(10.0 * care.relative_residual, 1e3 * kUnitRoundoff) * K_ss_.norm();
  terminal_is_root_ = work_.norm() <= zero_tolerance;
  if (!terminal_is_root_) {
    const double rcond = invert_with_reciprocal_condition(work_, D_, lu_);  // D_ = Pf
    hardness_.terminal_rcond = rcond;
    if (options_.verification == Verification::Auto) {
      hardness_.parts.terminal = work_.squaredNorm();
      hardness_.parts.terminal_inverse = D_.squaredNorm();
    }
    if (!(rcond >= 1e3 * kUnitRoundoff)) {
      result.diagnostics = care_diagnostics_;
      result.status = RiccatiStatus::SingularTerminalDifference;
      result.message =
          "F - K_ss is singular: rcond(F - K_ss) = 1 / (||F - K_ss||_F ||(F - K_ss)^-1||_F) = " + format_number(rcond) +
          ", ||F - K_ss||_F = " + format_number(work_.norm()) + " (the closed form needs Pf = (F - K_ss)^-1)";
      return false;
    }
    D_ -= E_;
    work_ = 0.5 * (D_ + D_.transpose());
    D_ = work_;
    d_norm_ = D_.norm();
  }
  if (schur_coordinates_ && !terminal_is_root_) {  // E, D -> V^T (.) V; -Acl -> -T
    multiply(work_, E_, V_);
    multiply(E_, V_.transpose(), work_);
    multiply(work_, D_, V_);
    multiply(D_, V_.transpose(), work_);
    exponent_ = -lyapunov_.schur_form();
  }
  last_F_ = p.F;
  cache_valid_ = true;
  return true;
}

template <int N, int M>
bool ClosedFormRiccatiSolver<N, M>::needs_stabilising_form(const Problem& p, const MatN& S) {
  hardness_.root_cancellation = 0.0;
  CareOptions care_options;
  care_options.imaginary_axis_tolerance = options_.imaginary_axis_tolerance;  // root: stabilising
  const auto n = p.A.rows();
  care_.resize(n);
  work_.resize(n, n);
  if (const MatN* other = tracker_.other_root()) {
    work_ = *other;
  } else if (!care_.solve_schur(p.A, S, p.Q, care_options, work_).ok()) {
    return false;  // no usable stabilising root: the negative-root form decides alone
  }
  hardness_.root_cancellation = K_ss_.norm() / std::max(work_.norm(), std::numeric_limits<double>::min());
  if (!(hardness_.root_cancellation > ClosedFormHardness::kCancellationRatio)) return false;
  K_plus_.resize(n, n);
  return care_.solve_newton(p.A, S, p.Q, work_, care_options, K_plus_).ok();  // one or two steps refine it
}

template <int N, int M>
bool ClosedFormRiccatiSolver<N, M>::prepare_stabilising_form(const Problem& p, const MatN& S, Result& result) {
  stable_exponent_ = p.A;
  multiply_subtract(stable_exponent_, S, K_plus_);  // Acl+ = A - S K_ss^+
  LyapunovReport lyap = lyapunov_.factorize(stable_exponent_);
  if (lyap.ok()) {
    G_.resize(S.rows(), S.cols());
    lyap = lyapunov_.solve_factored(S, G_);  // Acl+ G + G Acl+^T + S = 0
  }
  if (!lyap.ok()) {
    result.diagnostics = care_diagnostics_;
    result.status = to_riccati_status(lyap.status);
    result.message = "Lyapunov equation for the Gramian G of A - S K_ss^+: " + lyap.message;
    return false;
  }
  work_ = 0.5 * (G_ + G_.transpose());
  G_ = work_;
  g_norm_ = G_.norm();
  acl_norm_ = stable_exponent_.norm();
  X0_ = p.F - K_plus_;
  terminal_is_root_ = false;
  const double root_cancellation = hardness_.root_cancellation;
  hardness_ = ClosedFormHardness{};
  hardness_.root_cancellation = root_cancellation;
  last_F_ = p.F;
  cache_valid_ = true;
  return true;
}

template <int N, int M>
bool ClosedFormRiccatiSolver<N, M>::evaluate_stabilising_form(double tau, Result& result) {
  // M = exp(Acl+ tau) decays; W = G - M G M^T
  const ExponentialReport ex = matrix_exponential<N>(stable_exponent_, tau, exp_);
  result.diagnostics.exponential_norm = ex.norm;
  if (!ex.ok()) {
    result.status = to_riccati_status(ex.status);
    result.message = "exp(Acl+ tau) of the stabilising form: " + ex.message;
    return false;
  }
  congruence(P_, exp_, G_, work_);
  P_ = G_ - P_;  // W
  // L = (I + X0 W)^-1 X0 = X0 (I + W X0)^-1 (symmetric); K = K_ss^+ + M^T L M
  multiply(work_, X0_, P_);
  work_ += MatN::Identity(X0_.rows(), X0_.cols());
  const double rcond = invert_with_reciprocal_condition(work_, work2_, lu_);
  if (!(rcond >= 1e3 * kUnitRoundoff)) {
    result.status = RiccatiStatus::InaccurateResult;
    result.message =
        "stabilising form: I + (F - K_ss^+) W(tau) is singular to working precision: rcond = " + format_number(rcond) +
        " at tau = " + format_number(tau) + " s";
    return false;
  }
  multiply(P_, work2_, X0_);  // L
  const double l_norm = P_.norm();
  multiply(work_, P_, exp_);
  multiply(work2_, exp_.transpose(), work_);
  result.K = K_plus_;
  result.K += 0.5 * (work2_ + work2_.transpose());
  // First-order rounding model: W carries n u ||G|| (1 + ||M||^2), which L =
  // (X0^-1 + W)^-1 maps to ||L||^2 dW; the solve and the products add
  // n u ||L|| ||M||^2, K_ss^+ its own n u ||K_ss^+||. M itself: scaling and
  // squaring doubles the error of exp(Acl+ tau 2^-s) s ~ log2 ||Acl+ tau||
  // times, dM ~ n u ||Acl+ tau|| ||M|| (systematic, smooth in the data: the
  // perturbation check cannot see it; a 1e4 : 1e-2 stiff chain at tau = 10 s:
  // 4e-11), entering W through 2 ||M|| ||G|| dM and M^T L M through 2 ||M|| ||L|| dM.
  const double n = static_cast<double>(result.K.rows());
  const double m2 = ex.norm * ex.norm;
  const double exponential_error = n * kUnitRoundoff * std::max(1.0, acl_norm_ * tau) * ex.norm;
  const double k_error =
      n * kUnitRoundoff * (K_plus_.norm() + m2 * (l_norm * l_norm * g_norm_ * (1.0 + m2) + 2.0 * l_norm)) +
      2.0 * ex.norm * exponential_error * (l_norm + l_norm * l_norm * g_norm_);
  result.diagnostics.error_estimate = k_error / std::max(result.K.norm(), std::numeric_limits<double>::min());
  if (!std::isfinite(result.diagnostics.error_estimate) || !result.K.allFinite()) {
    result.status = RiccatiStatus::NonFiniteIntermediate;
    result.message = "stabilising form: K is not finite at tau = " + format_number(tau) + " s";
    return false;
  }
  if (!(result.diagnostics.error_estimate <= options_.max_error_estimate)) {
    result.status = RiccatiStatus::InaccurateResult;
    result.message =
        "stabilising-form rounding-error estimate ||dK||/||K|| = " + format_number(result.diagnostics.error_estimate) +
        " exceeds " + format_number(options_.max_error_estimate) + " at tau = " + format_number(tau) + " s";
  }
  return true;
}

template <int N, int M>
void ClosedFormRiccatiSolver<N, M>::evaluate(double tau, Result& result) {
  result.diagnostics.care_relative_residual = care_diagnostics_.care_relative_residual;
  result.diagnostics.relative_residual = care_diagnostics_.relative_residual;
  result.diagnostics.rcond_u11 = care_diagnostics_.rcond_u11;
  result.diagnostics.closed_loop_spectral_abscissa = care_diagnostics_.closed_loop_spectral_abscissa;
  // K = F exactly: at tau = 0 (Eq. 20's boundary condition; the forms give F
  // only to u ||K_ss||, and F = 0 then has no correct digit), and when F = K_ss
  // (Pi = K - K_ss = 0 is a fixed point of Eq. 19; never in the stabilising form)
  if (tau == 0.0 || terminal_is_root_) {
    result.K = last_F_;
    result.diagnostics.error_estimate = 0.0;
    return;
  }
  if (stabilising_form_) {
    evaluate_stabilising_form(tau, result);
    return;
  }
  // Eq. (21): P = E + e^{-Acl tau} D e^{-Acl^T tau}
  const ExponentialReport ex = matrix_exponential<N>(exponent_, tau, exp_);
  result.diagnostics.exponential_norm = ex.norm;
  if (!ex.ok()) {
    result.status = to_riccati_status(ex.status);
    result.message = "exp(-Acl tau) in Eq. (21): " + ex.message;
    return;
  }
  congruence(P_, exp_, D_, work_);
  P_ += E_;
  if (!P_.allFinite()) {
    result.status = RiccatiStatus::ExponentialOverflow;
    result.message = "P of Eq. (21) overflowed: ||exp(-Acl tau)||_F = " + format_number(ex.norm) +
                     " at tau = " + format_number(tau) + " s";
    return;
  }
  // K = K_ss + P^-1 (a singular P shows as a non-finite or huge P^-1 below)
  if (invert_with_pivots(P_, work2_, lu_).singular) work2_.setConstant(std::numeric_limits<double>::infinity());
  const double pinv_norm = work2_.norm();
  result.K = K_ss_;
  if (schur_coordinates_) {  // K = K_ss + V P^-1 V^T
    congruence(P_, V_, work2_, work_);
    result.K += 0.5 * (P_ + P_.transpose());
  } else {
    result.K += 0.5 * (work2_ + work2_.transpose());
  }
  // First-order rounding model of Eq. (21) evaluated as above: the product
  // M D M^T (M = e^{-Acl tau}) carries a backward error n u ||D|| in D and a
  // relative error n u in M, E one of n u ||E||; inverting P maps dP to
  // Pi dP Pi. With Pi M computed: ||dK|| <~ n u (||Pi||^2 ||E||
  // + ||Pi M||^2 ||D|| + 2 ||Pi|| ||M|| ||Pi M|| ||D||).
  multiply(work_, work2_, exp_);  // P^-1 M
  const double pinv_m_norm = work_.norm();
  const double n = static_cast<double>(result.K.rows());
  // The sum K = K_ss + P^-1 adds n u (||K_ss|| + ||P^-1||), which dominates
  // where it cancels: F = 0 at tau = 1e-3 s leaves ||K|| ~ tau ||Q|| far below
  // ||K_ss|| (a 2 x 2 problem: error 3.4e-13 against 5.9e-15 when this term
  // was missing and the estimate was taken relative to ||K_ss||).
  const double k_error = n * kUnitRoundoff *
                         (pinv_norm * pinv_norm * e_norm_ + pinv_m_norm * pinv_m_norm * d_norm_ +
                          2.0 * pinv_norm * ex.norm * pinv_m_norm * d_norm_ + K_ss_.norm() + pinv_norm);
  result.diagnostics.error_estimate = k_error / std::max(result.K.norm(), std::numeric_limits<double>::min());
  if (!std::isfinite(result.diagnostics.error_estimate) || !result.K.allFinite()) {
    result.status = RiccatiStatus::ExponentialOverflow;
    result.message = "P^-1 of Eq. (21) is not finite: ||exp(-Acl tau)||_F = " + format_number(ex.norm) +
                     " at tau = " + format_number(tau) + " s";
  } else if (!(result.diagnostics.error_estimate <= options_.max_error_estimate)) {
    result.status = RiccatiStatus::InaccurateResult;
    result.message =
        "closed-form rounding-error estimate ||dK||/||K|| = " + format_number(result.diagnostics.error_estimate) +
        " exceeds " + format_number(options_.max_error_estimate) + " at tau = " + format_number(tau) +
        " s (||exp(-Acl tau)||_F = " + format_number(ex.norm) + ", ||P^-1||_F = " + format_number(pinv_norm) + ")";
  } else if (root_ == RootSign::Stabilizing && kUnitRoundoff * ex.norm * ex.norm > options_.max_error_estimate) {
    cross_check_growing_form(tau, ex.norm, result);
  }
}

// Eq. (21) for the positive root adds E (of size ||E||) to M D M^T, whose
// rounding is u ||M||^2 ||D||: once u ||M||^2 exceeds the tolerated error,
// the slow modes' part of P can be lost to it, and P^-1 with it, without a
// trace in the first-order model, which is evaluated at the computed P^-1
// (a fast unstable 8 x 8 open loop at tau = 0.1 s: K returned equal to
// K_ss^+, error 4e-6, estimate 4e-12; perturbing the data loses the same
// part). The same K from decaying exponentials only (the stabilising form,
// with Acl stable, G = -E and X0 = F - K_ss) loses nothing; their difference
// joins the estimate (it is Eq. 21's error wherever the other form is right).
template <int N, int M>
void ClosedFormRiccatiSolver<N, M>::cross_check_growing_form(double tau, double exponential_norm, Result& result) {
  cross_check_.status = RiccatiStatus::Success;
  const bool formed = evaluate_stabilising_form(tau, cross_check_);  // a finite K, Success or InaccurateResult
  // Its K, not its estimate: that model is pessimistic here (||X0|| ||G||
  // large: 2.0 for the 8 x 8 case above, whose stabilising-form K is right
  // to 1e-12). A K it could not form (a singular I + X0 W, an overflow: the
  // early returns of evaluate_stabilising_form, which leave cross_check_.K
  // empty or the previous solve's) is no second opinion, and the first-order
  // estimate alone is what this check exists to doubt: the answer is
  // InaccurateResult (found by fuzz_riccati: a = 5.125, b = 1.65e40, q = 0,
  // F = 0, tau = 5 s returned K = K_ss^+ = 3.8e-80 for the exact K = 0 with
  // an estimate of 2e-16; test_closed_form.cpp).
  if (!formed) {
    result.status = RiccatiStatus::InaccurateResult;
    result.message = "Eq. (21) with the growing exp(-Acl tau) (||.||_F = " + format_number(exponential_norm) +
                     ") needs the decaying-exponential form as a second opinion at tau = " + format_number(tau) +
                     " s, which failed: " + cross_check_.message;
    return;
  }
  const double difference =
      (result.K - cross_check_.K).norm() / std::max(cross_check_.K.norm(), std::numeric_limits<double>::min());
  result.diagnostics.error_estimate = std::max(result.diagnostics.error_estimate, difference);
  if (!(difference <= options_.max_error_estimate)) {
    result.status = RiccatiStatus::InaccurateResult;
    result.message =
        "Eq. (21) with the growing exp(-Acl tau) (||.||_F = " + format_number(exponential_norm) +
        ") differs from the same K in decaying exponentials by ||dK||/||K|| = " + format_number(difference) +
        " at tau = " + format_number(tau) + " s (exceeds " + format_number(options_.max_error_estimate) + ")";
  }
}

template <int N, int M>
void ClosedFormRiccatiSolver<N, M>::do_solve(const Problem& p, double horizon_s, Result& result) {
  const bool reuse = cache_valid_ && tracker_.same_as_last(p) && p.F == last_F_;
  if constexpr (N == 6 && M == 3) {
    if (!reuse && decoupled_ && decoupled_->solve(p, coupling_.compute(p.B, p.R), horizon_s, result)) {
      // solved group by group: what verification_wanted() reads comes from the groups
      decoupled_groups_ = decoupled_->groups();
      repeated_groups_ = decoupled_->repeated_groups();
      hardness_ = decoupled_->hardness();
      terminal_is_root_ = decoupled_->terminal_is_root();
      cache_valid_ = false;  // the coupled cache is not this problem's
      return;
    }
  }
  decoupled_groups_ = 1;
  if (!reuse && !prepare(p, result)) return;
  if (!reuse) {
    result.diagnostics.iterations = care_diagnostics_.iterations;
    result.diagnostics.warm_started = care_diagnostics_.warm_started;
    result.diagnostics.fell_back = care_diagnostics_.fell_back;
  }
  evaluate(horizon_s, result);
}

template <int N, int M>
typename ClosedFormRiccatiSolver<N, M>::Base::VerificationRequest ClosedFormRiccatiSolver<N, M>::verification_wanted(
    const Problem& /*problem*/, const Result& /*result*/) const {
  return Base::verification_request(options_, !terminal_is_root_ && hardness_.hard());
}

template class ClosedFormRiccatiSolver<Eigen::Dynamic, Eigen::Dynamic>;
template class ClosedFormRiccatiSolver<6, 3>;
template class ClosedFormRiccatiSolver<1, 3>;
template class ClosedFormRiccatiSolver<2, 3>;
template class ClosedFormRiccatiSolver<3, 3>;

}  // namespace qsddre::riccati
