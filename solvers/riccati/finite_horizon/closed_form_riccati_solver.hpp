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
// neglected state dependence).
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
// diagnostics.relative_residual is the CARE residual of K_ss: with the
// analytic dK/dtau of Eq. (21) the DRE residual reduces to exactly that.
// F = K_ss (to the accuracy of K_ss) gives K = F for every horizon; another
// singular F - K_ss is SingularTerminalDifference.

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/LU>

#include "solvers/riccati/finite_horizon/care_root_tracker.hpp"
#include "solvers/riccati/finite_horizon/finite_horizon_riccati_solver.hpp"
#include "solvers/riccati/finite_horizon/input_coupling.hpp"
#include "solvers/riccati/lyapunov/lyapunov_solver.hpp"

namespace qsddre::riccati {

template <int N, int M>
class ClosedFormRiccatiSolver final : public FiniteHorizonRiccatiSolver<N, M> {
 public:
  using Base = FiniteHorizonRiccatiSolver<N, M>;
  using typename Base::Problem;
  using typename Base::Result;
  using MatN = Eigen::Matrix<double, N, N>;

  ClosedFormRiccatiSolver(RootSign root, const RiccatiSolverOptions& options);
  [[nodiscard]] std::string_view name() const override;
  void reset() override;

 protected:
  void do_solve(const Problem& problem, double horizon_s, Result& result) override;

 private:
  bool prepare(const Problem& problem, Result& result);
  bool solve_equation_22(Result& result);
  void evaluate(double horizon_s, Result& result);

  RootSign root_;
  RiccatiSolverOptions options_;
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
  double e_norm_ = 0.0, d_norm_ = 0.0;
  RiccatiDiagnostics care_diagnostics_;
};

extern template class ClosedFormRiccatiSolver<Eigen::Dynamic, Eigen::Dynamic>;
extern template class ClosedFormRiccatiSolver<6, 3>;

}  // namespace qsddre::riccati
