#pragma once
// The closed loop: a Controller sampled at a fixed control rate, its command
// held (zero-order hold) while an Integrator chosen by name advances the
// plant to the next control instant; a time series logged at a chosen rate.
// The runner owns one Integrator for its whole life (created once from
// integrator_registry(), reused by every run and every interval).
//
// Per control step k (t = k / control_rate_hz):
//   1. check x: finite, representable (Euler singularity), inside the
//      envelope -- otherwise stop with a status; rows logged so far are kept
//      and no row holds the rejected state;
//   2. command = controller(t, x, reference); non-finite -> stop; the
//      controller reporting its solver failure limit -> stop;
//   3. clip to the plant's actuator limits (when enabled), count;
//   4. log [t_s, state, command, diagnostics, saturation flags] every
//      log-interval steps and at the final time;
//   5. integrate to t + dt with the command held; renormalise q per policy.
// The loop allocates nothing beyond the time series, reserved up front.
// final_time_s is rounded to a whole number of control intervals.

#include <Eigen/Core>
#include <limits>
#include <memory>
#include <string>
#include <string_view>

#include "experiments/core/time_series.hpp"
#include "models/control/controller.hpp"
#include "models/quadrotor/plant.hpp"
#include "solvers/ode/integrator.hpp"

namespace qsddre::experiments {

enum class RunStatus {
  Completed,           ///< reached final_time_s
  NonFiniteState,      ///< the state became NaN/Inf
  NonFiniteCommand,    ///< the controller returned NaN/Inf
  IntegratorFailure,   ///< the integrator reported a failure other than a non-finite state
  EulerSingularity,    ///< the Euler plant reached |cos(pitch)| below its threshold
  GroundCrash,         ///< z fell below the ground plane
  EnvelopeExit,        ///< position radius, speed or body rate beyond its bound
  SolverFailureLimit,  ///< the controller's solver failed beyond its limit (Controller::solver_failure_limit_message)
};
[[nodiscard]] std::string_view to_string(RunStatus status);

enum class QuaternionRenormalisation {
  None,              ///< integrate q as four free coordinates (norm drifts)
  EveryControlStep,  ///< q <- q / |q| after every control interval
};
[[nodiscard]] std::string_view to_string(QuaternionRenormalisation policy);

/// A run stops when the state leaves these bounds (defaults: no ground,
/// generous bounds that only catch divergence).
struct FlightEnvelope {
  double ground_z_m = -std::numeric_limits<double>::infinity();  ///< stop when z < ground_z_m
  double max_position_radius_m = 1e3;                            ///< |xi1|
  double max_speed_m_per_s = 1e3;                                ///< |xi1_dot|
  double max_body_rate_rad_per_s = 1e3;                          ///< max_i |nu2_i|
};

struct ClosedLoopOptions {
  double final_time_s = 10.0;
  double control_rate_hz = 1000.0;
  /// Rows per second; logged every round(control_rate_hz / log_rate_hz) steps.
  double log_rate_hz = 100.0;
  std::string integrator = "rk4";
  ode::IntegratorOptions integrator_options;
  QuaternionRenormalisation renormalisation = QuaternionRenormalisation::None;
  FlightEnvelope envelope;
};

struct RunCounters {
  long control_steps = 0;    ///< intervals integrated
  long saturated_steps = 0;  ///< control steps with any channel clipped
  long thrust_saturations = 0;
  long torque_saturations = 0;             ///< clipped torque channels, summed over axes
  ode::IntegratorStats integrator_totals;  ///< summed over all intervals
};

struct RunResult {
  RunStatus status = RunStatus::Completed;
  std::string message;          ///< empty when completed
  double final_time_s = 0.0;    ///< time of final_state
  Eigen::VectorXd final_state;  ///< last state reached (the rejected one when stopped by a check)
  TimeSeries series;
  RunCounters counters;
  [[nodiscard]] bool completed() const { return status == RunStatus::Completed; }
};

class ClosedLoopRunner {
 public:
  /// Throws std::invalid_argument for invalid options, an unknown integrator
  /// (UnknownNameError) or a controller written for the other plant.
  ClosedLoopRunner(quadrotor::QuadrotorPlant& plant, control::Controller& controller, ClosedLoopOptions options);

  /// Flies from initial_state (plant.dimension() entries; throws otherwise).
  /// Resets the controller first.
  [[nodiscard]] RunResult run(const Eigen::VectorXd& initial_state, const control::Reference& reference);

  [[nodiscard]] const ode::Integrator& integrator() const { return *integrator_; }
  [[nodiscard]] const ClosedLoopOptions& options() const { return options_; }

 private:
  quadrotor::QuadrotorPlant& plant_;
  control::Controller& controller_;
  ClosedLoopOptions options_;
  std::unique_ptr<ode::Integrator> integrator_;
};

}  // namespace qsddre::experiments
