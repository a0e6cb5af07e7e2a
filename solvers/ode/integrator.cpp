// Validation shared by every integrator, and the integrator registry.
#include "solvers/ode/integrator.hpp"

#include <cmath>
#include <string>

#include "solvers/ode/cvode_integrator.hpp"
#include "solvers/ode/rk4_integrator.hpp"

namespace qsddre::ode {

std::string_view to_string(IntegratorStatus status) {
  switch (status) {
    case IntegratorStatus::Success:
      return "success";
    case IntegratorStatus::InvalidInput:
      return "invalid-input";
    case IntegratorStatus::NonFiniteState:
      return "non-finite-state";
    case IntegratorStatus::TooMuchWork:
      return "too-much-work";
    case IntegratorStatus::ErrorTestFailure:
      return "error-test-failure";
    case IntegratorStatus::ConvergenceFailure:
      return "convergence-failure";
    case IntegratorStatus::SolverFailure:
      return "solver-failure";
  }
  return "unknown";
}

IntegrationResult Integrator::integrate(const OdeSystem& system, double t0, double t1, Eigen::Ref<Eigen::VectorXd> x) {
  IntegrationResult result;
  if (!std::isfinite(t0) || !std::isfinite(t1)) {
    result.status = IntegratorStatus::InvalidInput;
    result.message = "integration interval [" + std::to_string(t0) + ", " + std::to_string(t1) + "] is not finite";
  } else if (x.size() != system.dimension()) {
    result.status = IntegratorStatus::InvalidInput;
    result.message =
        "state has " + std::to_string(x.size()) + " entries, system dimension is " + std::to_string(system.dimension());
  } else if (!x.allFinite()) {
    result.status = IntegratorStatus::InvalidInput;
    result.message = "initial state has a non-finite entry";
  } else if (t0 != t1) {
    result = do_integrate(system, t0, t1, x);
  }
  last_stats_ = result.stats;
  return result;
}

namespace {
void add_builtins(IntegratorRegistry& registry) {
  registry.add("cvode", "SUNDIALS CVODE: BDF + dense Newton or Adams + fixed point; rtol/atol, hmax = max_step_s",
               [](const IntegratorOptions& o) { return std::make_unique<CvodeIntegrator>(o); });
  registry.add("rk4", "classical fourth-order Runge-Kutta, equal steps no longer than max_step_s",
               [](const IntegratorOptions& o) { return std::make_unique<Rk4Integrator>(o); });
}
}  // namespace

IntegratorRegistry& integrator_registry() {
  return registry_instance<IntegratorRegistry>("integrator", add_builtins);
}

}  // namespace qsddre::ode
