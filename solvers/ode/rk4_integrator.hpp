#pragma once
// Classical fourth-order Runge-Kutta with a fixed step and a maximum sub-step
// (docs/architecture.md, section 2). The interval [t0, t1] (either
// direction of time) is split into ceil(|t1 - t0| / max_step_s) equal steps
// (an interval longer than max_step_s by only rounding, 1e-12 relative, is one).
// The stages are members, resized once per dimension, so a step never
// allocates.

#include <Eigen/Core>

#include "solvers/ode/integrator.hpp"

namespace qsddre::ode {

class Rk4Integrator final : public Integrator {
 public:
  /// Throws std::invalid_argument when options.max_step_s <= 0 or
  /// options.max_steps <= 0 (a fixed-step method needs a step).
  explicit Rk4Integrator(const IntegratorOptions& options = {});

  [[nodiscard]] std::string_view name() const override { return "rk4"; }
  [[nodiscard]] int order() const override { return 4; }

  /// Number of equal steps the interval [t0, t1] is split into.
  [[nodiscard]] long step_count(double t0, double t1) const;

 protected:
  IntegrationResult do_integrate(const OdeSystem& system, double t0, double t1, Eigen::Ref<Eigen::VectorXd> x) override;

 private:
  void resize(Eigen::Index dimension);

  double max_step_s_;
  long max_steps_;
  Eigen::VectorXd k1_, k2_, k3_, k4_, stage_state_, last_good_;
};

}  // namespace qsddre::ode
