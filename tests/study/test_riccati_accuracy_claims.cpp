// The solver study's claims (papers/solver-study/) that are robust enough to hold in CI,
// checked on a reduced grid against the long double reference.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "experiments/study/quadrotor_problems.hpp"
#include "experiments/study/riccati_accuracy.hpp"
#include "solvers/riccati/solver_registry.hpp"

namespace qe = qsddre::experiments;

namespace {

const std::vector<double>& horizons() {
  static const std::vector<double> h{1e-3, 1e-1, 10.0, 1e3, 1e4};
  return h;
}

const std::vector<qe::AccuracyRow>& study_rows() {
  static const std::vector<qe::AccuracyRow> rows = [] {
    std::vector<qe::StudyProblem> problems{qe::scalar_problem()};
    // The quick set: regulation at 1 s, the Cobra at its peak pitch (flown).
    for (auto& p : qe::flown_quadrotor_problems(true)) problems.push_back(std::move(p));
    return qe::run_accuracy_study(problems, qsddre::riccati::riccati_solver_registry().names(), horizons());
  }();
  return rows;
}

}  // namespace

TEST(RiccatiAccuracyClaims, LyapunovNegativeAccurateToTenThousandSecondsOnQuadrotorSubsystems) {
  int checked = 0;
  for (const auto& r : study_rows()) {
    if (r.solver != "lyapunov-negative") continue;
    ++checked;
    EXPECT_EQ(r.status, "success") << r.problem << " at " << r.horizon_s << " s";
    // 1e-8: the study's definition of "accurate" (riccati_accuracy.hpp).
    EXPECT_LE(r.relative_error, qe::kAccurateRelativeError) << r.problem << " at " << r.horizon_s << " s";
    EXPECT_TRUE(r.symmetric && r.positive_definite) << r.problem << " at " << r.horizon_s << " s";
  }
  EXPECT_EQ(checked, 5 * static_cast<int>(horizons().size()));  // scalar + 2 flown states x 2 subsystems
}

TEST(RiccatiAccuracyClaims, NoSolverReturnsAWrongNumberWithASuccessStatus) {
  for (const auto& s : qe::summarise_accuracy(study_rows()))
    EXPECT_EQ(s.silent_failures, 0) << s.solver << " on " << s.problem;
}

TEST(RiccatiAccuracyClaims, PositiveRootAndOneShotDavisonMakiReportTheirBreakdown) {
  // At 1e4 s exp(-Acl tau) (positive root) and exp(-H tau) (one shot) are far
  // beyond double range: the solvers must say so rather than return K.
  int checked = 0;
  for (const auto& r : study_rows()) {
    if ((r.solver == "lyapunov-positive" || r.solver == "state-transition") && r.horizon_s == 1e4 &&
        r.problem != "scalar") {
      ++checked;
      EXPECT_NE(r.status, "success") << r.solver << " on " << r.problem;
    }
  }
  EXPECT_EQ(checked, 2 * 4);  // 2 solvers x (2 flown states x 2 subsystems)
}

TEST(RiccatiAccuracyClaims, BackwardIntegrationAgreesWithReferenceToItsTolerance) {
  // Up to 10 s every backward-* solver succeeds on every problem (longer
  // horizons may exceed its work limit, a failure status the study counts);
  // a success is within 1e-6 of the reference: default rtol 1e-11 (cvode) /
  // max step 1e-4 s (rk4), a global error within 1e-6 (10^5 x rtol, the
  // accumulation over a stiff decay) is their promise.
  std::map<std::string, int> successes_to_10_s;
  for (const auto& r : study_rows()) {
    if (r.solver.rfind("backward-", 0) != 0) continue;
    successes_to_10_s[r.solver] += 0;
    if (r.horizon_s <= 10.0) {
      EXPECT_EQ(r.status, "success") << r.solver << " on " << r.problem << " at " << r.horizon_s << " s";
      if (r.status == "success") ++successes_to_10_s[r.solver];
    }
    if (r.status != "success") continue;
    EXPECT_LE(r.relative_error, 1e-6) << r.solver << " on " << r.problem << " at " << r.horizon_s << " s";
  }
  std::size_t registered = 0;
  for (const auto& name : qsddre::riccati::riccati_solver_registry().names())
    registered += name.rfind("backward-", 0) == 0 ? 1 : 0;
  EXPECT_EQ(successes_to_10_s.size(), registered);
  EXPECT_GE(registered, 2u);  // backward-rk4, backward-cvode
  for (const auto& [solver, count] : successes_to_10_s) EXPECT_EQ(count, 5 * 3) << solver;  // 5 problems x 3 horizons
}
