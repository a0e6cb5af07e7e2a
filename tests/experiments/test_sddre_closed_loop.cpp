// The SDDRE cascade in closed loop with every registered Riccati solver:
// each converges; every solver but backward-rk4 (which refuses the
// orientation transient near tf at this step) reports no failure and flies
// the same trajectory (they compute the same K of the frozen problem, Eq. 15).
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "experiments/core/flight.hpp"
#include "solvers/riccati/finite_horizon/finite_horizon_riccati_solver.hpp"
#include "solvers/riccati/solver_registry.hpp"

namespace qe = qsddre::experiments;
namespace rc = qsddre::riccati;

namespace {

// The solver allowed to fail on this flight: backward-rk4 at the 1 ms step
// below refuses the orientation transient near tf (its error estimate is
// above max_error_estimate). At tf = 5 s no exponential overflows.
const std::set<std::string> kRefusesNearTf = {"backward-rk4"};

/// Section 7.1 scenario scaled down so every solver is cheap: a tenth of the
/// paper's move, tf = 5 s, 50 Hz control.
qe::Scenario small_regulation() {
  qe::Scenario s = qe::load_scenario(qe::builtin_scenario_directory() / "regulation.json");
  s.target.position_m = {-0.2, 0.3, 0.15};
  s.final_time_s = s.controller.sddre.final_time_s = 5.0;
  s.control_rate_hz = 50.0;
  s.log_rate_hz = 50.0;
  s.controller.sddre.solver_options.backward.max_step_s = 1e-3;
  return s;
}

double max_position_difference(const qe::TimeSeries& a, const qe::TimeSeries& b) {
  EXPECT_EQ(a.row_count(), b.row_count());
  double d = 0.0;
  for (const char* c : {"x_m", "y_m", "z_m"}) {
    const auto ca = a.column(c), cb = b.column(c);
    for (std::size_t i = 0; i < std::min(ca.size(), cb.size()); ++i) d = std::max(d, std::abs(ca[i] - cb[i]));
  }
  return d;
}

}  // namespace

TEST(SddreClosedLoop, EverySolverConvergesAndValidSolversAgree) {
  qe::Scenario s = small_regulation();
  s.controller.sddre.translation_solver = s.controller.sddre.orientation_solver = "lyapunov-negative";
  const qe::FlightOutcome reference = qe::fly(s, "sddre");
  ASSERT_EQ(reference.status, qe::RunStatus::Completed) << reference.message;
  ASSERT_EQ(reference.solver_failures, 0);
  for (const auto& solver : qsddre::riccati::riccati_solver_registry().names()) {
    if (solver == "steady-state") continue;  // not a finite-horizon solver: it is the "sdre" controller
    s.controller.sddre.translation_solver = s.controller.sddre.orientation_solver = solver;
    const qe::FlightOutcome f = qe::fly(s, "sddre");
    ASSERT_EQ(f.status, qe::RunStatus::Completed) << solver << ": " << f.message;
    // Converged: the finite-horizon law brings a 0.39 m move to within a few mm at tf
    // (measured 2.58 mm for every solver; a failure holds the last gain for a step, which costs little).
    EXPECT_LT(f.metrics.position_error_mm, 5.0) << solver;
    const double difference_m = max_position_difference(f.series, reference.series);
    if (kRefusesNearTf.count(solver) == 0) {
      // Every other solver must not fail here, and then flies the same
      // trajectory: the same K to the solvers' own accuracy, measured max |dp|
      // 5e-11 m for backward-cvode (at rtol 1e-10; the default is 1e-11) and
      // ~1e-16 m for the closed forms and Davison-Maki; 1e-9 m is 20x the
      // loosest of them.
      EXPECT_EQ(f.solver_failures, 0) << solver << ": " << f.last_solver_failure;
      EXPECT_LT(difference_m, 1e-9) << solver;
    } else {
      // backward-rk4 at this scenario's 1 ms step refuses the orientation
      // transient near tf (test_near_tf_refusals): only with its own
      // InaccurateResult and only at short horizons (measured: 19 refusals of
      // the orientation solve), counted by status in the flight outcome.
      for (const auto* solves : {&f.translation_solves, &f.orientation_solves}) {
        EXPECT_EQ(solves->statuses[rc::RiccatiStatus::InaccurateResult], solves->failures())
            << solver << ": " << f.last_solver_failure;
        if (solves->failures() > 0) {
          EXPECT_LT(solves->max_failed_horizon_s, 1.0) << solver;
        }
      }
      EXPECT_GT(f.orientation_solves.failures(), 0) << solver << ": the refusal this branch exists for";
    }
    std::printf("%-26s error %.6f mm, failures %ld, max |dp| vs lyapunov-negative %.3e m, wall %.3f s\n",
                solver.c_str(), f.metrics.position_error_mm, f.solver_failures, difference_m, f.wall_time_s);
  }
}

TEST(SddreClosedLoop, SdreUsesTheSteadyStateGainAndDiffersFromTheFiniteHorizon) {
  const qe::Scenario s = small_regulation();
  const qe::FlightOutcome sddre = qe::fly(s, "sddre");
  const qe::FlightOutcome sdre = qe::fly(s, "sdre");
  ASSERT_EQ(sdre.status, qe::RunStatus::Completed) << sdre.message;
  // The terminal weight F_t = 100 Q_t is what pulls the SDDRE in at tf; without it
  // the infinite-horizon law is slower, so its final error is clearly larger.
  EXPECT_GT(sdre.metrics.position_error_mm, 2.0 * sddre.metrics.position_error_mm);
}
