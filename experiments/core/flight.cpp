#include "experiments/core/flight.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "experiments/core/table.hpp"
#include "models/control/controller_registry.hpp"
#include "models/control/controller_stats.hpp"
#include "models/quadrotor/euler_plant.hpp"
#include "models/quadrotor/quaternion.hpp"
#include "models/quadrotor/quaternion_plant.hpp"
#include "models/quadrotor/state_layout.hpp"

namespace qsddre::experiments {
namespace {

constexpr double kDegrees = 180.0 / std::numbers::pi;

std::unique_ptr<quadrotor::QuadrotorPlant> make_plant(control::PlantKind kind, const Scenario& s,
                                                      const FlightConditions& c) {
  const quadrotor::QuadrotorParameters& parameters = c.plant_parameters ? *c.plant_parameters : s.controller.plant;
  std::unique_ptr<quadrotor::QuadrotorPlant> plant;
  if (kind == control::PlantKind::Quaternion)
    plant = std::make_unique<quadrotor::QuaternionPlant>(parameters, c.actuator_limits);
  else
    plant = std::make_unique<quadrotor::EulerPlant>(parameters, c.actuator_limits);
  return c.wrap_plant ? c.wrap_plant(std::move(plant)) : std::move(plant);
}

Eigen::VectorXd initial_state(const quadrotor::QuadrotorPlant& plant, const InitialState& init) {
  Eigen::VectorXd x = plant.rest_state(init.position_m, init.euler_rad);
  const bool quaternion = plant.kind() == control::PlantKind::Quaternion;
  x.segment<3>(quaternion ? quadrotor::quaternion_state::kVelocity : quadrotor::euler_state::kVelocity) =
      init.velocity_m_per_s;
  x.segment<3>(quaternion ? quadrotor::quaternion_state::kBodyRate : quadrotor::euler_state::kBodyRate) =
      init.body_rate_rad_per_s;
  return x;
}

}  // namespace

ClosedLoopOptions closed_loop_options(const Scenario& s) {
  ClosedLoopOptions o;
  o.final_time_s = s.final_time_s;
  o.control_rate_hz = s.control_rate_hz;
  o.log_rate_hz = s.log_rate_hz;
  o.integrator = s.integrator;
  o.integrator_options.max_step_s = s.integrator_max_step_s;
  o.renormalisation = QuaternionRenormalisation::EveryControlStep;
  return o;
}

FlightOutcome fly(const Scenario& s, const std::string& controller_name, const FlightConditions& conditions) {
  std::unique_ptr<control::Controller> controller =
      control::controller_registry().create(controller_name, s.controller);
  const control::Controller* core = controller.get();  // stats are read from the unwrapped controller
  if (conditions.wrap_controller) controller = conditions.wrap_controller(std::move(controller));
  auto plant = make_plant(controller->plant_kind(), s, conditions);
  ClosedLoopOptions options = closed_loop_options(s);
  options.envelope = conditions.envelope;
  ClosedLoopRunner runner(*plant, *controller, options);
  const Eigen::VectorXd x0 = initial_state(*plant, s.initial);

  const auto start = std::chrono::steady_clock::now();
  RunResult run = runner.run(x0, s.target);
  const auto stop = std::chrono::steady_clock::now();

  FlightOutcome out;
  out.controller = controller_name;
  out.plant = controller->plant_kind();
  out.status = run.status;
  out.message = run.message;
  out.stop_time_s = run.final_time_s;
  out.wall_time_s = std::chrono::duration<double>(stop - start).count();
  out.counters = run.counters;
  const control::ControllerStats stats = core->stats();
  if (const auto* t = stats.find("translation")) out.translation_solves = *t;
  if (const auto* o = stats.find("orientation")) out.orientation_solves = *o;
  out.solver_failures = stats.solver_failures();
  out.solver_warm_starts = stats.solver_warm_starts();
  out.solver_fallbacks = stats.solver_fallbacks();
  out.longest_solver_failure_streak = stats.longest_solver_failure_streak();
  out.last_solver_failure = stats.last_solver_failure;

  // Derived columns and the metric samples.
  const TimeSeries& log = run.series;
  std::vector<std::string> columns = log.columns();
  for (const char* c : {"roll_deg", "pitch_deg", "yaw_deg", "pitch_heading_deg", "qw", "qx", "qy", "qz", "body_x_x",
                        "body_x_y", "body_x_z", "body_z_x", "body_z_y", "body_z_z", "input_norm"})
    columns.emplace_back(c);
  out.series = TimeSeries(columns);
  const std::size_t rows = log.row_count();
  out.series.reserve_rows(rows);
  FlightSamples samples;
  samples.reserve(rows);
  const Eigen::Index n = plant->dimension();
  const std::size_t thrust_column = log.column_index("thrust_n");
  Eigen::VectorXd extended(static_cast<Eigen::Index>(columns.size()));
  for (std::size_t i = 0; i < rows; ++i) {
    const Eigen::VectorXd row = log.row(i);
    const Eigen::VectorXd x = row.segment(1, n);
    const quadrotor::Quaternion q = quadrotor::normalized_quaternion(plant->attitude_quaternion(x));
    const Eigen::Matrix3d rotation = quadrotor::rotation_matrix(q);
    const Eigen::Vector3d euler = plant->euler_rad(x);
    const double thrust = row(static_cast<Eigen::Index>(thrust_column));
    const Eigen::Vector3d torque = row.segment<3>(static_cast<Eigen::Index>(thrust_column) + 1);
    extended.head(row.size()) = row;
    extended.tail(15) << euler * kDegrees, heading_plane_pitch_rad(rotation, s.target.yaw_rad) * kDegrees, q,
        rotation.col(0), rotation.col(2), std::sqrt(thrust * thrust + torque.squaredNorm());
    out.series.append(extended);
    samples.push_back(row(0), plant->position_m(x), rotation, thrust, torque);
  }
  MetricsOptions metric_options;
  metric_options.heading_yaw_rad = s.target.yaw_rad;
  if (rows > 0) out.metrics = compute_metrics(samples, s.initial.position_m, s.target.position_m, metric_options);
  return out;
}

bool diverged(const FlightOutcome& f) {
  return f.status == RunStatus::Completed && !(f.metrics.position_error_mm <= kDivergedPositionErrorMm);
}

std::string reported_status(const FlightOutcome& f) {
  return diverged(f) ? "diverged" : std::string(to_string(f.status));
}

std::string reported_metric(const FlightOutcome& f, double value, int significant) {
  return diverged(f) ? "-" : Table::number(value, significant);
}

std::string reported_position_error(const FlightOutcome& f, int significant) {
  const double value = f.metrics.position_error_mm;
  if (!diverged(f) || !std::isfinite(value)) return Table::number(value, significant);
  char cell[32];
  std::snprintf(cell, sizeof cell, "~%.0e", std::pow(10.0, std::round(std::log10(value))));
  return cell;
}

}  // namespace qsddre::experiments
