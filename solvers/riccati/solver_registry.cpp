// The Riccati solver registry and the dynamic-size adapter. A new built-in
// solver is one class plus one registration line in add_builtins() below.
#include "solvers/riccati/solver_registry.hpp"

#include <algorithm>

#include "solvers/riccati/finite_horizon/backward_integration_solver.hpp"
#include "solvers/riccati/finite_horizon/closed_form_riccati_solver.hpp"
#include "solvers/riccati/finite_horizon/finite_horizon_riccati_solver.hpp"
#include "solvers/riccati/finite_horizon/state_transition_solver.hpp"
#include "solvers/riccati/finite_horizon/steady_state_riccati_solver.hpp"

namespace qsddre::riccati {
namespace {

void add_builtins(RiccatiSolverRegistry& registry) {
  using Options = RiccatiSolverOptions;
  registry.add_template<ClosedFormRiccatiSolver>(
      "lyapunov-negative", "Section 5 closed form (Eqs. 16-22) with the negative root K_ss^- = -K_n^+",
      []<class S>(const Options& o) { return std::make_unique<S>(RootSign::AntiStabilizing, o); });
  registry.add_template<ClosedFormRiccatiSolver>(
      "lyapunov-positive", "Section 5 closed form (Eqs. 16-22) with the stabilising root K_ss^+",
      []<class S>(const Options& o) { return std::make_unique<S>(RootSign::Stabilizing, o); });
  registry.add_template<SteadyStateRiccatiSolver>("steady-state",
                                                  "infinite-horizon SDRE baseline, K = K_ss^+ for every horizon",
                                                  []<class S>(const Options& o) { return std::make_unique<S>(o); });
  registry.add_template<BackwardIntegrationSolver>(
      "backward-rk4", "DRE integrated in tau = tf - t by rk4 (steps <= max_step_s), step-doubling error estimate",
      []<class S>(const Options& o) { return std::make_unique<S>(BackwardIntegrator::Rk4, o); });
  registry.add_template<BackwardIntegrationSolver>(
      "backward-cvode",
      "DRE integrated in tau = tf - t by CVODE BDF (rtol/atol), tolerance-proportionality error estimate",
      []<class S>(const Options& o) { return std::make_unique<S>(BackwardIntegrator::Cvode, o); });
  registry.add_template<StateTransitionSolver>(
      "state-transition", "Davison-Maki: one exponential of the Hamiltonian over the whole horizon",
      []<class S>(const Options& o) { return std::make_unique<S>(DavisonMaki::OneShot, o); });
  registry.add_template<StateTransitionSolver>(
      "state-transition-stepped", "modified Davison-Maki: re-initialised every sub-interval (<= 1 / spectral abscissa)",
      []<class S>(const Options& o) { return std::make_unique<S>(DavisonMaki::Stepped, o); });
  // The options each honours (--solver-option KEY=VALUE; solver_options.hpp).
  // Every finite-horizon solver honours max_error_estimate and verification
  // (auto | always | off: the perturbation check of FiniteHorizonRiccatiSolver::solve).
  const std::vector<std::string> checked = {"max_error_estimate", "verification"};
  const std::vector<std::string> care = {"care_method", "warm_start", "imaginary_axis_tolerance"};
  auto with = [](std::vector<std::string> keys, const std::vector<std::string>& more) {
    keys.insert(keys.end(), more.begin(), more.end());
    return keys;
  };
  // decoupling (on | off): the closed forms' group-by-group solve of problems
  // with uncoupled states (decoupled_closed_form.hpp)
  registry.declare_options("lyapunov-negative", with(with(care, checked), {"decoupling"}));
  registry.declare_options("lyapunov-positive", with(with(care, checked), {"decoupling"}));
  registry.declare_options("steady-state", care);
  registry.declare_options("backward-rk4", with({"max_step_s", "max_integration_steps"}, checked));
  registry.declare_options("backward-cvode",
                           with({"relative_tolerance", "absolute_tolerance", "max_integration_steps"}, checked));
  registry.declare_options("state-transition", checked);
  registry.declare_options("state-transition-stepped", with({"subinterval_s", "max_subintervals"}, checked));
}

}  // namespace

template <int N, int M>
DynamicSizeAdapter<N, M>::DynamicSizeAdapter(std::unique_ptr<DynamicRiccatiSolver> inner) : inner_(std::move(inner)) {
  problem_.A.setZero(N, N);
  problem_.B.setZero(N, M);
  problem_.Q.setZero(N, N);
  problem_.R.setZero(M, M);
  problem_.F.setZero(N, N);
}

template <int N, int M>
void DynamicSizeAdapter<N, M>::do_solve(const Problem& problem, double horizon_s, Result& result) {
  problem_.A = problem.A;  // same sizes: no allocation
  problem_.B = problem.B;
  problem_.Q = problem.Q;
  problem_.R = problem.R;
  problem_.F = problem.F;
  auto inner = inner_->solve(problem_, horizon_s);
  result.status = inner.status;
  result.diagnostics = inner.diagnostics;
  result.message = std::move(inner.message);
  if (inner.K.rows() == N && inner.K.cols() == N) {
    result.K = inner.K;
  } else if (result.ok()) {
    result.status = RiccatiStatus::DimensionMismatch;
    result.message = std::string(inner_->name()) + " returned a " + std::to_string(inner.K.rows()) + "x" +
                     std::to_string(inner.K.cols()) + " K for a " + std::to_string(N) + "x" + std::to_string(N) +
                     " problem";
  }
}

template class DynamicSizeAdapter<6, 3>;

void RiccatiSolverRegistry::add(std::string name, std::string description,
                                Factory<DynamicRiccatiSolver> dynamic_factory) {
  Factory<SubsystemRiccatiSolver> adapted = [dynamic_factory](const RiccatiSolverOptions& o) {
    return std::make_unique<DynamicSizeAdapter<6, 3>>(dynamic_factory(o));
  };
  add(std::move(name), std::move(description), std::move(dynamic_factory), std::move(adapted));
}

void RiccatiSolverRegistry::add(std::string name, std::string description,
                                Factory<DynamicRiccatiSolver> dynamic_factory,
                                Factory<SubsystemRiccatiSolver> subsystem_factory) {
  dynamic_.add(name, description, std::move(dynamic_factory));  // throws on an empty or taken name
  subsystem_.add(std::move(name), std::move(description), std::move(subsystem_factory));
}

void RiccatiSolverRegistry::declare_options(std::string_view name, std::vector<std::string> keys) {
  if (!contains(name)) throw UnknownNameError(unknown_name_message(name));
  std::sort(keys.begin(), keys.end());
  option_keys_[std::string(name)] = std::move(keys);
}

std::vector<std::string> RiccatiSolverRegistry::option_keys(std::string_view name) const {
  if (!contains(name)) throw UnknownNameError(unknown_name_message(name));
  const auto it = option_keys_.find(name);
  return it == option_keys_.end() ? std::vector<std::string>{} : it->second;
}

RiccatiSolverRegistry& riccati_solver_registry() {
  return registry_instance<RiccatiSolverRegistry>("riccati solver", add_builtins);
}

}  // namespace qsddre::riccati
