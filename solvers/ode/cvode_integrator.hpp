#pragma once
// SUNDIALS 6.4 CVODE behind the Integrator interface (docs/architecture.md,
// section 2). BDF uses Newton iteration with a dense direct linear
// solver (SUNDenseMatrix + SUNLinSol_Dense, difference-quotient Jacobian);
// Adams uses fixed-point iteration (non-stiff problems). All SUNDIALS objects
// are owned RAII-style by a private workspace, created once per dimension and
// re-initialised with CVodeReInit for every interval. Every CVODE return flag
// is checked; failures become statuses whose message carries the flag name
// (CVodeGetReturnFlagName) and CVODE's own error text. The integration stops
// exactly on t1 (CV_NORMAL with CVodeSetStopTime(t1)); t1 < t0 is allowed.
// SUNDIALS headers stay out of this header.

#include <memory>

#include "solvers/ode/integrator.hpp"

namespace qsddre::ode {

class CvodeIntegrator final : public Integrator {
 public:
  /// Throws std::invalid_argument for non-positive tolerances or max_steps,
  /// or a negative max_step_s.
  explicit CvodeIntegrator(const IntegratorOptions& options = {});
  ~CvodeIntegrator() override;
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  [[nodiscard]] std::string_view name() const override { return "cvode"; }

  /// How many times the CVODE memory was (re)created: once per new dimension.
  [[nodiscard]] long memory_creations() const;

 protected:
  IntegrationResult do_integrate(const OdeSystem& system, double t0, double t1, Eigen::Ref<Eigen::VectorXd> x) override;

 private:
  struct Workspace;
  IntegratorOptions options_;
  std::unique_ptr<Workspace> workspace_;
};

}  // namespace qsddre::ode
