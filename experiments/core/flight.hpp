#pragma once
// One closed-loop flight of a named controller through a scenario: picks the
// plant the controller is written for (quaternion, Eq. 9, or Euler angles),
// builds the initial state, runs the closed-loop runner, and derives what
// the tables and figures need: the metrics (metrics.hpp), the wall time, the
// Riccati solver failures (SDDRE controllers), and a time series with extra
// derived columns for the figures.
//
// Derived columns appended to the runner's log: roll_deg, pitch_deg, yaw_deg
// (ZYX, inverse of Eq. 5), pitch_heading_deg (metrics.hpp: can exceed 90),
// qw qx qy qz (attitude quaternion, either plant), body_x_{x,y,z} and
// body_z_{x,y,z} (body axes in world frame, for attitude markers), input_norm
// (||[T_B, tau_B]||, the integrand of the energy).

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "experiments/core/closed_loop_runner.hpp"
#include "experiments/core/metrics.hpp"
#include "experiments/core/scenario.hpp"
#include "experiments/core/time_series.hpp"
#include "solvers/riccati/finite_horizon/riccati_solve_stats.hpp"

namespace qsddre::experiments {

struct FlightOutcome {
  std::string controller;
  control::PlantKind plant = control::PlantKind::Quaternion;
  RunStatus status = RunStatus::Completed;
  std::string message;  ///< the runner's stop message, empty when completed
  double stop_time_s = 0.0;
  FlightMetrics metrics;
  double wall_time_s = 0.0;  ///< the closed-loop run only (construction excluded)
  /// Riccati solves of each subsystem, by status (Controller::stats(); empty when it reports none)
  riccati::RiccatiSolveStats translation_solves;
  riccati::RiccatiSolveStats orientation_solves;
  long solver_failures = 0;  ///< Riccati failures of every subsystem (Controller::stats(); 0 when none)
  long solver_warm_starts = 0;
  long solver_fallbacks = 0;
  long longest_solver_failure_streak = 0;  ///< consecutive failed steps of one subsystem
  std::string last_solver_failure;
  TimeSeries series;  ///< runner log plus the derived columns
  RunCounters counters;
};

/// What a flight may change around its scenario (Monte Carlo campaigns);
/// the defaults fly the scenario as written.
struct FlightConditions {
  /// The flown plant's parameters; empty = the scenario's, which are also the
  /// controller's model. Set to fly a controller whose model is off.
  std::optional<quadrotor::QuadrotorParameters> plant_parameters;
  quadrotor::ActuatorLimits actuator_limits;  ///< disabled by default
  FlightEnvelope envelope;
  /// Replace the plant / the controller by a wrapper around it (a wind
  /// force, sensor noise); identity when empty.
  std::function<std::unique_ptr<quadrotor::QuadrotorPlant>(std::unique_ptr<quadrotor::QuadrotorPlant>)> wrap_plant;
  std::function<std::unique_ptr<control::Controller>(std::unique_ptr<control::Controller>)> wrap_controller;
};

/// Throws std::invalid_argument / UnknownNameError for unusable input
/// (validated scenarios do not).
[[nodiscard]] FlightOutcome fly(const Scenario& scenario, const std::string& controller_name,
                                const FlightConditions& conditions = {});

/// A flight that runs to its end but stops farther than this from the target
/// has diverged: its metrics are decided by how rounding differs between
/// builds (a chaotic flight: peak pitch 175 deg in one build, 82 in another),
/// so tables report it by its status and the order of magnitude of its
/// final error only.
inline constexpr double kDivergedPositionErrorMm = 1000.0;

[[nodiscard]] bool diverged(const FlightOutcome& flight);
/// The status cell of a table: "diverged" for a diverged flight, else the run status.
[[nodiscard]] std::string reported_status(const FlightOutcome& flight);
/// A metric's cell: `significant` digits, or "-" for a diverged flight.
[[nodiscard]] std::string reported_metric(const FlightOutcome& flight, double value, int significant);
/// The final position error's cell: `significant` digits, or for a diverged
/// flight its order of magnitude ("~1e+05").
[[nodiscard]] std::string reported_position_error(const FlightOutcome& flight, int significant);

/// The closed-loop options of a scenario (rates, tf, integrator, max step).
[[nodiscard]] ClosedLoopOptions closed_loop_options(const Scenario& scenario);

}  // namespace qsddre::experiments
