#pragma once
// The finite-horizon Riccati plug point (docs/architecture.md, section 2).
//
// Input: a frozen problem (A, B, Q, R, F) and a horizon tau = tf - t >= 0.
// Output: the symmetric K(t) of the differential Riccati equation
//
//     -dK/dt = Q + K A + A^T K - K B R^-1 B^T K,   K(tf) = F      (paper Eq. 15)
//
// with a status, diagnostics the solver computed itself, and counters.
// The gain is G = R^-1 B^T K and the control u = -G x (paper Eq. 14).
//
// Shape: one public non-virtual entry point solve() that validates the problem
// once and calls the protected virtual do_solve(). Two instantiations are
// compiled: Dynamic x Dynamic (any n, m) and 6 x 3 (the quadrotor subsystems,
// allocation-free); solvers are registered by name in solver_registry.hpp,
// once for both sizes. Numerical outcomes are statuses; a solver never returns a
// non-finite K with a success status.

#include <Eigen/Core>
#include <limits>
#include <memory>
#include <string>
#include <string_view>

#include "solvers/riccati/finite_horizon/riccati_solver_options.hpp"
#include "solvers/riccati/finite_horizon/riccati_status.hpp"

namespace qsddre::riccati {

template <int N, int M>
struct RiccatiProblem {
  Eigen::Matrix<double, N, N> A;  ///< state matrix (frozen SDC A(x))
  Eigen::Matrix<double, N, M> B;  ///< input matrix
  Eigen::Matrix<double, N, N> Q;  ///< state weight, symmetric positive semidefinite
  Eigen::Matrix<double, M, M> R;  ///< input weight, symmetric positive definite
  Eigen::Matrix<double, N, N> F;  ///< terminal weight K(tf), symmetric positive semidefinite
};

/// What a solver computed about its own answer (NaN = not applicable).
struct RiccatiDiagnostics {
  double relative_residual = std::numeric_limits<double>::quiet_NaN();  ///< DRE (or CARE) residual, relative
  double care_relative_residual = std::numeric_limits<double>::quiet_NaN();
  double rcond_u11 = std::numeric_limits<double>::quiet_NaN();  ///< conditioning of the inverted basis
  double closed_loop_spectral_abscissa = std::numeric_limits<double>::quiet_NaN();
  double exponential_norm = std::numeric_limits<double>::quiet_NaN();  ///< ||exp(.)|| growth signal
  double error_estimate = std::numeric_limits<double>::quiet_NaN();    ///< integrators' own estimate
  int iterations = 0;        ///< Newton iterations, sub-intervals, or integrator steps
  long rhs_evaluations = 0;  ///< backward-integration solvers
  bool warm_started = false;
  bool fell_back = false;  ///< warm start / Newton fell back to the cold Schur path
};

template <int N>
struct RiccatiResult {
  RiccatiStatus status = RiccatiStatus::Success;
  Eigen::Matrix<double, N, N> K;
  RiccatiDiagnostics diagnostics;
  std::string message;  ///< empty on success; names the quantity and its value otherwise
  [[nodiscard]] bool ok() const { return status == RiccatiStatus::Success; }
};

/// Counters accumulated over the life of a solver object.
struct RiccatiCounters {
  long calls = 0;
  long failures = 0;
  long warm_starts = 0;
  long fallbacks = 0;
};

template <int N, int M>
class FiniteHorizonRiccatiSolver {
 public:
  using Problem = RiccatiProblem<N, M>;
  using Result = RiccatiResult<N>;

  virtual ~FiniteHorizonRiccatiSolver() = default;

  /// K(tf - horizon_s). Validates the problem (finite entries, shapes,
  /// R > 0, Q and F symmetric PSD, horizon >= 0) and returns a failure status
  /// naming the problem if it is unusable; otherwise calls do_solve and
  /// checks the result is finite, symmetric and PSD. When the solver asks for
  /// it (verification_wanted), a successful answer is checked by small-sample
  /// statistical condition estimation (Kenney & Laub 1994): do_solve again on
  /// kVerificationSamples copies of the problem whose entries are perturbed
  /// by a relative 2^-50 (~4 u, the rounding of the data), and the error
  /// estimate becomes max(own estimate, kVerificationSafety x the largest
  /// relative change of K). The spread measures the problem's conditioning
  /// and the algorithm's own rounding errors (which change chaotically with
  /// the data), not truncation or iteration errors. An estimate above
  /// max_error_estimate, or a perturbed solve that fails, is InaccurateResult.
  Result solve(const Problem& problem, double horizon_s);

  static constexpr int kVerificationSamples = 2;
  static constexpr double kVerificationSafety = 10.0;

  [[nodiscard]] virtual std::string_view name() const = 0;
  [[nodiscard]] const RiccatiCounters& counters() const { return counters_; }
  /// Forgets warm-start state (the next call is cold).
  virtual void reset() {}

 protected:
  /// Called with a validated problem; fills result.K, diagnostics and status.
  virtual void do_solve(const Problem& problem, double horizon_s, Result& result) = 0;
  /// Whether solve() should run the perturbation check on this successful
  /// result, and the estimate above which the answer is InaccurateResult
  /// (default: no check, the solver's own estimate stands). Called after
  /// do_solve, so a solver may base it on what it computed.
  struct VerificationRequest {
    bool wanted = false;
    double max_error_estimate = 0.0;
  };
  [[nodiscard]] virtual VerificationRequest verification_wanted(const Problem& /*problem*/,
                                                                const Result& /*result*/) const {
    return {};
  }
  /// The request options.verification makes: Always and Off decide alone;
  /// Auto checks when the solver judges the problem `hard`.
  /// Whether do_solve keeps something of the last problem for the next call
  /// (warm start, "only tau changed" reuse); then the perturbation check
  /// solves the problem itself once more after the perturbed solves. A
  /// solver that keeps nothing says false and saves that solve.
  [[nodiscard]] virtual bool remembers_last_problem() const { return true; }
  [[nodiscard]] static VerificationRequest verification_request(const RiccatiSolverOptions& options, bool hard) {
    const bool wanted =
        options.verification == Verification::Always || (options.verification == Verification::Auto && hard);
    return {wanted, options.max_error_estimate};
  }
  RiccatiCounters counters_;

 private:
  // The last problem that passed validation: a call with the same shapes and
  // the same weights Q, R, F (bitwise; in closed loop only A and B change)
  // skips the weight checks (R > 0 and Q, F PSD: ~0.3 us, a sixth of a call
  // that changes only tau) and checks the horizon and that A, B are finite.
  Problem last_valid_problem_;
  bool have_last_valid_problem_ = false;
  void verify(const Problem& problem, double horizon_s, Result& result, double max_error_estimate);
  Problem perturbed_;
};

/// The checks solve() makes before calling a solver (shapes, finite entries,
/// R > 0, Q and F symmetric PSD, horizon >= 0). False, with result.status and
/// result.message naming the problem, if the problem is unusable. For callers
/// that hand a problem to another algorithm (riccati_solve --root: a CARE).
template <int N, int M>
bool validate_problem(const RiccatiProblem<N, M>& problem, double horizon_s, RiccatiResult<N>& result);

using DynamicRiccatiSolver = FiniteHorizonRiccatiSolver<Eigen::Dynamic, Eigen::Dynamic>;
using SubsystemRiccatiSolver = FiniteHorizonRiccatiSolver<6, 3>;  ///< quadrotor subsystems
using DynamicProblem = RiccatiProblem<Eigen::Dynamic, Eigen::Dynamic>;
using SubsystemProblem = RiccatiProblem<6, 3>;

extern template class FiniteHorizonRiccatiSolver<Eigen::Dynamic, Eigen::Dynamic>;
extern template class FiniteHorizonRiccatiSolver<6, 3>;
extern template class FiniteHorizonRiccatiSolver<1, 3>;
extern template class FiniteHorizonRiccatiSolver<2, 3>;
extern template class FiniteHorizonRiccatiSolver<3, 3>;
extern template bool validate_problem(const DynamicProblem&, double, RiccatiResult<Eigen::Dynamic>&);
extern template bool validate_problem(const SubsystemProblem&, double, RiccatiResult<6>&);

}  // namespace qsddre::riccati
