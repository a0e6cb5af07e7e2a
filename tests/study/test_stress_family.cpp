// The stress family (experiments/study/stress_family.hpp) against the
// multiprecision oracle: per registered solver, no success with a relative
// error above 1e-6, and actual error <= 10 x estimate on >= 99 % of the
// successes and <= 100 x on all of them. A CI-sized subset: problems per
// class from QSDDRE_STRESS_PROBLEMS_PER_CLASS (default 2; 1 under the sanitizers,
// which run the same binaries several times slower); riccati_accuracy
// --stress runs the full family.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>

#include "experiments/study/stress_study.hpp"
#include "solvers/riccati/multiprecision/riccati_oracle.hpp"
#include "solvers/riccati/solver_registry.hpp"

namespace qsddre::experiments {
namespace {

int problems_per_class() {
  if (const char* v = std::getenv("QSDDRE_STRESS_PROBLEMS_PER_CLASS")) return std::max(1, std::atoi(v));
#ifdef QSDDRE_SANITIZED_BUILD
  return 1;
#else
  return 2;
#endif
}

std::vector<Eigen::MatrixXd> oracle_reference(const riccati::DynamicProblem& p, const std::vector<double>& horizons) {
  std::vector<Eigen::MatrixXd> out;
  for (const auto& s : riccati::multiprecision::oracle_riccati_solutions(p, horizons))
    out.push_back(s.ok ? s.K : Eigen::MatrixXd());
  return out;
}

class StressFamily : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    StressFamilyOptions options;
    options.problems_per_class = problems_per_class();
    const std::vector<StressProblem> family = stress_family(options);
    auto& registry = riccati::riccati_solver_registry();
    std::vector<std::string> solvers;
    for (const auto& name : registry.names())
      if (name != "steady-state" && name.find("fault") == std::string::npos) solvers.push_back(name);
    points_ = new std::vector<StressPoint>(run_stress_study(family, solvers, stress_horizons_s(), oracle_reference));
    std::printf("%s\n", stress_summary_table(*points_, false).markdown().c_str());
  }
  static void TearDownTestSuite() { delete points_; }
  static std::vector<StressPoint>* points_;
};
std::vector<StressPoint>* StressFamily::points_ = nullptr;

// One test, not three: ctest runs every test in its own process, and each
// would recompute the whole study in SetUpTestSuite (~30 s each under load).
void expect_every_point_has_a_reference(const std::vector<StressPoint>& points) {
  for (const StressPoint& p : points) EXPECT_NE(p.verdict, "no-reference") << p.problem << " tau " << p.horizon_s;
}

void expect_no_solver_lies(const std::vector<StressPoint>& points) {
  for (const StressPoint& p : points)
    EXPECT_NE(p.verdict, "lie") << p.solver << " on " << p.problem << " at tau = " << p.horizon_s << ": error "
                                << p.relative_error << ", estimate " << p.error_estimate;
}

void expect_estimates_bound_the_error(const std::vector<StressPoint>& points) {
  std::map<std::string, std::pair<int, int>> within_ten;  // solver -> (successes, within 10x)
  for (const StressPoint& p : points) {
    const double ratio = p.ratio();
    if (std::isnan(ratio)) continue;
    // The bound: never more than 100 x the estimate.
    EXPECT_LE(ratio, 100.0) << p.solver << " on " << p.problem << " at tau = " << p.horizon_s << ": error "
                            << p.relative_error << ", estimate " << p.error_estimate;
    auto& [successes, within] = within_ten[p.solver];
    ++successes;
    within += ratio <= 10.0;
    if (ratio > 10.0)
      std::printf("above 10 x its estimate: %s on %s at tau = %g s: error %.3g, estimate %.3g\n", p.solver.c_str(),
                  p.problem.c_str(), p.horizon_s, p.relative_error, p.error_estimate);
  }
  for (const auto& [solver, counts] : within_ten)
    // ... and within 10 x on at least 99 % of the successes.
    EXPECT_GE(counts.second, 0.99 * counts.first) << solver;
}

TEST_F(StressFamily, EveryPointHasAReferenceNoLiesAndEstimatesBoundTheError) {
  expect_every_point_has_a_reference(*points_);
  expect_no_solver_lies(*points_);
  expect_estimates_bound_the_error(*points_);
}

// Found by the full family (4 problems per class and more; the CI subset
// above has 2): lyapunov-positive on fast unstable open loops, where
// ||exp(-Acl tau)|| reaches 1e20 .. 1e83 and Eq. (21) loses the slow modes
// in the rounding of P. fast_unstable_3_n8 at 0.1 s returned success with
// error 4.2e-6 and estimate 4.4e-12; fast_unstable_4_n12 at 1 s error 3e-9,
// estimate 4e-11. The cross-check against the decaying form must make each
// estimate bound its error (within 10 x, the family's bound) or the answer a failure.
TEST(StressFamilyRegression, PositiveRootOnFastUnstableLoopsVouchesOrFails) {
  StressFamilyOptions options;
  options.problems_per_class = 5;
  options.named_problems = false;
  int checked = 0;
  for (const StressProblem& s : stress_family(options)) {
    const bool n8 = s.study.name == "fast_unstable_3_n8", n12 = s.study.name == "fast_unstable_4_n12";
    if (!n8 && !n12) continue;
    const double tau = n8 ? 0.1 : 1.0;
    const auto oracle = riccati::multiprecision::oracle_riccati_solution(s.study.problem, tau);
    ASSERT_TRUE(oracle.ok) << oracle.message;
    auto solver = riccati::riccati_solver_registry().create<riccati::DynamicRiccatiSolver>("lyapunov-positive");
    const auto result = solver->solve(s.study.problem, tau);
    ++checked;
    if (!result.ok()) continue;
    const double error = (result.K - oracle.K).norm() / oracle.K.norm();
    std::printf("%s at %g s: error %.3g, estimate %.3g\n", s.study.name.c_str(), tau, error,
                result.diagnostics.error_estimate);
    EXPECT_LE(error, 1e-6) << s.study.name;  // the study's "lie" threshold
    EXPECT_LE(error, 10.0 * result.diagnostics.error_estimate) << s.study.name;
  }
  EXPECT_EQ(checked, 2);  // both problems are still in the family
}

}  // namespace
}  // namespace qsddre::experiments
