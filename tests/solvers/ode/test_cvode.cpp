// CVODE against closed-form solutions: its error follows its tolerance.
#include <gtest/gtest.h>

#include <cmath>

#include "solvers/ode/cvode_integrator.hpp"
#include "tests/solvers/ode/test_ode_systems.hpp"

namespace qsddre::ode {
namespace {

IntegratorOptions cvode_options(CvodeMethod method, double rtol) {
  IntegratorOptions options;
  options.cvode_method = method;
  options.relative_tolerance = rtol;
  options.absolute_tolerance = 1e-3 * rtol;
  options.max_step_s = 0.0;
  return options;
}

// |error| in units of CVODE's weighted tolerance rtol |y| + atol.
double weighted_error(double value, double exact, const IntegratorOptions& o) {
  return std::abs(value - exact) / (o.relative_tolerance * std::abs(exact) + o.absolute_tolerance);
}

class CvodeMethods : public ::testing::TestWithParam<CvodeMethod> {};

TEST_P(CvodeMethods, MeetsItsToleranceOnTheStiffArctanProblem) {
  const auto system = testing::stiff_arctan(GetParam() == CvodeMethod::Bdf ? -100.0 : -1.0);
  double previous_error = 1.0;
  for (double rtol : {1e-4, 1e-6, 1e-8, 1e-10}) {
    const auto options = cvode_options(GetParam(), rtol);
    CvodeIntegrator cvode(options);
    Eigen::VectorXd y = Eigen::VectorXd::Zero(1);
    const auto result = cvode.integrate(system, 0.0, 10.0, y);
    ASSERT_TRUE(result.ok()) << result.message;
    const double error = std::abs(y(0) - std::atan(10.0));
    // CVODE controls the local error; the global error is a small multiple
    // of the weighted tolerance on this contractive problem (10 allows for
    // accumulation over ~100 steps without hiding a tolerance ignored).
    EXPECT_LE(weighted_error(y(0), std::atan(10.0), options), 10.0) << "rtol = " << rtol;
    // And it shrinks as rtol shrinks (by at least 10x per 100x in rtol).
    EXPECT_LT(error, 0.1 * previous_error) << "rtol = " << rtol;
    previous_error = error;
    EXPECT_GT(result.stats.steps, 0);
    EXPECT_GT(result.stats.rhs_evaluations, result.stats.steps);
    EXPECT_GT(result.stats.nonlinear_iterations, 0);
    if (GetParam() == CvodeMethod::Bdf) {
      EXPECT_GT(result.stats.jacobian_evaluations, 0);
    } else {
      EXPECT_EQ(result.stats.jacobian_evaluations, 0);
    }
    EXPECT_EQ(cvode.last_stats().steps, result.stats.steps);
  }
}

TEST_P(CvodeMethods, IntegratesTheOscillatorBackwardInTime) {
  const auto options = cvode_options(GetParam(), 1e-10);
  CvodeIntegrator cvode(options);
  const auto system = testing::oscillator();
  Eigen::VectorXd x = testing::oscillator_solution(3.0);
  const auto result = cvode.integrate(system, 3.0, 0.0, x);
  ASSERT_TRUE(result.ok()) << result.message;
  const Eigen::Vector2d exact = testing::oscillator_solution(0.0);
  // The oscillator does not damp errors: the global error is at most the sum
  // of the local ones, one weighted tolerance (amplitude 2) per step.
  EXPECT_LE((x - exact).cwiseAbs().maxCoeff(),
            result.stats.steps * (2 * options.relative_tolerance + options.absolute_tolerance));
}

TEST_P(CvodeMethods, ReusesItsMemoryAcrossCallsAndLandsOnT1) {
  const auto options = cvode_options(GetParam(), 1e-10);
  CvodeIntegrator cvode(options);
  const auto system = testing::oscillator();
  Eigen::VectorXd x = testing::oscillator_solution(0.0);
  // Ten consecutive control intervals of 0.1 s: each call re-initialises.
  long steps = 0;
  for (int i = 0; i < 10; ++i) {
    const auto result = cvode.integrate(system, 0.1 * i, 0.1 * (i + 1), x);
    ASSERT_TRUE(result.ok()) << result.message;
    steps += result.stats.steps;
  }
  EXPECT_EQ(cvode.memory_creations(), 1);
  // Landing exactly on each t1 (tstop) keeps the phase: bound as above, one
  // weighted tolerance per step over all intervals.
  EXPECT_LE((x - testing::oscillator_solution(1.0)).cwiseAbs().maxCoeff(),
            steps * (2 * options.relative_tolerance + options.absolute_tolerance));
  Eigen::VectorXd y = Eigen::VectorXd::Zero(1);
  ASSERT_TRUE(cvode.integrate(testing::stiff_arctan(-1.0), 0.0, 1.0, y).ok());
  EXPECT_EQ(cvode.memory_creations(), 2);  // new dimension, new memory
}

INSTANTIATE_TEST_SUITE_P(BdfAndAdams, CvodeMethods, ::testing::Values(CvodeMethod::Bdf, CvodeMethod::Adams),
                         [](const auto& info) { return info.param == CvodeMethod::Bdf ? "Bdf" : "Adams"; });

TEST(Cvode, ReportsANonFiniteRightHandSide) {
  CvodeIntegrator cvode(cvode_options(CvodeMethod::Bdf, 1e-8));
  // The right-hand side is NaN past t = 0.5 (a model leaving its domain).
  const testing::LambdaSystem system(1,
                                     [](double t, const auto&, auto dxdt) { dxdt(0) = t < 0.5 ? 1.0 : std::nan(""); });
  Eigen::VectorXd x = Eigen::VectorXd::Zero(1);
  const auto result = cvode.integrate(system, 0.0, 1.0, x);
  EXPECT_EQ(result.status, IntegratorStatus::NonFiniteState);
  EXPECT_NE(result.message.find("CV_"), std::string::npos) << result.message;
  EXPECT_NE(result.message.find("non-finite"), std::string::npos) << result.message;
  EXPECT_NE(result.message.find("CV_RHSFUNC_FAIL"), std::string::npos) << result.message;
  EXPECT_TRUE(x.allFinite());
}

TEST(Cvode, ReportsABlowUpAsAFailureNotASuccess) {
  CvodeIntegrator cvode(cvode_options(CvodeMethod::Bdf, 1e-8));
  Eigen::VectorXd x = Eigen::VectorXd::Constant(1, 1.0);
  const auto result = cvode.integrate(testing::blow_up(), 0.0, 2.0, x);  // y = 1/(1-t)
  // Near t = 1 the state overflows and f with it: reported, not returned.
  EXPECT_EQ(result.status, IntegratorStatus::NonFiniteState) << result.message;
  EXPECT_NE(result.message.find("CV_"), std::string::npos) << result.message;
  EXPECT_TRUE(x.allFinite());
}

TEST(Cvode, ReportsTooMuchWorkWithTheFlagName) {
  auto options = cvode_options(CvodeMethod::Bdf, 1e-8);
  options.max_steps = 5;
  CvodeIntegrator cvode(options);
  Eigen::VectorXd y = Eigen::VectorXd::Zero(1);
  const auto result = cvode.integrate(testing::stiff_arctan(), 0.0, 10.0, y);
  EXPECT_EQ(result.status, IntegratorStatus::TooMuchWork);
  EXPECT_NE(result.message.find("CV_TOO_MUCH_WORK"), std::string::npos) << result.message;
  EXPECT_EQ(result.stats.steps, 5);
  EXPECT_TRUE(y.allFinite());
}

TEST(Cvode, HonoursTheMaximumStep) {
  auto options = cvode_options(CvodeMethod::Bdf, 1e-6);
  options.max_step_s = 0.01;
  CvodeIntegrator cvode(options);
  Eigen::VectorXd y = Eigen::VectorXd::Zero(1);
  const auto result = cvode.integrate(testing::stiff_arctan(), 0.0, 1.0, y);
  ASSERT_TRUE(result.ok()) << result.message;
  EXPECT_GE(result.stats.steps, 100);  // 1 s with h <= 0.01 s
}

TEST(Cvode, RejectsNonPositiveTolerances) {
  auto options = cvode_options(CvodeMethod::Bdf, 1e-6);
  options.relative_tolerance = 0.0;
  EXPECT_THROW(CvodeIntegrator{options}, std::invalid_argument);
}

}  // namespace
}  // namespace qsddre::ode
