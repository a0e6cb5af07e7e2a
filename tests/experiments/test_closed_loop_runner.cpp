// The closed-loop runner: stop statuses against analytic crossing times,
// saturation counting against the clipped analytic trajectory, the Euler
// singularity against a constant pitch rate, and the quaternion norm drift of
// a 1000 s spinning hover against RK4's own amplification factor.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <limits>
#include <sstream>

#include "experiments/core/closed_loop_runner.hpp"
#include "models/control/hover_controller.hpp"
#include "models/quadrotor/euler_plant.hpp"
#include "models/quadrotor/quaternion_plant.hpp"
#include "solvers/ode/cvode_integrator.hpp"
#include "tests/common/eigen_matchers.hpp"

namespace qsddre::experiments {
namespace {

using control::ControlCommand;
using control::PlantKind;
namespace qs = quadrotor::quaternion_state;
namespace es = quadrotor::euler_state;
constexpr double kPi = 3.14159265358979323846;

/// A controller defined by a function of time, for open-loop inputs.
class FunctionController final : public control::Controller {
 public:
  FunctionController(PlantKind kind, std::function<ControlCommand(double)> f) : kind_(kind), f_(std::move(f)) {}
  std::string_view name() const override { return "function"; }
  PlantKind plant_kind() const override { return kind_; }
  std::vector<std::string> diagnostic_names() const override { return {"t_echo_s"}; }

 protected:
  ControlCommand do_compute(double t_s, const Eigen::Ref<const Eigen::VectorXd>&, const control::Reference&,
                            Eigen::Ref<Eigen::VectorXd> diagnostics) override {
    diagnostics(0) = t_s;
    return f_(t_s);
  }

 private:
  PlantKind kind_;
  std::function<ControlCommand(double)> f_;
};

bool all_rows_finite(const TimeSeries& series) {
  for (std::size_t r = 0; r < series.row_count(); ++r)
    if (!series.row(r).allFinite()) return false;
  return true;
}

/// Vertical motion from rest under constant thrust with drag (z only).
double analytic_z(const quadrotor::QuadrotorParameters& p, double z0, double thrust_n, double t) {
  const double m = p.mass_kg, d = p.drag_kg_per_s(2);
  const double v_inf = (thrust_n - m * p.gravity_m_per_s2) / d;
  return z0 + v_inf * t - v_inf * (m / d) * (1.0 - std::exp(-d * t / m));
}

class RunnerTest : public ::testing::Test {
 protected:
  quadrotor::QuadrotorParameters parameters;
  quadrotor::QuaternionPlant plant{parameters};
  control::Reference reference;
  static constexpr double kDt = 1e-3;  // default control interval
};

TEST_F(RunnerTest, HoverCompletesAndLogsAtTheChosenRate) {
  control::HoverController hover(parameters, PlantKind::Quaternion);
  ClosedLoopOptions options;
  options.final_time_s = 1.0;
  options.log_rate_hz = 10.0;
  ClosedLoopRunner runner(plant, hover, options);
  const Eigen::VectorXd x0 = plant.rest_state(Eigen::Vector3d(0, 0, 1), Eigen::Vector3d::Zero());
  const RunResult result = runner.run(x0, reference);
  ASSERT_TRUE(result.completed()) << result.message;
  EXPECT_EQ(result.series.row_count(), 11u);  // t = 0, 0.1, ..., 1.0
  EXPECT_EQ(result.counters.control_steps, 1000);
  EXPECT_DOUBLE_EQ(result.final_time_s, 1.0);
  EXPECT_TRUE(testing::matrices_near(result.final_state, x0, 1e-15));  // exact equilibrium: f(x0) = 0 exactly
  const std::string csv = result.series.to_csv();
  EXPECT_EQ(csv.rfind("t_s,x_m,y_m,z_m,q0,q1,q2,q3,vx_m_per_s", 0), 0u);
  EXPECT_NE(csv.find("thrust_n,torque_x_nm,torque_y_nm,torque_z_nm,thrust_saturated"), std::string::npos);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 12);
  EXPECT_DOUBLE_EQ(result.series.column("thrust_n").back(), parameters.hover_thrust_n());
}

TEST_F(RunnerTest, GroundCrashStopsAtTheAnalyticCrossingAndKeepsTheSeries) {
  control::HoverController free_fall(parameters, PlantKind::Quaternion, 0.0);
  ClosedLoopOptions options;
  options.final_time_s = 5.0;
  options.log_rate_hz = 1000.0;
  options.envelope.ground_z_m = 0.0;
  ClosedLoopRunner runner(plant, free_fall, options);
  const RunResult result = runner.run(plant.rest_state(Eigen::Vector3d(0, 0, 1), Eigen::Vector3d::Zero()), reference);
  EXPECT_EQ(result.status, RunStatus::GroundCrash);
  EXPECT_NE(result.message.find("ground"), std::string::npos);
  double lo = 0.0, hi = 2.0;  // bisection on the analytic z(t) = 0
  for (int i = 0; i < 100; ++i) (analytic_z(parameters, 1.0, 0.0, 0.5 * (lo + hi)) > 0 ? lo : hi) = 0.5 * (lo + hi);
  // Checked at control instants: the first instant after the crossing.
  EXPECT_GE(result.final_time_s, hi);
  EXPECT_LT(result.final_time_s, hi + kDt);
  EXPECT_LT(result.final_state(qs::kPosition + 2), 0.0);
  ASSERT_GT(result.series.row_count(), 400u);
  const auto z = result.series.column("z_m");
  EXPECT_GE(*std::min_element(z.begin(), z.end()), 0.0);  // no row holds the rejected state
  EXPECT_TRUE(all_rows_finite(result.series));
}

TEST_F(RunnerTest, SpeedEnvelopeExitAtAnalyticTime) {
  control::HoverController climb(parameters, PlantKind::Quaternion, 2.0);
  ClosedLoopOptions options;
  options.final_time_s = 1.0;
  options.envelope.max_speed_m_per_s = 1.0;
  ClosedLoopRunner runner(plant, climb, options);
  const RunResult result = runner.run(plant.rest_state(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()), reference);
  EXPECT_EQ(result.status, RunStatus::EnvelopeExit);
  EXPECT_NE(result.message.find("speed"), std::string::npos);
  const double m = parameters.mass_kg, d = parameters.drag_kg_per_s(2);
  const double v_inf = m * parameters.gravity_m_per_s2 / d;  // (2 m g - m g) / d
  const double t_exit = -(m / d) * std::log(1.0 - 1.0 / v_inf);
  EXPECT_GE(result.final_time_s, t_exit);
  EXPECT_LT(result.final_time_s, t_exit + kDt);
}

TEST_F(RunnerTest, RateEnvelopeRejectsTheInitialStateWithNoRows) {
  control::HoverController hover(parameters, PlantKind::Quaternion);
  ClosedLoopRunner runner(plant, hover, {});
  Eigen::VectorXd x0 = plant.rest_state(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  x0(qs::kBodyRate) = 2e3;
  const RunResult result = runner.run(x0, reference);
  EXPECT_EQ(result.status, RunStatus::EnvelopeExit);
  EXPECT_EQ(result.series.row_count(), 0u);
  EXPECT_EQ(result.counters.control_steps, 0);
}

TEST_F(RunnerTest, NonFiniteStateAndCommandStopCleanly) {
  {  // thrust 1e308 N overflows the acceleration to inf at t = 0.3 s
    FunctionController wild(PlantKind::Quaternion, [&](double t) {
      return ControlCommand{t < 0.3 ? parameters.hover_thrust_n() : 1e308, Eigen::Vector3d::Zero()};
    });
    ClosedLoopRunner runner(plant, wild, {});
    const RunResult result = runner.run(plant.rest_state(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()), reference);
    EXPECT_EQ(result.status, RunStatus::NonFiniteState) << result.message;
    EXPECT_TRUE(result.final_state.allFinite());  // the last good state
    EXPECT_NEAR(result.final_time_s, 0.3, 1e-12);
    EXPECT_TRUE(result.series.row(result.series.row_count() - 1).allFinite());
  }
  {
    FunctionController broken(PlantKind::Quaternion, [&](double t) {
      return ControlCommand{t < 0.2 ? parameters.hover_thrust_n() : std::nan(""), Eigen::Vector3d::Zero()};
    });
    ClosedLoopOptions options;
    options.log_rate_hz = 1000.0;
    ClosedLoopRunner runner(plant, broken, options);
    const RunResult result = runner.run(plant.rest_state(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()), reference);
    EXPECT_EQ(result.status, RunStatus::NonFiniteCommand);
    EXPECT_EQ(result.series.row_count(), 200u);  // t = 0 .. 0.199 s
    EXPECT_TRUE(all_rows_finite(result.series));
  }
}

TEST_F(RunnerTest, IntegratorFailureIsAStatusWithTheFlagName) {
  control::HoverController free_fall(parameters, PlantKind::Quaternion, 0.0);
  ClosedLoopOptions options;
  options.integrator = "cvode";
  options.integrator_options.max_steps = 1;  // a 1 ms interval needs more than one step
  options.integrator_options.relative_tolerance = 1e-12;
  ClosedLoopRunner runner(plant, free_fall, options);
  const RunResult result = runner.run(plant.rest_state(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()), reference);
  EXPECT_EQ(result.status, RunStatus::IntegratorFailure) << result.message;
  EXPECT_NE(result.message.find("cvode"), std::string::npos);
  EXPECT_EQ(result.series.row_count(), 1u);
}

TEST_F(RunnerTest, SaturationClipsTheAppliedInputAndIsCounted) {
  quadrotor::ActuatorLimits limits;
  limits.enabled = true;
  limits.max_thrust_n = 0.5 * parameters.hover_thrust_n();
  quadrotor::QuaternionPlant limited(parameters, limits);
  control::HoverController hover(parameters, PlantKind::Quaternion);
  ClosedLoopOptions options;
  options.final_time_s = 0.5;
  ClosedLoopRunner runner(limited, hover, options);
  const RunResult result = runner.run(limited.rest_state(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()), reference);
  ASSERT_TRUE(result.completed()) << result.message;
  EXPECT_EQ(result.counters.saturated_steps, 501);  // every command, t = 0 .. 0.5 s
  EXPECT_EQ(result.counters.thrust_saturations, 501);
  EXPECT_EQ(result.counters.torque_saturations, 0);
  EXPECT_DOUBLE_EQ(result.series.column("thrust_n").front(), limits.max_thrust_n);
  EXPECT_DOUBLE_EQ(result.series.column("thrust_saturated").front(), 1.0);
  // The plant flew the clipped thrust: analytic z(t); rk4 at 1 ms is exact to ~1e-13.
  EXPECT_NEAR(result.final_state(qs::kPosition + 2), analytic_z(parameters, 0.0, limits.max_thrust_n, 0.5), 1e-12);
}

TEST_F(RunnerTest, EulerPlantReportsSingularityWhereTheQuaternionPlantFliesOn) {
  const ControlCommand hover{parameters.hover_thrust_n(), Eigen::Vector3d::Zero()};
  ClosedLoopOptions options;
  options.final_time_s = 3.0;
  options.log_rate_hz = 1000.0;
  const double pitch_rate = 1.0;  // rad/s about body y, a principal axis: constant without torque
  {
    quadrotor::EulerPlant euler_plant(parameters);
    FunctionController open_loop(PlantKind::Euler, [&](double) { return hover; });
    ClosedLoopRunner runner(euler_plant, open_loop, options);
    Eigen::VectorXd x0 = euler_plant.rest_state(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    x0(es::kBodyRate + 1) = pitch_rate;
    const RunResult result = runner.run(x0, reference);
    EXPECT_EQ(result.status, RunStatus::EulerSingularity);
    EXPECT_EQ(to_string(result.status), "euler-singularity");
    // pitch = t: the threshold |cos(pitch)| = 1e-2 is crossed at acos(1e-2) s;
    // an RK4 stage probes up to one interval ahead.
    const double t_threshold = std::acos(euler_plant.options().min_abs_cos_pitch) / pitch_rate;
    EXPECT_GT(result.final_time_s, t_threshold - 2 * kDt);
    EXPECT_LE(result.final_time_s, t_threshold + kDt);
    const auto pitch = result.series.column("pitch_rad");
    EXPECT_LT(pitch.back(), kPi / 2);
    EXPECT_GT(pitch.back(), kPi / 2 - 0.02);
    EXPECT_TRUE(all_rows_finite(result.series));
  }
  {
    FunctionController open_loop(PlantKind::Quaternion, [&](double) { return hover; });
    ClosedLoopRunner runner(plant, open_loop, options);
    Eigen::VectorXd x0 = plant.rest_state(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    x0(qs::kBodyRate + 1) = pitch_rate;
    const RunResult result = runner.run(x0, reference);
    ASSERT_TRUE(result.completed()) << result.message;
    // Rotation by 3 rad about y: q = [cos 1.5, 0, sin 1.5, 0]; rk4 error at
    // h = 1 ms is ~ N (h w / 2)^5 / 120 ~ 1e-16; round-off over 3000 steps ~1e-13.
    EXPECT_TRUE(testing::matrices_near(result.final_state.segment<4>(qs::kQuaternion).eval(),
                                       quadrotor::Quaternion(std::cos(1.5), 0.0, std::sin(1.5), 0.0), 1e-12));
  }
}

// Norm drift of q over a 1000 s spin about body z at hover (an exact
// equilibrium of translation and rates: only q moves). For q' = 1/2 Omega q
// RK4 multiplies |q| per step by |P(i theta)| = sqrt(1 - theta^6/72 + theta^8/576),
// theta = h |w| / 2 -- the reference for the no-renormalisation drift.
// Measured (w = 10 rad/s, 1000 s): rk4 at 100 Hz (one step per interval)
// 1.085e-5 without renormalisation (predicted 1.085e-5), 2.2e-16 with;
// cvode (BDF, rtol 1e-8, atol 1e-10) at 10 Hz 1.7e-4 without, 2.2e-16 with.
struct DriftCase {
  std::string integrator;
  double control_rate_hz;
};

class NormDriftTest : public ::testing::TestWithParam<DriftCase> {};

TEST_P(NormDriftTest, SpinningHoverNormDriftWithAndWithoutRenormalisation) {
  const quadrotor::QuadrotorParameters parameters;
  quadrotor::QuaternionPlant plant(parameters);
  control::HoverController hover(parameters, PlantKind::Quaternion);
  const double spin_rad_per_s = 10.0;
  Eigen::VectorXd x0 = plant.rest_state(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  x0(qs::kBodyRate + 2) = spin_rad_per_s;
  double drift[2] = {0.0, 0.0};
  for (const auto policy : {QuaternionRenormalisation::None, QuaternionRenormalisation::EveryControlStep}) {
    ClosedLoopOptions options;
    options.final_time_s = 1000.0;
    options.control_rate_hz = GetParam().control_rate_hz;
    options.log_rate_hz = 1.0;
    options.integrator = GetParam().integrator;
    // rk4: exactly one step per interval. The interval (k+1)/f - k/f can round
    // a few ulps above 1/f, and rk4 takes ceil(interval / max_step) steps, so
    // max_step sits a hair above 1/f.
    options.integrator_options.max_step_s = (1.0 + 1e-9) / options.control_rate_hz;
    options.renormalisation = policy;
    ClosedLoopRunner runner(plant, hover, options);
    const RunResult result = runner.run(x0, {});
    ASSERT_TRUE(result.completed()) << result.message;
    double worst = 0.0;
    for (std::size_t r = 0; r < result.series.row_count(); ++r)
      worst = std::max(worst, std::abs(result.series.row(r).segment<4>(1 + qs::kQuaternion).norm() - 1.0));
    drift[policy == QuaternionRenormalisation::EveryControlStep] = worst;
  }
  ::testing::Test::RecordProperty("norm_drift_without_renormalisation", std::to_string(drift[0]));
  ::testing::Test::RecordProperty("norm_drift_with_renormalisation", std::to_string(drift[1]));
  std::ostringstream os;
  os << GetParam().integrator << " at " << GetParam().control_rate_hz
     << " Hz: max | |q| - 1 | over 1000 s = " << drift[0] << " without, " << drift[1] << " with renormalisation";
  std::cout << os.str() << "\n";
  // Renormalised every step: only the round-off of q / |q| plus one interval's drift remains.
  EXPECT_LT(drift[1], 1e-12) << os.str();
  if (GetParam().integrator == "rk4") {
    const double theta = 0.5 * spin_rad_per_s / GetParam().control_rate_hz;
    const double steps = 1000.0 * GetParam().control_rate_hz;
    const double predicted = 1.0 - std::pow(std::sqrt(1.0 - std::pow(theta, 6) / 72 + std::pow(theta, 8) / 576), steps);
    EXPECT_NEAR(drift[0] / predicted, 1.0, 1e-4) << os.str();  // round-off ~1e-11 against a drift ~1e-5
  } else {
    EXPECT_LT(drift[0], 1e-3) << os.str();  // bounded, measured value in the log
  }
}

INSTANTIATE_TEST_SUITE_P(Integrators, NormDriftTest,
                         ::testing::Values(DriftCase{"rk4", 100.0}, DriftCase{"cvode", 10.0}),
                         [](const auto& info) { return info.param.integrator; });

TEST_F(RunnerTest, OneIntegratorForAllRunsAndMisuseThrows) {
  control::HoverController hover(parameters, PlantKind::Quaternion);
  ClosedLoopOptions options;
  options.integrator = "cvode";
  options.final_time_s = 0.05;
  ClosedLoopRunner runner(plant, hover, options);
  Eigen::VectorXd x0 = plant.rest_state(Eigen::Vector3d::Zero(), Eigen::Vector3d(0.1, 0.2, 0.3));
  const RunResult first = runner.run(x0, reference);
  const RunResult second = runner.run(x0, reference);
  ASSERT_TRUE(first.completed() && second.completed());
  EXPECT_EQ(first.final_state, second.final_state);  // deterministic re-run
  const auto& cvode = dynamic_cast<const ode::CvodeIntegrator&>(runner.integrator());
  EXPECT_EQ(cvode.memory_creations(), 1);
  EXPECT_THROW((void)runner.run(Eigen::VectorXd::Zero(12), reference), std::invalid_argument);
  control::HoverController euler_hover(parameters, PlantKind::Euler);
  EXPECT_THROW(ClosedLoopRunner(plant, euler_hover, options), std::invalid_argument);
  options.integrator = "no-such-integrator";
  EXPECT_THROW(ClosedLoopRunner(plant, hover, options), UnknownNameError);
}

}  // namespace
}  // namespace qsddre::experiments
