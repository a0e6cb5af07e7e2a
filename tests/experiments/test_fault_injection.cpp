// Faults in flight: the fault-injection solver wrapper, the SDDRE
// controller's keep-last-gain policy under injected failures (held gain
// compared with an unfaulted controller at the last good step), and the
// consecutive-failure limit ending a run with status solver-failure-limit.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "experiments/core/flight.hpp"
#include "models/control/controller_registry.hpp"
#include "models/control/controller_stats.hpp"
#include "models/control/sddre_controller.hpp"
#include "solvers/riccati/solver_registry.hpp"
#include "tests/support/fault_injection_solver.hpp"

namespace qsddre::experiments {
namespace {

using riccati::FaultInjectionSolver;
using riccati::FaultSchedule;
using riccati::RiccatiSolverOptions;
using riccati::SubsystemRiccatiSolver;

/// Registers "test-faults-<first>-<count>": lyapunov-negative failing calls first .. first + count - 1.
std::string faulty_solver(long first, long count) {
  const std::string name = "test-faults-" + std::to_string(first) + "-" + std::to_string(count);
  auto& registry = riccati::riccati_solver_registry();
  if (!registry.contains(name))
    registry.add_template<FaultInjectionSolver>(
        name, "test: lyapunov-negative with injected failures", [first, count]<class S>(const RiccatiSolverOptions& o) {
          using Inner = typename S::Base;  // FiniteHorizonRiccatiSolver of S's size
          return std::make_unique<S>(riccati::riccati_solver_registry().create<Inner>("lyapunov-negative", o),
                                     FaultSchedule::range(first, count));
        });
  return name;
}

Scenario regulation(double tf_s) {
  Scenario s = load_scenario(builtin_scenario_directory() / "regulation.json");
  s.final_time_s = s.controller.sddre.final_time_s = tf_s;
  return s;
}

riccati::SubsystemProblem problem() {
  riccati::SubsystemProblem p;
  p.A.setZero();
  p.A.topRightCorner<3, 3>().setIdentity();  // double integrator per axis
  p.B.setZero();
  p.B.bottomRows<3>().setIdentity();
  p.Q.setIdentity();
  p.R.setIdentity();
  p.F = 10.0 * Eigen::Matrix<double, 6, 6>::Identity();
  return p;
}

TEST(FaultInjectionSolver, FailsExactlyTheScheduledCallsAndPassesTheOthersThrough) {
  auto& registry = riccati::riccati_solver_registry();
  FaultSchedule schedule;
  schedule.failing_calls = {3, 1};
  schedule.status = riccati::RiccatiStatus::ExponentialOverflow;
  FaultInjectionSolver<6, 3> faulty(registry.create<riccati::SubsystemRiccatiSolver>("lyapunov-negative"), schedule);
  auto reference = registry.create<riccati::SubsystemRiccatiSolver>("lyapunov-negative");
  const auto p = problem();
  for (int round = 0; round < 2; ++round) {  // reset() restarts the call count
    for (long call = 0; call < 5; ++call) {
      const double horizon_s = 1.0 + 0.5 * static_cast<double>(call);
      const auto got = faulty.solve(p, horizon_s);
      const auto want = reference->solve(p, horizon_s);
      if (call == 1 || call == 3) {
        EXPECT_EQ(got.status, riccati::RiccatiStatus::ExponentialOverflow);
        EXPECT_EQ(got.message, "injected fault at call " + std::to_string(call));
        EXPECT_TRUE(got.K.array().isNaN().all());  // a failed K must be unusable
      } else {
        ASSERT_TRUE(got.ok()) << got.message;
        EXPECT_EQ(got.K, want.K);  // same wrapped solver, same call history: bit for bit
      }
    }
    faulty.reset();
    reference->reset();
  }
  EXPECT_EQ(faulty.injected_faults(), 4);
  EXPECT_EQ(faulty.counters().failures, 4);
  using Faulty = FaultInjectionSolver<6, 3>;
  EXPECT_THROW(Faulty(nullptr, schedule), std::invalid_argument);
  EXPECT_THROW(Faulty(registry.create<riccati::SubsystemRiccatiSolver>("lyapunov-negative"),
                      FaultSchedule::range(0, 1, riccati::RiccatiStatus::Success)),
               std::invalid_argument);
}

// The command depends on t only through K(tf - t) (no pitch override), so at
// a fixed state the controller whose solvers fail at steps 3 and 4 must give
// exactly the unfaulted controller's step-2 command there (the held gain),
// and the unfaulted command again from step 5.
TEST(SddreFailurePolicy, HoldsTheLastGoodGainAndCountsEachFailure) {
  Scenario s = regulation(10.0);
  auto reference = control::controller_registry().create("sddre", s.controller);
  s.controller.sddre.translation_solver = s.controller.sddre.orientation_solver = faulty_solver(3, 2);
  auto faulty = control::controller_registry().create("sddre", s.controller);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(13);
  x(3) = 1.0;  // level attitude at the origin, target (-2, 3, 1.5) m
  Eigen::VectorXd d_ref(static_cast<Eigen::Index>(reference->diagnostic_names().size()));
  Eigen::VectorXd d_faulty(d_ref.size());
  std::vector<control::ControlCommand> want, got;
  for (int k = 0; k < 7; ++k) {
    const double t_s = 0.5 * k;
    want.push_back(reference->compute(t_s, x, s.target, d_ref));
    got.push_back(faulty->compute(t_s, x, s.target, d_faulty));
  }
  for (int k = 0; k < 7; ++k) {
    const int held = (k == 3 || k == 4) ? 2 : k;
    EXPECT_EQ(got[k].thrust_n, want[held].thrust_n) << "step " << k;
    EXPECT_EQ(got[k].torque_nm, want[held].torque_nm) << "step " << k;
  }
  EXPECT_NE(want[3].thrust_n, want[2].thrust_n);  // the horizon matters: holding is observable
  // Read through the generic Controller::stats(), as flight.cpp does.
  const control::ControllerStats stats = faulty->stats();
  ASSERT_NE(stats.find("translation"), nullptr);
  ASSERT_NE(stats.find("orientation"), nullptr);
  const riccati::RiccatiSolveStats& translation = *stats.find("translation");
  const riccati::RiccatiSolveStats& orientation = *stats.find("orientation");
  EXPECT_EQ(translation.failures(), 2);
  EXPECT_EQ(orientation.failures(), 2);
  EXPECT_EQ(stats.solver_failures(), 4);
  EXPECT_EQ(stats.longest_solver_failure_streak(), 2);
  EXPECT_EQ(translation.failure_streak, 0);  // step 5 succeeded
  // Typed per-status counts: 7 solves, the injected status twice, at t = 1.5 s and 2 s (tf = 10 s).
  EXPECT_EQ(orientation.statuses.total(), 7);
  EXPECT_EQ(orientation.statuses[riccati::RiccatiStatus::NotConverged], 2);
  EXPECT_EQ(orientation.statuses[riccati::RiccatiStatus::Success], 5);
  EXPECT_EQ(orientation.min_failed_horizon_s, 8.0);
  EXPECT_EQ(orientation.max_failed_horizon_s, 8.5);
  EXPECT_NE(stats.last_solver_failure.find("injected fault at call 4"), std::string::npos);
  EXPECT_TRUE(faulty->solver_failure_limit_message().empty());  // default: no limit
}

TEST(SddreFailurePolicy, ARunContinuesThroughFailuresWithinTheLimit) {
  Scenario s = regulation(0.05);
  s.controller.sddre.translation_solver = faulty_solver(10, 3);
  s.controller.sddre.max_consecutive_solver_failures = 3;
  const FlightOutcome f = fly(s, "sddre");
  EXPECT_EQ(f.status, RunStatus::Completed) << f.message;
  EXPECT_EQ(f.solver_failures, 3);
  EXPECT_EQ(f.longest_solver_failure_streak, 3);
  EXPECT_NEAR(f.stop_time_s, 0.05, 1e-12);  // k * dt rounding only
}

TEST(SddreFailurePolicy, ConsecutiveFailuresBeyondTheLimitEndTheRunWithItsStatus) {
  Scenario s = regulation(0.05);
  s.log_rate_hz = 1000.0;  // a row per control step: the kept series is checkable step by step
  s.controller.sddre.orientation_solver = faulty_solver(10, 10);
  s.controller.sddre.max_consecutive_solver_failures = 3;
  const FlightOutcome f = fly(s, "sddre");
  // Steps 10, 11, 12, 13 fail; after the 4th (> 3) the run ends at t = 13 ms.
  EXPECT_EQ(f.status, RunStatus::SolverFailureLimit);
  EXPECT_EQ(to_string(f.status), "solver-failure-limit");
  EXPECT_NEAR(f.stop_time_s, 0.013, 1e-12);  // k * dt rounding only
  EXPECT_EQ(f.solver_failures, 4);
  EXPECT_NE(f.message.find("orientation solver 'fault-injection' failed 4 consecutive control steps (limit 3)"),
            std::string::npos)
      << f.message;
  EXPECT_NE(f.message.find("injected fault at call 13"), std::string::npos) << f.message;
  ASSERT_EQ(f.series.row_count(), 13u);  // steps 0 .. 12 kept, nothing after the stop
  EXPECT_NEAR(f.series.value(12, 0), 0.012, 1e-12);

  s.controller.sddre.max_consecutive_solver_failures = std::numeric_limits<long>::max();  // the default: never ends
  const FlightOutcome unlimited = fly(s, "sddre");
  EXPECT_EQ(unlimited.status, RunStatus::Completed) << unlimited.message;
  EXPECT_EQ(unlimited.solver_failures, 10);
}

TEST(FlightFaults, EulerSingularityIsReportedAsSuchWithTheSeriesKept) {
  Scenario s = regulation(1.0);
  // 0.05 rad below 90 deg pitch at 50 rad/s: PD torques (~ -27 N m, ~5500 rad/s^2)
  // would need ~0.23 rad to stop it, so the first interval crosses 90 deg.
  s.initial.euler_rad = Eigen::Vector3d(0.0, 1.5707963267948966 - 0.05, 0.0);
  s.initial.body_rate_rad_per_s = Eigen::Vector3d(0.0, 50.0, 0.0);
  const FlightOutcome f = fly(s, "pd");
  EXPECT_EQ(f.status, RunStatus::EulerSingularity) << f.message;
  EXPECT_NE(f.message.find("cos(pitch)"), std::string::npos) << f.message;
  EXPECT_GT(f.series.row_count(), 0u);
  EXPECT_LT(f.stop_time_s, 0.01);
  const FlightOutcome q = fly(s, "sddre");  // the quaternion model has no such singularity
  EXPECT_NE(q.status, RunStatus::EulerSingularity) << q.message;
}

}  // namespace
}  // namespace qsddre::experiments
