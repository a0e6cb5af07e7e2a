#pragma once
// What first-order rounding theory predicts for the horizon at which each
// finite-horizon solver stops being accurate (shown next to the measured
// breakdown horizon in papers/solver-study/), computed from the
// problem's Hamiltonian eigenvalues so that the study re-derives it.
//
// The Hamiltonian H = [[A, -S], [-Q, -A^T]], S = B R^-1 B^T, has eigenvalues
// +-lambda_i; Re lambda_i > 0 are the decay rates of the closed loop
// A - S K_ss^+ of the stabilising root. Let a_max, a_min be the largest and
// smallest of them, u the unit roundoff, eps = 1e-8 the study's threshold
// and ln_cap = ln(sqrt(DBL_MAX)) = 354.9, the largest ||exp|| the solvers
// accept (matrix_exponential.hpp, state_transition_solver.hpp).
//
// lyapunov-positive (Eq. 21 with K_ss^+): M = exp(-Acl tau) grows like
//   e^{a_max tau}; P ~ M D M^T, so ||P^-1|| ~ e^{-2 a_min tau} and
//   ||P^-1 M|| ~ e^{-a_min tau}. The dominant term of the solver's rounding
//   model n u ||P^-1|| ||M|| ||P^-1 M|| ||D|| then grows like
//   e^{(a_max - 3 a_min) tau}: rounding breakdown at
//     tau_r = ln(eps / (n u)) / (a_max - 3 a_min)   (only if a_max > 3 a_min),
//   overflow of M at tau_o = ln_cap / a_max; predicted = min(tau_r, tau_o).
// state-transition (one-shot Davison–Maki): ||exp(-H tau)|| ~ e^{a_max tau}
//   while the smallest singular value of X = Phi11 + Phi12 F grows like
//   e^{a_min tau}; Y X^-1 carries a relative error 2n u e^{(a_max - a_min) tau}:
//     tau_r = ln(eps / (2 n u)) / (a_max - a_min)   (only if a_max > a_min),
//   tau_o = ln_cap / a_max as above. (The conditioning of exp(H tau) itself,
//   e^{2 a_max tau}, is not what limits K = Y X^-1: only the spread of rates
//   mixes modes.)
// lyapunov-negative: decaying exponentials, no breakdown (+inf).
// state-transition-stepped: bounded per sub-interval (dt = 1 / a_max), so
//   no rounding breakdown; it refuses more than options.stepped.max_subintervals
//   sub-intervals (state_transition_solver.hpp): tau = max_subintervals dt.
// backward-rk4: fixed step h = max_step_s, z = 2 a_max h (the DRE linearised
//   at K_ss^+ has eigenvalues lambda_i(Acl) + lambda_j(Acl)): unstable from
//   the start when z exceeds RK4's real stability limit 2.785, inaccurate
//   from the start when its truncation error ~ z^4 / 120 exceeds eps;
//   otherwise it stops at its work limit, tau = 2 max_integration_steps h
//   (the answer is integrated in two halves, each limited).
// backward-cvode (adaptive: work not predicted) and steady-state (not a
//   finite-horizon solver): no prediction (NaN).
//
// The constants of the rounding models are taken as 1: the prediction is
// the asymptotic growth law, to be judged against the measured horizon.

#include <string>

#include "solvers/riccati/finite_horizon/finite_horizon_riccati_solver.hpp"

namespace qsddre::experiments {

/// Decay rates of the stabilising closed loop, from the Hamiltonian's eigenvalues.
struct HamiltonianRates {
  double fastest_per_s = 0.0;  ///< a_max
  double slowest_per_s = 0.0;  ///< a_min (0 when a mode sits on the imaginary axis)
};
[[nodiscard]] HamiltonianRates hamiltonian_rates(const riccati::DynamicProblem& problem);

struct BreakdownPrediction {
  /// Horizon past which the theory expects the solver to be inaccurate or to
  /// fail; +inf: no breakdown expected; NaN: no prediction for this solver.
  double horizon_s = 0.0;
  /// rounding | overflow | subinterval-limit | rk4-stability | rk4-truncation | work-limit | none | n/a
  std::string mechanism;
};

[[nodiscard]] BreakdownPrediction predicted_breakdown(const std::string& solver, const riccati::DynamicProblem& problem,
                                                      const HamiltonianRates& rates,
                                                      const riccati::RiccatiSolverOptions& options);

}  // namespace qsddre::experiments
