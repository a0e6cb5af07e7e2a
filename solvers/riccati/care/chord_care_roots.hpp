#pragma once
// Both CARE roots of a problem near the last one, by a chord iteration from
// the last roots: the warm start of the sign-function method
// (care_root_tracker.hpp, WarmStart::On), whose 12 x 12 Newton steps it
// replaces on the calls of a control loop.
//
// For a root X of A^T X + X A - X S X + Q = 0 (paper Eq. 16), Newton's step
// solves the Lyapunov equation M^T dX + dX M = -R(X), M = A - S X, R the
// residual. The chord iteration keeps one operator L(Y) = M_ref^T Y + Y M_ref,
// formed on the N (N + 1) / 2 independent entries of a symmetric Y and
// inverted once, across its steps and across calls:
//
//     X_{k+1} = X_k - L^-1(R(X_k))
//
// It converges linearly, with rate ~ ||L^-1 (L_X - L)|| (L_X the operator at
// the root): at 1 kHz the closed loop moves little between calls. It starts
// from a polynomial extrapolation of the last calls' roots, of degree 0, 1 or
// 2: X_last plus the last first difference, plus the last second difference.
// The error of a degree-d prediction is the (d+1)-th difference of the roots,
// so each accepted call measures all three; the degree whose recent errors
// (kPredictionAveraging) are smallest is used. The problems of a control loop
// drift smoothly, and there the quadratic prediction wins: along the
// quadrotor's trajectory at 1 kHz the starting relative residual is ~4e-10
// from it, ~2e-7 from the linear one, ~4e-5 from the last roots (6.2, 9.4
// and 10.6 chord steps per call). Where measurement noise moves each call's
// problem (the Monte Carlo campaign: starting residuals ~6e-4),
// extrapolating amplifies the noise and the last roots win.
// When a step contracts by less than kMaxContraction, L is formed again at
// the current iterate (a Newton step), at most once per root and call, and
// only for an operator that has served kMinCallsPerOperator calls (forming
// one costs about what the sign function does); otherwise a step that still
// contracts by kMaxSlowContraction goes on with the operator as it is. A
// slower step, or more than kMaxCorrections steps, refuses.
//
// Stopping rule: the relative residual (care_residual.hpp) of the iterate is
// at most 2n u (the rounding level of the 2n x 2n Hamiltonian, the sign
// function's); or the steps have stopped improving at the floor the
// residual's rounding sets: a stagnating step with the residual within
// kWellSolvedCareResidual, or a step within kFloorSteps of the rounding
// level n u ||X||_F. The reported residual is that of the returned root.
//
// Back-off: after a refusal, and after an accepted call while the average
// work of the recent calls (kFormationWork: chord steps and formations
// counted at their measured cost) exceeds the sign function's, the next
// kBackoff.. calls go straight to the sign function (the wait doubles each
// time in a row, up to kMaxBackoff). Problems that move too fast for the
// chord then cost what the sign function costs, and those it serves keep it:
// the quadrotor's trajectory at 1 kHz (5.8 steps per call for both roots, a
// formation every ~30 calls), and the standard Monte Carlo campaign's noisy
// recoveries (84 % of the orientation calls; bench/README.md, "The chord
// warm start" and the sections after it).
//
// A result is a promise of the same kind as the sign function's, so it is
// accepted only when
//   - both roots converged and their relative residuals are at most
//     options.max_relative_residual;
//   - D = X+ - X- is positive definite (Cholesky): then X+ is the
//     stabilising root and X- the anti-stabilising one. For two solutions,
//     E = D^-1 solves (A - S X-) E + E (A - S X-)^T = S and
//     (A - S X+) E + E (A - S X+)^T = -S (subtract the two CAREs), and a
//     positive definite solution E of such a Lyapunov equation with S >= 0
//     leaves no eigenvalue of A - S X+ in the open right half-plane and none
//     of A - S X- in the open left one. An eigenvalue on the imaginary axis
//     makes L singular (lambda_i + lambda_j = 0), which the pivots of its
//     inverse show;
//   - rcond_F(D) >= options.min_rcond_u11, the test the sign function makes
//     on W12 = -2 D^-1.
// Otherwise it refuses and the caller runs the sign function, whose roots
// become the next starting point. Fixed sizes only; no allocation.

#include <Eigen/Core>
#include <limits>

#include "solvers/riccati/care/care_solver.hpp"

namespace qsddre::riccati {

struct ChordCareReport {
  bool ok = false;
  /// why it refused (a static string; empty on success)
  const char* refusal = "";
  int corrections = 0;  ///< chord steps, both roots
  int rebuilds = 0;     ///< operators formed again (Newton steps), both roots
  double stabilizing_relative_residual = std::numeric_limits<double>::quiet_NaN();
  double anti_stabilizing_relative_residual = std::numeric_limits<double>::quiet_NaN();
  double gap_conditioning = std::numeric_limits<double>::quiet_NaN();  ///< rcond_F(X+ - X-)
  /// degree of the extrapolation the call started from (0: the last roots)
  int prediction_degree = 0;
  /// the larger relative residual of the two starting points (how far the
  /// prediction was from the roots; NaN if no iterate was measured)
  double start_relative_residual = std::numeric_limits<double>::quiet_NaN();
};

template <int N>
class ChordCareRoots {
  static_assert(N != Eigen::Dynamic && N >= 1, "fixed sizes only");

 public:
  static constexpr int kUnknowns = N * (N + 1) / 2;
  /// A step that shrinks by less than this against the step before forms L
  /// again. Forming L pays where the operator has gone stale (the closed loop
  /// has drifted since); where each call starts far from its root (the Monte
  /// Carlo campaign's noisy recoveries: residuals ~1e-3), the first steps
  /// contract by ~0.01-0.05 from the linearisation error alone, which a fresh
  /// operator does not remove. Chosen on the back-off's cost model and on
  /// the chord's tests of drifting problems (the values tried and their
  /// figures: bench/README.md, "Forming the chord's operator less often").
  static constexpr double kMaxContraction = 0.05;
  /// Chord steps per root and call; more refuses (the sign function costs about as much).
  static constexpr int kMaxCorrections = 8;
  /// Calls an operator must have served (refused calls included) before a
  /// slow step may form it again: forming one costs about what the sign
  /// function does (37k against 36k instructions at 6 x 6, callgrind).
  /// More calls starve a problem that drifts steadily (same section).
  static constexpr int kMinCallsPerOperator = 4;
  /// Until then (or after forming it in this call) a step that shrinks by at
  /// least this much goes on with the operator; a slower one refuses.
  static constexpr double kMaxSlowContraction = 0.25;
  /// The cost model of the back-off, in chord steps (a residual and an
  /// application of L^-1: 1.7k instructions at 6 x 6, callgrind): forming L
  /// costs 37k instructions, the rest of an accepted call (the final
  /// residuals, the pair check, E) 3.5k, the sign function with its
  /// extraction and residuals 36k.
  static constexpr double kFormationWork = 22.0;
  static constexpr double kFixedWork = 2.0;
  static constexpr double kSignWork = 21.0;
  /// Calls the average work is taken over (exponential weights 1/kWorkAveraging).
  static constexpr double kWorkAveraging = 8.0;
  /// Calls that skip the chord after a refusal, or after an accepted call
  /// while the average work exceeds the sign function's (doubling each time
  /// in a row, up to kMaxBackoff).
  static constexpr int kBackoff = 1;
  static constexpr int kMaxBackoff = 64;
  /// Accepted calls the prediction errors are averaged over (exponential
  /// weights 1/kPredictionAveraging): a few, so that a change of regime
  /// (noise to smooth flight) switches the degree within a few calls.
  static constexpr double kPredictionAveraging = 4.0;
  /// The highest degree of the extrapolation of the roots.
  static constexpr int kMaxPredictionDegree = 2;
  using MatN = Eigen::Matrix<double, N, N>;

  /// The roots of a solved problem, the next call's starting point. The
  /// operators (formed at earlier closed loops: the chord only needs an
  /// approximate one) and a pending back-off stay.
  void remember(const MatN& stabilizing, const MatN& anti_stabilizing);
  /// No roots, no back-off: as constructed.
  void forget() {
    have_roots_ = false;
    history_ = 0;
    for (double& error : prediction_error_) error = -1.0;
    average_work_ = 0.0;
    roots_[0].operator_valid = roots_[1].operator_valid = false;
    skip_ = 0;
    backoff_ = kBackoff;
  }
  /// Whether solve() would try: remembered roots, and no back-off pending.
  [[nodiscard]] bool ready() const { return have_roots_ && skip_ == 0; }
  /// Counts one call that skips the chord (the back-off).
  void skip() {
    if (skip_ > 0) --skip_;
  }

  /// Both roots of A^T X + X A - X S X + Q = 0 from the remembered ones. On
  /// success they are remembered for the next call; on refusal the roots stay.
  ChordCareReport solve(const MatN& A, const MatN& S, const MatN& Q, const CareOptions& options);
  [[nodiscard]] const MatN& stabilizing() const { return roots_[0].X; }
  [[nodiscard]] const MatN& anti_stabilizing() const { return roots_[1].X; }
  /// (X+ - X-)^-1 (symmetrised), E of Eq. (22) for the anti-stabilising root.
  [[nodiscard]] const MatN& inverse_root_gap() const { return inverse_root_gap_; }

 private:
  /// The operator padded to whole 4-entry vectors, diag(L, I): applying its
  /// inverse column by column, and inverting it, run on full vectors.
  static constexpr int kPadded = (kUnknowns + 3) / 4 * 4;
  using PaddedOperator = Eigen::Matrix<double, kPadded, kPadded>;
  struct Root {
    MatN X;
    /// differences of the roots of the last calls: [0] X - X_before, [1] the
    /// difference of the last two of those (valid when history_ > 0, > 1;
    /// zero before, so that the pass that updates them reads no indeterminate value)
    MatN differences[kMaxPredictionDegree] = {MatN::Zero(), MatN::Zero()};
    /// diag(L, I)^-1 (column-major): L^-1 on the upper triangle, column by
    /// column, in the first kUnknowns columns, zero below row kUnknowns there
    PaddedOperator inverse_operator;
    bool operator_valid = false;
    int calls_served = 0;  ///< calls since the operator was formed (refused ones too)
  };
  /// Iterates X (from root.X) to convergence with root's operator, which it
  /// may form again (kept on refusal: a valid operator, at another point);
  /// the relative residual of the result into relative_residual.
  bool converge(Root& root, MatN& X, const MatN& A, const MatN& S, const MatN& Q, ChordCareReport& report,
                double& relative_residual);
  /// root's L^-1 for M = A - S X; false when L is singular to working precision.
  bool form_operator(Root& root, const MatN& X, const MatN& A, const MatN& S);
  /// step_ = -L^-1(residual_)
  void apply_inverse(const Root& root);
  /// The degree of the extrapolation for this call: the one with the
  /// smallest recent error among those the history allows (an unmeasured
  /// degree counts as best, so a new history tries the highest).
  [[nodiscard]] int prediction_degree() const;
  /// After an accepted call: the prediction errors of every degree the
  /// history allowed (the differences the new roots trials_ make) into the
  /// averages, the new roots and their differences into the history.
  void record_accepted_roots();
  /// Both roots into trials_ and E into inverse_root_gap_; false (report.refusal says why) if refused.
  bool solve_pair(const MatN& A, const MatN& S, const MatN& Q, const CareOptions& options, ChordCareReport& report);

  Root roots_[2];  // [0] stabilising, [1] anti-stabilising
  MatN trials_[2];
  MatN work_, residual_, step_, gap_, inverse_root_gap_;
  bool have_roots_ = false;
  int history_ = 0;  ///< differences in Root::differences that are valid (0 after remember())
  /// squared prediction error of each degree, both roots, averaged over the
  /// recent accepted calls (kPredictionAveraging); < 0: not measured yet
  double prediction_error_[kMaxPredictionDegree + 1] = {-1.0, -1.0, -1.0};
  int skip_ = 0;               ///< calls left to skip after the last refusal
  double average_work_ = 0.0;  ///< of the recent calls, in chord steps (see kFormationWork)
  int backoff_ = kBackoff;     ///< the next refusal's skip
};

extern template class ChordCareRoots<6>;
extern template class ChordCareRoots<1>;
extern template class ChordCareRoots<2>;
extern template class ChordCareRoots<3>;

}  // namespace qsddre::riccati
