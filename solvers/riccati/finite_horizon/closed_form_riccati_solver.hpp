#pragma once
// `lyapunov-negative` and `lyapunov-positive`: the closed form of paper
// Section 5 (Eqs. 16-22) for a chosen root K_ss of the CARE (16):
//
//     S   = B R^-1 B^T
//     Acl = A - S K_ss                                   (closed loop)
//     E   : Acl E + E Acl^T = S                          (Eq. 22)
//     Pf  = (F - K_ss)^-1                                (boundary condition of Eq. 20)
//     P   = E + exp(-Acl tau) (Pf - E) exp(-Acl^T tau)   (Eq. 21, tau = tf - t)
//     K   = K_ss + P^-1
//
// For a frozen problem this is exact (the paper's "approximation" is only the
// neglected state dependence). At 6 x 3, a problem whose states fall into
// uncoupled groups of at most 3 states is solved group by group
// (decoupled_closed_form.hpp; options.decoupling).
//
// How E is found: with the sign-function CARE method (default) both roots are
// known and E = (K_other - K_ss)^-1 exactly (D = K_other - K_ss solves
// Acl^T D + D Acl - D S D = 0, i.e. D^-1 solves Eq. 22); the sign function
// W gives it without an inverse, E = -+W12 / 2 (sign_function_care.hpp), so no Schur
// form of Acl and no Lyapunov solve is needed for the negative root.
// Otherwise (Schur or Newton method) Eq. (22) is
// solved by Bartels–Stewart. The positive root evaluates Eq. (21) in the
// Schur coordinates of Acl (see solve_equation_22). Everything that does not depend on tau (K_ss, Acl, E,
// D = Pf - E and their norms) is cached, so a new horizon on the same
// problem costs one 6x6 exponential, two products and one factorisation
// ("only tau changed" reuse).
//
// Negative root (the paper's choice): Acl anti-stable, exp(-Acl tau) decays,
// P -> E and K -> K_ss^- + E^-1 = K_ss^+. Positive root: exp(-Acl tau) grows,
// P grows; the solver reports
// ExponentialOverflow, or InaccurateResult once its rounding-error estimate
//   err(K)/||K|| ~ n u (||E|| + ||e^{-Acl tau}||^2 ||Pf - E||) ||P^-1||^2 / ||K||
// (first-order perturbation of the inverse) exceeds options.max_error_estimate.
// Once u ||e^{-Acl tau}||^2 exceeds it as well, that model, evaluated at the
// computed P^-1, can miss the slow modes lost in the rounding of P; the answer
// is then checked against the same K written in decaying exponentials (the
// stabilising form below, with G = -E), and the difference joins the estimate;
// a stabilising form that forms no K (singular I + X0 W, overflow) is no
// second opinion, and the answer is InaccurateResult.
// diagnostics.relative_residual is the CARE residual of K_ss: with the
// analytic dK/dtau of Eq. (21) the DRE residual reduces to exactly that.
// F = K_ss (to the accuracy of K_ss) gives K = F for every horizon; another
// singular F - K_ss is SingularTerminalDifference.
//
// Cancellation (negative root): K = K_ss^- + P^-1 subtracts two matrices of
// size ||K_ss^-|| to leave K, which tends to K_ss^+. A stable mode much
// faster than its control authority (scalar: a << -b sqrt(q), where
// k^- / k^+ ~ -4 a^2 / (b^2 q)) makes ||K_ss^-|| >> ||K|| and the rounding
// error of K_ss^- (relative ~u times the CARE's conditioning) is amplified by
// that ratio (a 1e4 : 1e-2 stiff chain: ratio 2e6, errors 1e-8..3e-7). When
// ||K_ss^-|| > ClosedFormHardness::kCancellationRatio ||K_ss^+||, the negative-root solver
// evaluates instead the form about the stabilising root, in which every
// exponential decays and no term is larger than K (Davison–Maki's solution
// of the Bernoulli equation for K - K_ss^+, cf. Eqs. 19-20):
//
//     Acl+ = A - S K_ss^+ (stable),  G : Acl+ G + G Acl+^T + S = 0
//     M = exp(Acl+ tau),  W = G - M G M^T = int_0^tau exp(Acl+ s) S exp(Acl+^T s) ds
//     K = K_ss^+ + M^T (F - K_ss^+) (I + W (F - K_ss^+))^-1 M
//
// with K_ss^+ from the sign function (or the Schur method) refined by
// Newton–Kleinman. Such problems are flagged hard (the perturbation check runs).

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/LU>
#include <memory>

#include "solvers/riccati/finite_horizon/care_root_tracker.hpp"
#include "solvers/riccati/finite_horizon/finite_horizon_riccati_solver.hpp"
#include "solvers/riccati/finite_horizon/input_coupling.hpp"
#include "solvers/riccati/lyapunov/lyapunov_solver.hpp"

namespace qsddre::riccati {

/// Cheap signs (computed once per frozen problem) that the closed form's
/// first-order rounding model may miss the error, which make solve() run its
/// perturbation check (Verification::Auto): see hard().
struct ClosedFormHardness {
  /// 1e2: the negative root's cancellation then costs at most two digits;
  /// the quadrotor's roots are of one size (ratio ~1: A has zero eigenvalues).
  static constexpr double kCancellationRatio = 1e2;
  int care_iterations = 0;      ///< sign-function steps: ~log2(spread of |lambda(H)|) + 3
  double departure = 0.0;       ///< ||Acl^T Acl - Acl Acl^T||_F / ||Acl||_F^2 (0 = normal)
  double root_spread = 0.0;     ///< max / min |diagonal of K_ss| (state scaling)
  double terminal_rcond = 1.0;  ///< rcond(F - K_ss) (1 when F = K_ss)
  /// ||Acl||_F ||E||_F / ||S||_F, E of Eq. (22): ~ ||Acl|| / sep(Acl), the
  /// Lyapunov operator's (and the CARE's) conditioning; large when the
  /// closed loop has eigenvalues near the imaginary axis (light damping, small Q)
  double lyapunov_ratio = 0.0;
  bool sign_function = true;  ///< the CARE root came from the sign function
  /// ||K_ss^-||_F / ||K_ss^+||_F when the negative-root solver compared them
  /// (0 otherwise); above kCancellationRatio it uses the stabilising form
  double root_cancellation = 0.0;
  /// What the ratios above are formed from (Verification::Auto): the squared
  /// Frobenius norms of Acl, Acl^T Acl - Acl Acl^T, E, S, F - K_ss and its
  /// inverse, and the extremes of |diagonal of K_ss|. A problem solved in
  /// uncoupled groups (decoupled_closed_form.hpp) adds its groups' parts and
  /// so gets the indicators of its assembled block-diagonal matrices: the
  /// ones the coupled solve would have, and the same perturbation checks.
  struct Parts {
    double closed_loop = 0.0, commutator = 0.0, gap_inverse = 0.0, input_weight = 0.0;
    double terminal = 0.0, terminal_inverse = 0.0;  ///< 0 when F = K_ss
    double root_diagonal_max = 0.0, root_diagonal_min = std::numeric_limits<double>::infinity();
  } parts;
  [[nodiscard]] bool hard() const;
};

class DecoupledClosedForm;

template <int N, int M>
class ClosedFormRiccatiSolver final : public FiniteHorizonRiccatiSolver<N, M> {
 public:
  using Base = FiniteHorizonRiccatiSolver<N, M>;
  using typename Base::Problem;
  using typename Base::Result;
  using MatN = Eigen::Matrix<double, N, N>;

  ClosedFormRiccatiSolver(RootSign root, const RiccatiSolverOptions& options);
  ~ClosedFormRiccatiSolver() override;
  [[nodiscard]] std::string_view name() const override;
  void reset() override;
  /// The indicators of the last prepared problem.
  [[nodiscard]] const ClosedFormHardness& hardness() const { return hardness_; }
  /// Uncoupled groups the last problem was solved in (decoupled_closed_form.hpp;
  /// 6 x 3 with options.decoupling On), 1 when it was solved coupled.
  [[nodiscard]] int decoupled_groups() const { return decoupled_groups_; }
  /// Of those, groups equal to an earlier one, whose K was copied (0 when solved coupled).
  [[nodiscard]] int repeated_groups() const { return decoupled_groups_ > 1 ? repeated_groups_ : 0; }

 protected:
  void do_solve(const Problem& problem, double horizon_s, Result& result) override;
  typename Base::VerificationRequest verification_wanted(const Problem& problem, const Result& result) const override;

 private:
  bool prepare(const Problem& problem, Result& result);
  bool solve_equation_22(Result& result);
  void evaluate(double horizon_s, Result& result);
  /// Negative root: K_ss^+ into K_plus_ when ||K_ss^-|| > kCancellationRatio
  /// ||K_ss^+|| (then true); hardness_.root_cancellation set either way.
  bool needs_stabilising_form(const Problem& problem, const MatN& S);
  bool prepare_stabilising_form(const Problem& problem, const MatN& S, Result& result);
  /// K of the stabilising form into result.K; false when no finite K was
  /// formed (the status says why; result.K is then unusable).
  bool evaluate_stabilising_form(double horizon_s, Result& result);
  /// Positive root, u ||exp(-Acl tau)||^2 > max_error_estimate: the answer
  /// against the stabilising form (see the .cpp); InaccurateResult if they differ.
  void cross_check_growing_form(double horizon_s, double exponential_norm, Result& result);

  friend class DecoupledClosedForm;  // runs do_solve on each group's solver

  RootSign root_;
  RiccatiSolverOptions options_;
  /// 6 x 3 only (null otherwise, and with options.decoupling Off)
  std::unique_ptr<DecoupledClosedForm> decoupled_;
  int decoupled_groups_ = 1;
  int repeated_groups_ = 0;
  CareRootTracker<N, M> tracker_;
  LyapunovSolver lyapunov_;
  InputCoupling<N, M> coupling_;
  Eigen::PartialPivLU<MatN> lu_;
  bool cache_valid_ = false;
  bool terminal_is_root_ = false;
  MatN last_F_;
  // Cached per frozen problem: K_ss, exponent -Acl (or -T), E (Eq. 22),
  // D = Pf - E, Schur vectors V of Acl when schur_coordinates_ (S in coupling_)
  MatN K_ss_, exponent_, E_, D_, V_, work_, work2_, exp_, P_;
  bool schur_coordinates_ = false;
  // The stabilising form (negative root, cancellation; positive root, the
  // cross-check): K_ss^+, Acl+ = A - S K_ss^+, its Gramian G, X0 = F - K_ss^+
  bool stabilising_form_ = false;
  MatN K_plus_, stable_exponent_, G_, X0_;
  Result cross_check_;
  CareSolver care_;
  double g_norm_ = 0.0, acl_norm_ = 0.0;
  double e_norm_ = 0.0, d_norm_ = 0.0;
  RiccatiDiagnostics care_diagnostics_;
  ClosedFormHardness hardness_;
};

extern template class ClosedFormRiccatiSolver<Eigen::Dynamic, Eigen::Dynamic>;
extern template class ClosedFormRiccatiSolver<6, 3>;
// The group sizes DecoupledClosedForm serves.
extern template class ClosedFormRiccatiSolver<1, 3>;
extern template class ClosedFormRiccatiSolver<2, 3>;
extern template class ClosedFormRiccatiSolver<3, 3>;

}  // namespace qsddre::riccati
