// RK4 against closed-form solutions and its own convergence order.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "solvers/ode/rk4_integrator.hpp"
#include "tests/solvers/ode/test_ode_systems.hpp"

namespace qsddre::ode {
namespace {

using testing::cubic_chain;
using testing::cubic_chain_solution;

constexpr double kEps = std::numeric_limits<double>::epsilon();

IntegratorOptions with_step(double max_step_s) {
  IntegratorOptions options;
  options.max_step_s = max_step_s;
  return options;
}

TEST(Rk4, IntegratesACubicExactly) {
  Rk4Integrator rk4(with_step(0.1));
  const auto system = cubic_chain();
  Eigen::VectorXd x = cubic_chain_solution(0.0);
  const auto result = rk4.integrate(system, 0.0, 2.0, x);
  ASSERT_TRUE(result.ok()) << result.message;
  EXPECT_EQ(result.stats.steps, 20);
  EXPECT_EQ(result.stats.rhs_evaluations, 80);
  // One RK4 step is exp(hA) exactly for this nilpotent A; only rounding
  // remains: a few ulps of the largest entry (|x| <= 12) per step, 20 steps.
  const Eigen::Vector4d exact = cubic_chain_solution(2.0);
  EXPECT_LE((x - exact).cwiseAbs().maxCoeff(), 20 * 4 * kEps * 12.0);
}

TEST(Rk4, SplitsIntoEqualStepsNoLongerThanTheMaximum) {
  Rk4Integrator rk4(with_step(0.3));
  EXPECT_EQ(rk4.step_count(0.0, 1.0), 4);  // ceil(1 / 0.3)
  EXPECT_EQ(rk4.step_count(1.0, 0.0), 4);  // backward: same count
  EXPECT_EQ(rk4.step_count(0.0, 0.3), 1);
  EXPECT_EQ(rk4.step_count(0.0, 1e-12), 1);
  // A 1 ms control interval computed as (k+1)/f - k/f may exceed 1/f by ulps.
  Rk4Integrator per_interval(with_step(1e-3));
  for (int k = 0; k < 1000; ++k) EXPECT_EQ(per_interval.step_count(k * 1e-3, (k + 1) * 1e-3), 1) << k;
}

double final_error(const OdeSystem& system, double max_step_s, double t1, const Eigen::VectorXd& x0,
                   const Eigen::VectorXd& exact) {
  Rk4Integrator rk4(with_step(max_step_s));
  Eigen::VectorXd x = x0;
  const auto result = rk4.integrate(system, 0.0, t1, x);
  EXPECT_TRUE(result.ok()) << result.message;
  return (x - exact).norm();
}

TEST(Rk4, ObservedOrderIsFourOnTheOscillator) {
  const auto system = testing::oscillator();
  const Eigen::VectorXd x0 = testing::oscillator_solution(0.0);
  const Eigen::VectorXd exact = testing::oscillator_solution(5.0);
  for (double h : {0.1, 0.05, 0.025}) {
    const double ratio = final_error(system, h, 5.0, x0, exact) / final_error(system, h / 2, 5.0, x0, exact);
    // Fourth order: 2^4 = 16 per halving; 14..18 allows the O(h^5) term.
    EXPECT_GT(ratio, 14.0) << "h = " << h;
    EXPECT_LT(ratio, 18.0) << "h = " << h;
  }
}

TEST(Rk4, ObservedOrderIsFourOnANonlinearNonAutonomousProblem) {
  const auto system = testing::rational_decay();
  const Eigen::VectorXd x0 = Eigen::VectorXd::Constant(1, 1.0);
  const Eigen::VectorXd exact = Eigen::VectorXd::Constant(1, 1.0 / (1.0 + 9.0));
  for (double h : {0.1, 0.05, 0.025}) {
    const double ratio = final_error(system, h, 3.0, x0, exact) / final_error(system, h / 2, 3.0, x0, exact);
    // Fourth order: 2^4 = 16 per halving; 14..18 allows the O(h^5) term.
    EXPECT_GT(ratio, 14.0) << "h = " << h;
    EXPECT_LT(ratio, 18.0) << "h = " << h;
  }
}

TEST(Rk4, IntegratesBackwardInTime) {
  Rk4Integrator rk4(with_step(1e-3));
  const auto system = testing::oscillator();
  Eigen::VectorXd x = testing::oscillator_solution(2.0);
  const auto result = rk4.integrate(system, 2.0, 0.0, x);
  ASSERT_TRUE(result.ok()) << result.message;
  EXPECT_EQ(result.stats.steps, 2000);
  // Global error C h^4 with h = 1e-3 over 2 s: ~1e-12; 1e-11 leaves margin
  // for rounding over 2000 steps.
  EXPECT_LE((x - testing::oscillator_solution(0.0)).norm(), 1e-11);
}

TEST(Rk4, ReportsANonFiniteStateAndKeepsTheLastGoodOne) {
  Rk4Integrator rk4(with_step(0.5));
  const auto system = testing::blow_up();
  Eigen::VectorXd x = Eigen::VectorXd::Constant(1, 1.0);
  const auto result = rk4.integrate(system, 0.0, 10.0, x);
  EXPECT_EQ(result.status, IntegratorStatus::NonFiniteState);
  EXPECT_NE(result.message.find("non-finite"), std::string::npos) << result.message;
  EXPECT_NE(result.message.find("t = "), std::string::npos) << result.message;
  EXPECT_TRUE(x.allFinite());
  EXPECT_GT(x(0), 1.0);
}

TEST(Rk4, ReportsTooMuchWorkWhenTheStepCountExceedsMaxSteps) {
  IntegratorOptions options = with_step(0.01);
  options.max_steps = 10;
  Rk4Integrator rk4(options);
  const auto system = testing::oscillator();
  Eigen::VectorXd x = testing::oscillator_solution(0.0);
  const Eigen::VectorXd before = x;
  const auto result = rk4.integrate(system, 0.0, 1.0, x);
  EXPECT_EQ(result.status, IntegratorStatus::TooMuchWork);
  EXPECT_NE(result.message.find("100 steps"), std::string::npos) << result.message;
  EXPECT_NE(result.message.find("max_steps = 10"), std::string::npos) << result.message;
  EXPECT_EQ(x, before);
}

TEST(Rk4, RejectsANonPositiveMaximumStep) {
  EXPECT_THROW(Rk4Integrator(with_step(0.0)), std::invalid_argument);
  EXPECT_THROW(Rk4Integrator(with_step(-1.0)), std::invalid_argument);
}

TEST(Rk4, ValidatesItsInput) {
  Rk4Integrator rk4;
  const auto system = testing::oscillator();
  Eigen::VectorXd wrong_size = Eigen::VectorXd::Zero(3);
  EXPECT_EQ(rk4.integrate(system, 0.0, 1.0, wrong_size).status, IntegratorStatus::InvalidInput);
  Eigen::VectorXd nan_state = Eigen::VectorXd::Constant(2, std::nan(""));
  EXPECT_EQ(rk4.integrate(system, 0.0, 1.0, nan_state).status, IntegratorStatus::InvalidInput);
}

}  // namespace
}  // namespace qsddre::ode
