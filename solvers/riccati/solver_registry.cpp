// The Riccati solver registries. A new built-in solver is one class plus one
// registration line in add_builtins() below.
#include "solvers/riccati/finite_horizon/backward_integration_solver.hpp"
#include "solvers/riccati/finite_horizon/closed_form_riccati_solver.hpp"
#include "solvers/riccati/finite_horizon/finite_horizon_riccati_solver.hpp"
#include "solvers/riccati/finite_horizon/state_transition_solver.hpp"
#include "solvers/riccati/finite_horizon/steady_state_riccati_solver.hpp"

namespace qsddre::riccati {
namespace {

template <int N, int M>
void add_builtins(RiccatiSolverRegistry<N, M>& registry) {
  using Options = RiccatiSolverOptions;
  registry.add(
      "lyapunov-negative", "Section 5 closed form (Eqs. 16-22) with the negative root K_ss^- = -K_n^+",
      [](const Options& o) { return std::make_unique<ClosedFormRiccatiSolver<N, M>>(RootSign::AntiStabilizing, o); });
  registry.add(
      "lyapunov-positive", "Section 5 closed form (Eqs. 16-22) with the stabilising root K_ss^+",
      [](const Options& o) { return std::make_unique<ClosedFormRiccatiSolver<N, M>>(RootSign::Stabilizing, o); });
  registry.add("steady-state", "infinite-horizon SDRE baseline, K = K_ss^+ for every horizon",
               [](const Options& o) { return std::make_unique<SteadyStateRiccatiSolver<N, M>>(o); });
  registry.add("backward-rk4",
               "DRE integrated in tau = tf - t by rk4 (steps <= max_step_s), step-doubling error estimate",
               [](const RiccatiSolverOptions& o) {
                 return std::make_unique<BackwardIntegrationSolver<N, M>>(BackwardIntegrator::Rk4, o);
               });
  registry.add("backward-cvode",
               "DRE integrated in tau = tf - t by CVODE BDF (rtol/atol), tolerance-proportionality error estimate",
               [](const RiccatiSolverOptions& o) {
                 return std::make_unique<BackwardIntegrationSolver<N, M>>(BackwardIntegrator::Cvode, o);
               });
  registry.add("state-transition", "Davison-Maki: one exponential of the Hamiltonian over the whole horizon",
               [](const RiccatiSolverOptions& o) {
                 return std::make_unique<StateTransitionSolver<N, M>>(DavisonMaki::OneShot, o);
               });
  registry.add("state-transition-stepped",
               "modified Davison-Maki: re-initialised every sub-interval (<= 1 / spectral abscissa)",
               [](const RiccatiSolverOptions& o) {
                 return std::make_unique<StateTransitionSolver<N, M>>(DavisonMaki::Stepped, o);
               });
}

}  // namespace

template <int N, int M>
RiccatiSolverRegistry<N, M>& riccati_solver_registry() {
  static RiccatiSolverRegistry<N, M> registry = [] {
    RiccatiSolverRegistry<N, M> r("riccati solver");
    add_builtins(r);
    return r;
  }();
  return registry;
}

template RiccatiSolverRegistry<Eigen::Dynamic, Eigen::Dynamic>& riccati_solver_registry();
template RiccatiSolverRegistry<6, 3>& riccati_solver_registry();

}  // namespace qsddre::riccati
