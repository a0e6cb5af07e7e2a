#pragma once
// `backward-rk4` and `backward-cvode`: the DRE (paper Eq. 15) integrated from
// tf back to t, i.e. forward in tau = tf - t from P(0) = F to the horizon, as
// an OdeSystem on the packed upper triangle (riccati_ode.hpp), by a registered
// integrator (solvers/ode), named with its options: any registered
// integrator, a plugin's included, makes a backward-integration solver
// (BackwardIntegrationSolver(name, integrator, integrator_options, options)).
//
// Each vouches for its answer with a second, cheaper run that it compares to
// (diagnostics.error_estimate, relative to ||K||_F). A fixed-step integrator
// (Integrator::order() = p > 0) is compared by step doubling, an adaptive one
// (order() = 0) by tolerance proportionality; for the built-ins:
//   backward-rk4    step doubling: the answer uses steps h <= max_step_s (the
//                   horizon in two halves of ceil(horizon / (2 max_step_s))
//                   equal steps each), the comparison run steps of 2h; for a
//                   fourth-order method err(h) ~ ||K_h - K_2h|| / (2^4 - 1)
//                   (Richardson).
//   backward-cvode  tolerance proportionality: the answer uses rtol/atol, the
//                   comparison 10 rtol / 10 atol; err(tight) <= ||K_tight -
//                   K_loose|| / (rho - 1) when the loose error is rho times
//                   the tight one; rho >= 2 is assumed: estimate = the
//                   difference. Tolerance proportionality weakens near
//                   CVODE's rounding floor (rtol <~ 1e-12). CVODE's global
//                   error is ~10-30x rtol: at rtol = 1e-10 the estimate is
//                   near the 1e-8 acceptance threshold and the fast
//                   orientation subsystem is reported InaccurateResult, which
//                   is why the default rtol is 1e-11 (relative_tolerance).
// An estimate above options.max_error_estimate is InaccurateResult (typical:
// a stiff problem with too long a step); an integrator failure is
// IntegratorFailure carrying the integrator's message. The integrators, their
// memory (CVODE) and every workspace are created at construction, so for the
// fixed 6 x 3 size a call does not allocate (failure messages excepted).

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <memory>
#include <string>

#include "solvers/ode/integrator.hpp"
#include "solvers/riccati/finite_horizon/finite_horizon_riccati_solver.hpp"
#include "solvers/riccati/finite_horizon/input_coupling.hpp"
#include "solvers/riccati/finite_horizon/riccati_ode.hpp"

namespace qsddre::riccati {

/// The two built-in presets: rk4 with steps <= options.backward.max_step_s, CVODE BDF
/// with options.backward.relative_tolerance / absolute_tolerance.
enum class BackwardIntegrator { Rk4, Cvode };

template <int N, int M>
class BackwardIntegrationSolver final : public FiniteHorizonRiccatiSolver<N, M> {
 public:
  using Base = FiniteHorizonRiccatiSolver<N, M>;
  using typename Base::Problem;
  using typename Base::Result;
  using MatN = Eigen::Matrix<double, N, N>;

  /// Integrates with the registered integrator `integrator` made with
  /// `integrator_options` (max_steps is options.backward.max_integration_steps); the
  /// comparison run uses 2 max_step_s and 10 x its tolerances. Reports
  /// itself as `name`. Throws UnknownNameError for an unknown integrator.
  BackwardIntegrationSolver(std::string name, const std::string& integrator, ode::IntegratorOptions integrator_options,
                            const RiccatiSolverOptions& options);
  /// backward-rk4 / backward-cvode.
  BackwardIntegrationSolver(BackwardIntegrator integrator, const RiccatiSolverOptions& options);
  [[nodiscard]] std::string_view name() const override;
  void reset() override { coupling_.forget(); }  // S is formed afresh: a cold solve reuses nothing

 protected:
  void do_solve(const Problem& problem, double horizon_s, Result& result) override;
  /// The perturbation check (Verification::Auto) when R is ill-conditioned
  /// (cond(R) > kIllConditionedR): the rounding of S = B R^-1 B^T is then
  /// the same in the answer and the comparison run, which cannot see it
  /// (cond(R) 1e6..1e10: errors 10-20 x the comparison's difference).
  typename Base::VerificationRequest verification_wanted(const Problem& problem, const Result& result) const override;
  [[nodiscard]] bool remembers_last_problem() const override { return false; }  // each solve starts from F
  /// 1e4: u cond(R) stays below 1e-12, far under max_error_estimate.
  static constexpr double kIllConditionedR = 1e4;

 private:
  void resize(Eigen::Index n);
  /// Integrates state from tau = 0 to horizon_s in `pieces` equal calls.
  ode::IntegrationResult run(ode::Integrator& integrator, double horizon_s, int pieces, Eigen::VectorXd& state);

  std::string name_;
  RiccatiSolverOptions options_;
  ode::IntegratorOptions integrator_options_;
  std::unique_ptr<ode::Integrator> answer_integrator_;
  std::unique_ptr<ode::Integrator> comparison_integrator_;
  int order_;  ///< the integrator's (0: adaptive)
  int answer_pieces_;
  RiccatiOde<N> ode_;
  InputCoupling<N, M> coupling_;
  MatN K_comparison_;
  Eigen::VectorXd answer_state_, comparison_state_;
};

extern template class BackwardIntegrationSolver<Eigen::Dynamic, Eigen::Dynamic>;
extern template class BackwardIntegrationSolver<6, 3>;

}  // namespace qsddre::riccati
