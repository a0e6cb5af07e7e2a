#pragma once
// The integrator plug point (docs/architecture.md, section 2). An Integrator advances
// x' = f(t, x) from t0 to t1, in either direction of time. The base class owns
// validation and the statistics; a concrete integrator implements do_integrate.
// Numerical outcomes are statuses; programmer errors throw.

#include <Eigen/Core>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "solvers/common/registry.hpp"

namespace qsddre::ode {

/// Right-hand side x' = f(t, x) of an ODE of fixed dimension.
class OdeSystem {
 public:
  virtual ~OdeSystem() = default;
  [[nodiscard]] virtual int dimension() const = 0;
  /// Writes f(t, x) into dxdt (already sized dimension()). Must not allocate.
  virtual void rhs(double t, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> dxdt) const = 0;
};

enum class IntegratorStatus {
  Success,
  InvalidInput,        ///< non-finite t0/t1/x, dimension mismatch
  NonFiniteState,      ///< the solution became NaN/Inf
  TooMuchWork,         ///< max steps reached before t1
  ErrorTestFailure,    ///< repeated error-test failures / step size too small
  ConvergenceFailure,  ///< nonlinear/linear solver failed to converge
  SolverFailure,       ///< any other failure of the underlying library
};

[[nodiscard]] std::string_view to_string(IntegratorStatus status);

/// Counters for one call (reset at the start of every integrate()).
struct IntegratorStats {
  long steps = 0;
  long rhs_evaluations = 0;
  long error_test_failures = 0;
  long jacobian_evaluations = 0;
  long nonlinear_iterations = 0;
};

struct IntegrationResult {
  IntegratorStatus status = IntegratorStatus::Success;
  std::string message;  ///< empty on success; names the quantity and value otherwise
  IntegratorStats stats;
  [[nodiscard]] bool ok() const { return status == IntegratorStatus::Success; }
};

enum class CvodeMethod { Bdf, Adams };

/// Options shared by every registered integrator; each uses what applies.
struct IntegratorOptions {
  double max_step_s = 1e-3;           ///< rk4: maximum sub-step; cvode: hmax (0 = none)
  double relative_tolerance = 1e-8;   ///< cvode rtol
  double absolute_tolerance = 1e-10;  ///< cvode atol
  CvodeMethod cvode_method = CvodeMethod::Bdf;
  long max_steps = 500000;  ///< cvode mxstep per call
};

class Integrator {
 public:
  virtual ~Integrator() = default;

  /// Advances x from t0 to t1 (t1 < t0 is allowed: backward in time).
  /// Validates once (finite t0, t1, x; x.size() == system.dimension()), then
  /// calls do_integrate. x holds the state at t1 on success and the last good
  /// state otherwise.
  IntegrationResult integrate(const OdeSystem& system, double t0, double t1, Eigen::Ref<Eigen::VectorXd> x);

  [[nodiscard]] virtual std::string_view name() const = 0;
  /// Order p of a fixed-step method (global error ~ h^p): users compare runs
  /// at h and 2h (step doubling, BackwardIntegrationSolver). 0: adaptive or
  /// unknown (compared by tolerance proportionality instead).
  [[nodiscard]] virtual int order() const { return 0; }
  /// Statistics of the last integrate() call.
  [[nodiscard]] const IntegratorStats& last_stats() const { return last_stats_; }

 protected:
  virtual IntegrationResult do_integrate(const OdeSystem& system, double t0, double t1,
                                         Eigen::Ref<Eigen::VectorXd> x) = 0;

 private:
  IntegratorStats last_stats_;
};

using IntegratorRegistry = Registry<Integrator, IntegratorOptions>;

/// The registry of integrators, with the built-ins ("cvode", "rk4") already added.
IntegratorRegistry& integrator_registry();

}  // namespace qsddre::ode
