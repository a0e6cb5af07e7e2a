// Each kernel's status maps to the RiccatiStatus of the same name at the
// solver boundary (kernel_status.hpp); the one renamed value says so.
#include <gtest/gtest.h>

#include <string>

#include "solvers/riccati/finite_horizon/kernel_status.hpp"
#include "solvers/riccati/finite_horizon/riccati_solve_stats.hpp"

namespace {

namespace rc = qsddre::riccati;

TEST(KernelStatus, CareStatusesKeepTheirNames) {
  for (auto s :
       {rc::CareStatus::Success, rc::CareStatus::HamiltonianImaginaryAxis, rc::CareStatus::NoStabilizingSolution,
        rc::CareStatus::NotConverged, rc::CareStatus::InaccurateResult, rc::CareStatus::NonFiniteIntermediate})
    EXPECT_EQ(rc::to_string(rc::to_riccati_status(s)), rc::to_string(s));
}

TEST(KernelStatus, LyapunovStatusesKeepTheirNames) {
  for (auto s :
       {rc::LyapunovStatus::Success, rc::LyapunovStatus::SingularOperator, rc::LyapunovStatus::NonFiniteIntermediate})
    EXPECT_EQ(rc::to_string(rc::to_riccati_status(s)), rc::to_string(s));
  // dgees failing is, for the finite-horizon caller, an iteration that did not converge
  EXPECT_EQ(rc::to_riccati_status(rc::LyapunovStatus::SchurNotConverged), rc::RiccatiStatus::NotConverged);
}

TEST(KernelStatus, ExponentialStatusesKeepTheirNames) {
  for (auto s : {rc::ExponentialStatus::Success, rc::ExponentialStatus::Overflow})
    EXPECT_EQ(rc::to_string(rc::to_riccati_status(s)), rc::to_string(s));
}

// kRiccatiStatusCount covers every RiccatiStatus (a value added after
// NonFiniteIntermediate would have a name at index kRiccatiStatusCount).
TEST(RiccatiStatusCounts, CountCoversEveryStatus) {
  for (std::size_t i = 0; i < rc::kRiccatiStatusCount; ++i)
    EXPECT_NE(rc::to_string(static_cast<rc::RiccatiStatus>(i)), "unknown") << i;
  EXPECT_EQ(rc::to_string(static_cast<rc::RiccatiStatus>(rc::kRiccatiStatusCount)), "unknown");
}

TEST(RiccatiSolveStats, RecordsStatusesStreaksAndFailedHorizons) {
  rc::RiccatiSolveStats stats;
  rc::RiccatiResult<1> ok, failed;
  failed.status = rc::RiccatiStatus::ExponentialOverflow;
  failed.diagnostics.fell_back = true;
  EXPECT_TRUE(stats.record(ok, 9.0));
  EXPECT_FALSE(stats.record(failed, 8.0));
  EXPECT_FALSE(stats.record(failed, 7.0));
  EXPECT_TRUE(stats.record(ok, 6.0));
  EXPECT_EQ(stats.statuses.total(), 4);
  EXPECT_EQ(stats.failures(), 2);
  EXPECT_EQ(stats.statuses[rc::RiccatiStatus::ExponentialOverflow], 2);
  EXPECT_EQ(stats.fallbacks, 2);
  EXPECT_EQ(stats.failure_streak, 0);
  EXPECT_EQ(stats.longest_failure_streak, 2);
  EXPECT_EQ(stats.min_failed_horizon_s, 7.0);
  EXPECT_EQ(stats.max_failed_horizon_s, 8.0);
}

}  // namespace
