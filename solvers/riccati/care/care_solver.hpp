#pragma once
// Continuous algebraic Riccati equation (paper Eq. 16)
//
//     A^T X + X A - X S X + Q = 0,      S = B R^-1 B^T,
//
// both roots on request:
//   RootSign::Stabilizing      K_ss^+ : A - S X stable (Re lambda < 0)
//   RootSign::AntiStabilizing  K_ss^- : A - S X anti-stable (Re lambda > 0)
// The paper's spelling of the negative root (end of Section 5),
// K_ss^- = -K_n^+ with K_n^+ the stabilising solution for -A, is
// solve_negative_root_paper(); it computes the same matrix by another route
// (tests check the two agree).
//
// Default method (Laub): ordered real Schur form of the Hamiltonian
// H = [[A, -S], [-Q, -A^T]] (LAPACK dgees with an eigenvalue selector, optional
// dgebal balancing), X = U21 U11^-1, symmetrised. Second method:
// Newton–Kleinman from a given X0, falling back to the Schur method when it
// does not converge to the requested root (report.fell_back).
//
// Decoupled problems (CareOptions::decoupling): when A, S and Q couple the
// states only within disjoint groups (block diagonal up to a permutation: the
// quadrotor's translation subsystem is three independent axes), the CARE is
// one CARE per group, and both roots are block diagonal in the groups (the
// block-diagonal assembly of the groups' roots solves the CARE and has the
// requested closed-loop spectrum; each root is unique). The Schur method then
// orders one 2k x 2k Hamiltonian per group of k states instead of the 2n x 2n
// one: O(sum k^3) instead of O(n^3). The groups are the connected components
// of the graph with an edge i - j wherever A, S or Q has a nonzero (i, j) or
// (j, i) entry: an O(n^2) scan. A group whose A, S and Q equal an earlier
// group's, entry for entry, gets a copy of that group's root
// (report.repeated_groups).
//
// The solver owns its workspace; after the first call at a given n a solve
// does not allocate (failure messages excepted).

#include <Eigen/Core>
#include <limits>
#include <string>
#include <string_view>

#include "solvers/riccati/dense/state_groups.hpp"
#include "solvers/riccati/lyapunov/lyapunov_solver.hpp"

namespace qsddre::riccati {

enum class RootSign { Stabilizing, AntiStabilizing };
enum class Balancing { Off, On };
enum class Decoupling { Off, On };

struct CareOptions {
  RootSign root = RootSign::Stabilizing;
  /// On by default: dgebal scaling of H (the orientation Hamiltonian, with
  /// ||S|| ~ 4e4 against ||Q|| ~ 2, loses ~6 digits without it).
  Balancing balancing = Balancing::On;
  /// On by default: split a CARE whose states fall into uncoupled groups into
  /// one CARE per group (see the top of this file). Off solves the 2n x 2n
  /// Hamiltonian whatever its structure.
  Decoupling decoupling = Decoupling::On;
  /// A Hamiltonian eigenvalue with |Re lambda| <= tol * ||H||_F counts as on
  /// the imaginary axis (H: the Hamiltonian that is ordered, a decoupled
  /// group's when the problem is split). Default 100 eps: indistinguishable
  /// from the axis at working precision (a backward-stable Schur form
  /// perturbs a simple eigenvalue by ~eps ||H||). Larger values reject solvable CAREX cases
  /// (carex 13: ||H|| ~ 1e12; carex 14: |Re lambda| ~ 5e-13 yet well solvable);
  /// defective axis eigenvalues (perturbed by ~sqrt(eps)) are caught by the
  /// residual check instead.
  double imaginary_axis_tolerance = 100.0 * std::numeric_limits<double>::epsilon();
  /// Own accuracy check: a relative residual above this is InaccurateResult
  /// (the Schur method first tries max_refinement_steps Newton steps).
  double max_relative_residual = 1e-8;
  /// U11 with reciprocal condition number below this is treated as singular.
  double min_rcond_u11 = 1e3 * std::numeric_limits<double>::epsilon();
  int max_newton_iterations = 30;
  /// Schur method: a root whose relative residual exceeds
  /// max_relative_residual gets up to this many Newton steps in correction
  /// form (care_solver.cpp, finish_with_refinement) before it is reported
  /// InaccurateResult; 0 = none. Each step costs one Lyapunov solve.
  int max_refinement_steps = 3;
  /// Newton stops when ||X_{k+1} - X_k||_F <= tol ||X_{k+1}||_F (quadratic
  /// convergence: the iterate after such a step is accurate to rounding).
  double newton_step_tolerance = 1e-12;
  /// Sign-function method (sign_function_care.hpp): iteration limit. Newton with
  /// determinant scaling needs ~log2(spread of |eigenvalues|) + 3 steps.
  int max_sign_iterations = 60;
};

enum class CareStatus {
  Success,
  HamiltonianImaginaryAxis,  ///< eigenvalue of the Hamiltonian within tolerance of the imaginary axis
  NoStabilizingSolution,     ///< the requested root does not exist / basis U11 singular
  NotConverged,              ///< dgees, the Newton or the sign iteration did not converge
  InaccurateResult,          ///< relative residual above max_relative_residual
  NonFiniteIntermediate,     ///< the Hamiltonian or an iterate formed from finite input is not finite
};

[[nodiscard]] std::string_view to_string(CareStatus status);

/// How the closed-form and steady-state solvers find the CARE root(s)
/// (finite_horizon/care_root_tracker.hpp):
/// SignFunction: both roots from one matrix sign function of the Hamiltonian
///   (sign_function_care.hpp), falls back to Schur when it fails. With
///   warm_start On (fixed sizes), a problem after a solved one is first
///   given to the chord iteration from the last pair of roots
///   (chord_care_roots.hpp), which refuses rather than guesses. The fastest
///   on the quadrotor subsystems.
/// Schur: ordered Schur form of the Hamiltonian for every new problem.
/// Newton: Newton–Kleinman from the previous root when warm_start is On
///   (Schur for the first call and as fall-back).
enum class CareMethod { SignFunction, Schur, Newton };
enum class WarmStart { Off, On };

struct CareReport {
  CareStatus status = CareStatus::Success;
  std::string message;  ///< empty on success; names the quantity and its value otherwise
  double relative_residual = std::numeric_limits<double>::quiet_NaN();  ///< ||res||_F / ||X||_F
  double rcond_u11 = std::numeric_limits<double>::quiet_NaN();  ///< dgecon, 1-norm (Schur only; min over groups)
  int decoupled_groups = 1;  ///< independent CAREs the Schur method split the problem into (Decoupling::On)
  int repeated_groups = 0;   ///< of those, groups identical to an earlier one, whose root was copied
  /// Spectral abscissa of the matrix that must be stable: A - S X for the
  /// stabilising root, -(A - S X) for the anti-stabilising one (< 0 = as requested).
  double closed_loop_spectral_abscissa = std::numeric_limits<double>::quiet_NaN();
  int iterations = 0;         ///< Newton iterations (0 for Schur)
  int refinement_steps = 0;   ///< Newton refinement steps taken after the Schur method (max_refinement_steps)
  bool fell_back = false;     ///< Newton (or the sign method) did not converge; result is from the Schur method
  bool warm_started = false;  ///< started from the previous root (Newton–Kleinman)
  [[nodiscard]] bool ok() const { return status == CareStatus::Success; }
};

class CareSolver {
 public:
  using Matrix = Eigen::MatrixXd;
  explicit CareSolver(Eigen::Index n = 0) { resize(n); }
  void resize(Eigen::Index n);

  /// Ordered Schur method. X is written when a root was computed: on success,
  /// and on InaccurateResult (the root that failed the residual check).
  CareReport solve_schur(const Eigen::Ref<const Matrix>& A, const Eigen::Ref<const Matrix>& S,
                         const Eigen::Ref<const Matrix>& Q, const CareOptions& options, Eigen::Ref<Matrix> X);

  /// Newton–Kleinman from X0 (whose closed loop must already have the
  /// requested sign); falls back to solve_schur when it does not converge.
  CareReport solve_newton(const Eigen::Ref<const Matrix>& A, const Eigen::Ref<const Matrix>& S,
                          const Eigen::Ref<const Matrix>& Q, const Eigen::Ref<const Matrix>& X0,
                          const CareOptions& options, Eigen::Ref<Matrix> X);

  /// Paper spelling (Section 5): K_ss^- = -K_n^+, K_n^+ the stabilising
  /// solution of -K A - A^T K - K S K + Q = 0. Schur method, options.root ignored.
  CareReport solve_negative_root_paper(const Eigen::Ref<const Matrix>& A, const Eigen::Ref<const Matrix>& S,
                                       const Eigen::Ref<const Matrix>& Q, const CareOptions& options,
                                       Eigen::Ref<Matrix> X);

  /// ||A^T X + X A - X S X + Q||_F / ||X||_F (denominator floored at ||Q||_F, then DBL_MIN).
  double relative_residual(const Eigen::Ref<const Matrix>& A, const Eigen::Ref<const Matrix>& S,
                           const Eigen::Ref<const Matrix>& Q, const Eigen::Ref<const Matrix>& X);

 private:
  /// The ordered Schur method on one k x k CARE (k <= n_, in the workspace's
  /// leading entries); X written only on success; no residual check.
  CareReport schur_core(const Eigen::Ref<const Matrix>& A, const Eigen::Ref<const Matrix>& S,
                        const Eigen::Ref<const Matrix>& Q, const CareOptions& options, Eigen::Ref<Matrix> X);
  /// Ac^T Y + Y Ac + C = 0 with Ac = A - S X: the Lyapunov solve of a
  /// Newton–Kleinman step and of a refinement step. Returns the spectral
  /// abscissa of the matrix that must be stable for `root` (Ac, or -Ac for
  /// the anti-stabilising root); NaN when the Lyapunov solve fails.
  double closed_loop_lyapunov(const Eigen::Ref<const Matrix>& A, const Eigen::Ref<const Matrix>& S,
                              const Eigen::Ref<const Matrix>& X, const Eigen::Ref<const Matrix>& C, RootSign root,
                              Eigen::Ref<Matrix> Y);
  /// finish(), then Newton refinement of an InaccurateResult root.
  CareReport finish_with_refinement(const Eigen::Ref<const Matrix>& A, const Eigen::Ref<const Matrix>& S,
                                    const Eigen::Ref<const Matrix>& Q, const CareOptions& options, Eigen::Ref<Matrix> X,
                                    CareReport report);
  CareReport finish(const Eigen::Ref<const Matrix>& A, const Eigen::Ref<const Matrix>& S,
                    const Eigen::Ref<const Matrix>& Q, const CareOptions& options, Eigen::Ref<Matrix> X,
                    CareReport report);

  Eigen::Index n_ = -1;
  Matrix H_, T_, U_, U11_, Xt_, residual_, work_nn_, closed_loop_, lyap_rhs_, X_iter_, X_next_, A_negated_;
  Matrix group_A_, group_S_, group_Q_, group_X_, assembled_X_;  // one group's CARE; the assembled root
  Eigen::VectorXd wr_, wi_, work_, balance_scale_, gecon_work_;
  Eigen::VectorXi bwork_, ipiv_, iwork_;
  StateGroups<Eigen::Dynamic> groups_;  // groups of mutually coupled states (see the top of this file)
  LyapunovSolver lyapunov_;
};

}  // namespace qsddre::riccati
