#pragma once
// What a finite-horizon Riccati solver can be told (RiccatiSolverOptions):
// the options every solver reads, one group per solver family that has its
// own, and an outside solver's own keys. `--solver-option KEY=VALUE` and a
// scenario's "solver_options" set them by KEY (solver_options.hpp: the KEY of
// a grouped field is the field's name, e.g. max_step_s, not backward.max_step_s).
// In its own header so that a controller's options include no solver.

#include <functional>
#include <limits>
#include <map>
#include <string>

#include "solvers/riccati/care/care_solver.hpp"

namespace qsddre::riccati {

/// The perturbation check of solve() (see FiniteHorizonRiccatiSolver::solve):
/// Auto: when the solver asks for it (every answer of the state-transition
/// solvers; the closed forms' answers on problems their indicators flag as
/// hard); Always: every successful answer; Off: the solver's own estimate only
/// (it can then be far below the actual error on hard problems).
enum class Verification { Auto, Always, Off };

/// backward-rk4 and backward-cvode (backward_integration_solver.hpp).
struct BackwardIntegrationOptions {
  /// backward-rk4: maximum step in tau. 1e-4 s: at 1e-3 s RK4 is ~1e-7
  /// accurate on the orientation subsystem (rates ~17 /s) and says so.
  double max_step_s = 1e-4;
  /// Work limit per solve (integrator steps); past it the solver reports
  /// IntegratorFailure (too much work) instead of running on.
  long max_integration_steps = 10'000'000;
  /// backward-cvode rtol/atol. CVODE's global error is ~10-30x rtol; 1e-11
  /// keeps its own error estimate below max_error_estimate on the quadrotor.
  double relative_tolerance = 1e-11;
  double absolute_tolerance = 1e-13;
};

/// state-transition-stepped (state_transition_solver.hpp).
struct StateTransitionSteppedOptions {
  double subinterval_s = 0.0;  ///< 0 = chosen from the Hamiltonian's spectrum
  /// Work limit per solve (sub-intervals, each a 2n x 2n product and an
  /// n x n LU); a horizon that needs more is NotConverged (too much work)
  /// instead of running on.
  long max_subintervals = 10'000'000;
};

/// Options shared by every registered solver; each uses what applies to it.
struct RiccatiSolverOptions {
  CareMethod care_method = CareMethod::SignFunction;
  WarmStart warm_start = WarmStart::On;
  /// relative to ||H||_F; 100 eps = at working precision (see CareOptions)
  double imaginary_axis_tolerance = 100.0 * std::numeric_limits<double>::epsilon();
  /// Closed-form solvers: a first-order rounding-error estimate of K (relative,
  /// diagnostics.error_estimate) above this is InaccurateResult, not success.
  double max_error_estimate = 1e-8;
  Verification verification = Verification::Auto;
  /// Closed-form solvers (6 x 3): solve a problem whose states fall into
  /// uncoupled groups of at most 3 states group by group
  /// (decoupled_closed_form.hpp); Off solves every problem coupled.
  Decoupling decoupling = Decoupling::On;
  BackwardIntegrationOptions backward;    ///< backward-* solvers
  StateTransitionSteppedOptions stepped;  ///< state-transition-stepped
  /// Options a solver declared beyond the fields above (an outside solver's
  /// own), key -> value text as given (--solver-option KEY=VALUE, a
  /// scenario's solver_options); see solver_options.hpp.
  std::map<std::string, std::string, std::less<>> extra;
};

}  // namespace qsddre::riccati
