// The refusals the closed-loop matrix records for backward-rk4 (39 per 10 s
// flight at 100 Hz, orientation subsystem, horizons 0.01 .. 0.39 s): the
// matrix flies it at max_step_s = 1 ms, too long for the orientation DRE's
// fast transient after tf (K's rate block starts at F = 0 and grows on a
// time scale of a few ms: S = B R^-1 B^T ~ 4e4). The refusals are correct:
// the true error (against the long double reference) exceeds
// max_error_estimate, and the step-doubling estimate tracks it. At the
// default 0.1 ms, or past tau ~ 0.4 s (the transient has decayed), K passes.
#include <gtest/gtest.h>

#include "solvers/riccati/finite_horizon/backward_integration_solver.hpp"
#include "solvers/riccati/finite_horizon/reference_solution.hpp"
#include "tests/support/quadrotor_problems.hpp"

namespace qsddre::riccati {
namespace {

constexpr int Dyn = Eigen::Dynamic;

double relative_error(const Eigen::MatrixXd& K, const Eigen::MatrixXd& reference) {
  return (K - reference).norm() / reference.norm();
}

BackwardIntegrationSolver<Dyn, Dyn> rk4_with_step(double max_step_s) {
  RiccatiSolverOptions options;
  options.backward.max_step_s = max_step_s;
  return BackwardIntegrationSolver<Dyn, Dyn>(BackwardIntegrator::Rk4, options);
}

TEST(NearTfRefusals, BackwardRk4AtOneMillisecondRefusesTheOrientationTransientRightly) {
  const auto p = testing::to_dynamic(testing::orientation_hover());
  auto rk4 = rk4_with_step(1e-3);
  const double bound = RiccatiSolverOptions{}.max_error_estimate;
  for (double tau : {0.01, 0.05, 0.1, 0.2}) {
    SCOPED_TRACE("tau " + std::to_string(tau));
    const auto reference = reference_riccati_solution(p, tau);
    ASSERT_TRUE(reference.ok) << reference.message;
    const auto r = rk4.solve(p, tau);
    EXPECT_EQ(r.status, RiccatiStatus::InaccurateResult) << r.message;
    EXPECT_NE(r.message.find("decrease max_step_s"), std::string::npos) << r.message;
    const double error = relative_error(r.K, reference.K);
    EXPECT_GT(error, bound);  // the refusal is right: K is not 1e-8 accurate
    // Richardson with step ratio 2 is exact as h -> 0; at 1 ms the h^5 term
    // still moves it (observed est/error 0.94 .. 1.5): within a factor 2.
    EXPECT_GT(r.diagnostics.error_estimate, 0.5 * error);
    EXPECT_LT(r.diagnostics.error_estimate, 2.0 * error);
  }
  // Past the transient (tau = 1 s) the same step is accurate and accepted.
  const auto r = rk4.solve(p, 1.0);
  EXPECT_TRUE(r.ok()) << r.message;
  EXPECT_LE(relative_error(r.K, reference_riccati_solution(p, 1.0).K), bound);
}

TEST(NearTfRefusals, BackwardRk4AtTheDefaultStepAcceptsTheSameHorizons) {
  const auto p = testing::to_dynamic(testing::orientation_hover());
  auto rk4 = rk4_with_step(RiccatiSolverOptions{}.backward.max_step_s);  // 1e-4 s
  for (double tau : {0.01, 0.05, 0.1, 0.2}) {
    const auto r = rk4.solve(p, tau);
    ASSERT_TRUE(r.ok()) << "tau " << tau << ": " << r.message;
    // 10^4 x smaller truncation error than at 1 ms (observed <= 9e-10).
    EXPECT_LE(relative_error(r.K, reference_riccati_solution(p, tau).K), RiccatiSolverOptions{}.max_error_estimate)
        << "tau " << tau;
  }
}

}  // namespace
}  // namespace qsddre::riccati
