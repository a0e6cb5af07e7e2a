// breakdown_theory: the Hamiltonian rates against their analytic values, and
// the predicted horizons against the closed-form expressions of the header.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "experiments/study/breakdown_theory.hpp"
#include "experiments/study/problem_set.hpp"
#include "experiments/study/riccati_accuracy.hpp"

namespace qe = qsddre::experiments;

namespace {

const double kLogCap = 0.5 * std::log(std::numeric_limits<double>::max());
const double kUnitRoundoff = std::numeric_limits<double>::epsilon() / 2.0;

}  // namespace

TEST(BreakdownTheory, ScalarRateIsTheAnalyticHamiltonianEigenvalue) {
  // a = 0.5, b = 1, q = 2, r = 1: eigenvalues +-sqrt(a^2 + b^2 q / r) = +-1.5.
  const auto rates = qe::hamiltonian_rates(qe::scalar_problem().problem);
  EXPECT_NEAR(rates.fastest_per_s, 1.5, 1e-14);  // a 2x2 eigenvalue solve: a few ulps
  EXPECT_NEAR(rates.slowest_per_s, 1.5, 1e-14);
}

TEST(BreakdownTheory, DecoupledRatesAreTheAnalyticEigenvalues) {
  // A = diag(100, 0.01), B = Q = R = I: per mode +-sqrt(a_i^2 + 1).
  const auto rates = qe::hamiltonian_rates(qe::davison_maki_hard_problem().problem);
  EXPECT_NEAR(rates.fastest_per_s, std::sqrt(1e4 + 1.0), 1e-11);  // eigenvalues of a 4x4 with norm 1e2: ~1e3 ulps
  EXPECT_NEAR(rates.slowest_per_s, std::sqrt(1e-4 + 1.0), 1e-11);
}

TEST(BreakdownTheory, EqualRatesPredictOnlyTheOverflow) {
  const auto p = qe::scalar_problem().problem;
  const auto rates = qe::hamiltonian_rates(p);
  const auto options = qe::study_solver_options();
  for (const char* solver : {"lyapunov-positive", "state-transition"}) {
    const auto prediction = qe::predicted_breakdown(solver, p, rates, options);
    EXPECT_EQ(prediction.mechanism, "overflow") << solver;
    EXPECT_NEAR(prediction.horizon_s, kLogCap / 1.5, 1e-10) << solver;  // ln_cap / a_max, a_max to ~1e-15
  }
}

TEST(BreakdownTheory, SpreadRatesPredictTheRoundingBreakdown) {
  const auto p = qe::davison_maki_hard_problem().problem;
  const auto rates = qe::hamiltonian_rates(p);
  const auto options = qe::study_solver_options();
  const double fast = std::sqrt(1e4 + 1.0), slow = std::sqrt(1e-4 + 1.0), n = 2.0;
  const auto one_shot = qe::predicted_breakdown("state-transition", p, rates, options);
  EXPECT_EQ(one_shot.mechanism, "rounding");
  // tau* = ln(eps / (2 n u)) / (a_max - a_min); rates to ~1e-13 relative.
  EXPECT_NEAR(one_shot.horizon_s, std::log(1e-8 / (2 * n * kUnitRoundoff)) / (fast - slow), 1e-12);
  const auto positive = qe::predicted_breakdown("lyapunov-positive", p, rates, options);
  EXPECT_EQ(positive.mechanism, "rounding");
  EXPECT_NEAR(positive.horizon_s, std::log(1e-8 / (n * kUnitRoundoff)) / (fast - 3 * slow), 1e-12);
}

TEST(BreakdownTheory, SolversWithoutBreakdownOrPrediction) {
  const auto p = qe::scalar_problem().problem;
  const auto rates = qe::hamiltonian_rates(p);
  const auto options = qe::study_solver_options();
  EXPECT_TRUE(std::isinf(qe::predicted_breakdown("lyapunov-negative", p, rates, options).horizon_s));
  EXPECT_TRUE(std::isnan(qe::predicted_breakdown("steady-state", p, rates, options).horizon_s));
  EXPECT_TRUE(std::isnan(qe::predicted_breakdown("backward-cvode", p, rates, options).horizon_s));
  // Two halves of 2e5 steps of 1e-4 s each (study_solver_options) = 40 s of horizon.
  const auto rk4 = qe::predicted_breakdown("backward-rk4", p, rates, options);
  EXPECT_EQ(rk4.mechanism, "work-limit");
  EXPECT_DOUBLE_EQ(rk4.horizon_s, 40.0);
  // stiff: z = 2 * 1000 * 1e-4 = 0.2, z^4 / 120 = 1.3e-5 > 1e-8.
  const auto stiff = qe::stiff_problem().problem;
  EXPECT_EQ(qe::predicted_breakdown("backward-rk4", stiff, qe::hamiltonian_rates(stiff), options).mechanism,
            "rk4-truncation");
}
