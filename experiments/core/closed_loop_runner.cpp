#include "experiments/core/closed_loop_runner.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace qsddre::experiments {

std::string_view to_string(RunStatus status) {
  switch (status) {
    case RunStatus::Completed:
      return "completed";
    case RunStatus::NonFiniteState:
      return "non-finite-state";
    case RunStatus::NonFiniteCommand:
      return "non-finite-command";
    case RunStatus::IntegratorFailure:
      return "integrator-failure";
    case RunStatus::EulerSingularity:
      return "euler-singularity";
    case RunStatus::GroundCrash:
      return "ground-crash";
    case RunStatus::EnvelopeExit:
      return "envelope-exit";
    case RunStatus::SolverFailureLimit:
      return "solver-failure-limit";
  }
  return "unknown";
}

std::string_view to_string(QuaternionRenormalisation policy) {
  switch (policy) {
    case QuaternionRenormalisation::None:
      return "none";
    case QuaternionRenormalisation::EveryControlStep:
      return "every-control-step";
  }
  return "unknown";
}

namespace {

void require(bool condition, const std::string& message) {
  if (!condition) throw std::invalid_argument("ClosedLoopRunner: " + message);
}

struct Verdict {
  RunStatus status = RunStatus::Completed;
  std::string message;
  [[nodiscard]] bool stop() const { return status != RunStatus::Completed; }
};

Verdict stop(RunStatus status, const std::string& what, double t_s) {
  return Verdict{status, what + " at t = " + std::to_string(t_s) + " s"};
}

std::string exceeds(const char* quantity, double value, const char* unit, double bound) {
  std::ostringstream os;
  os << quantity << " " << value << " " << unit << " > " << bound << " " << unit;
  return os.str();
}

// Step 1 of the loop: finite, representable, inside the envelope. Builds a
// message (and allocates) only when it reports.
Verdict check_state(const quadrotor::QuadrotorPlant& plant, const FlightEnvelope& envelope, const Eigen::VectorXd& x,
                    double t_s) {
  if (!x.allFinite()) return stop(RunStatus::NonFiniteState, "state has a non-finite entry", t_s);
  if (auto error = plant.representation_error(x)) return stop(RunStatus::EulerSingularity, *error, t_s);
  const Eigen::Vector3d position = plant.position_m(x);
  if (position(2) < envelope.ground_z_m) {
    std::ostringstream os;
    os << "z = " << position(2) << " m below the ground plane z = " << envelope.ground_z_m << " m";
    return stop(RunStatus::GroundCrash, os.str(), t_s);
  }
  if (const double radius = position.norm(); radius > envelope.max_position_radius_m)
    return stop(RunStatus::EnvelopeExit, exceeds("position radius", radius, "m", envelope.max_position_radius_m), t_s);
  if (const double speed = plant.velocity_m_per_s(x).norm(); speed > envelope.max_speed_m_per_s)
    return stop(RunStatus::EnvelopeExit, exceeds("speed", speed, "m/s", envelope.max_speed_m_per_s), t_s);
  if (const double rate = plant.body_rate_rad_per_s(x).cwiseAbs().maxCoeff(); rate > envelope.max_body_rate_rad_per_s)
    return stop(RunStatus::EnvelopeExit, exceeds("body rate", rate, "rad/s", envelope.max_body_rate_rad_per_s), t_s);
  return {};
}

TimeSeries make_series(const quadrotor::QuadrotorPlant& plant, const control::Controller& controller) {
  std::vector<std::string> columns{"t_s"};
  for (auto& name : plant.state_names()) columns.push_back(std::move(name));
  for (const char* name : {"thrust_n", "torque_x_nm", "torque_y_nm", "torque_z_nm"}) columns.emplace_back(name);
  for (auto& name : controller.diagnostic_names()) columns.push_back(std::move(name));
  for (const char* name : {"thrust_saturated", "torque_x_saturated", "torque_y_saturated", "torque_z_saturated"})
    columns.emplace_back(name);
  return TimeSeries(std::move(columns));
}

}  // namespace

ClosedLoopRunner::ClosedLoopRunner(quadrotor::QuadrotorPlant& plant, control::Controller& controller,
                                   ClosedLoopOptions options)
    : plant_(plant), controller_(controller), options_(std::move(options)) {
  require(controller.plant_kind() == plant.kind(), "controller '" + std::string(controller.name()) +
                                                       "' is written for the other plant than '" +
                                                       std::string(plant.name()) + "'");
  require(std::isfinite(options_.final_time_s) && options_.final_time_s >= 0.0, "final_time_s must be finite, >= 0");
  require(std::isfinite(options_.control_rate_hz) && options_.control_rate_hz > 0.0,
          "control_rate_hz must be finite, > 0");
  require(std::isfinite(options_.log_rate_hz) && options_.log_rate_hz > 0.0, "log_rate_hz must be finite, > 0");
  integrator_ = ode::integrator_registry().create(options_.integrator, options_.integrator_options);
}

RunResult ClosedLoopRunner::run(const Eigen::VectorXd& initial_state, const control::Reference& reference) {
  require(initial_state.size() == plant_.dimension(), "initial state has " + std::to_string(initial_state.size()) +
                                                          " entries, plant '" + std::string(plant_.name()) + "' has " +
                                                          std::to_string(plant_.dimension()));
  const double dt_s = 1.0 / options_.control_rate_hz;
  const long steps = std::lround(options_.final_time_s * options_.control_rate_hz);
  const long log_every = std::max(1L, std::lround(options_.control_rate_hz / options_.log_rate_hz));
  const bool renormalise = options_.renormalisation == QuaternionRenormalisation::EveryControlStep;

  RunResult result;
  result.series = make_series(plant_, controller_);
  result.series.reserve_rows(static_cast<std::size_t>(steps / log_every + 2));
  const Eigen::Index state_size = plant_.dimension();
  const Eigen::Index diagnostic_count = static_cast<Eigen::Index>(controller_.diagnostic_names().size());
  Eigen::VectorXd x = initial_state;
  Eigen::VectorXd last_good = initial_state;
  Eigen::VectorXd diagnostics = Eigen::VectorXd::Zero(diagnostic_count);
  Eigen::VectorXd row(static_cast<Eigen::Index>(result.series.columns().size()));
  controller_.reset();

  double t_s = 0.0;
  for (long k = 0;; ++k) {
    t_s = static_cast<double>(k) * dt_s;
    if (Verdict verdict = check_state(plant_, options_.envelope, x, t_s); verdict.stop()) {
      result.status = verdict.status;
      result.message = std::move(verdict.message);
      break;
    }
    control::ControlCommand command = controller_.compute(t_s, x, reference, diagnostics);
    if (!std::isfinite(command.thrust_n) || !command.torque_nm.allFinite()) {
      result.status = RunStatus::NonFiniteCommand;
      std::ostringstream os;
      os << "controller '" << controller_.name() << "' returned thrust " << command.thrust_n << " N, torque ["
         << command.torque_nm.transpose() << "] N m at t = " << t_s << " s";
      result.message = os.str();
      break;
    }
    if (const std::string_view limit = controller_.solver_failure_limit_message(); !limit.empty()) {
      result.status = RunStatus::SolverFailureLimit;
      result.message = "controller '" + std::string(controller_.name()) + "': " + std::string(limit) +
                       " (at t = " + std::to_string(t_s) + " s)";
      break;
    }
    const quadrotor::SaturationFlags flags = plant_.saturate(command);
    if (flags.any()) ++result.counters.saturated_steps;
    result.counters.thrust_saturations += flags.thrust;
    result.counters.torque_saturations += flags.torque_x + flags.torque_y + flags.torque_z;

    if (k % log_every == 0 || k == steps) {
      row(0) = t_s;
      row.segment(1, state_size) = x;
      row.segment(1 + state_size, 4) << command.thrust_n, command.torque_nm;
      row.segment(5 + state_size, diagnostic_count) = diagnostics;
      row.tail(4) << flags.thrust, flags.torque_x, flags.torque_y, flags.torque_z;
      result.series.append(row);
    }
    if (k == steps) break;

    plant_.hold_input(command);
    plant_.clear_singular_rhs_evaluated();
    last_good = x;
    const double t_next_s = static_cast<double>(k + 1) * dt_s;
    const ode::IntegrationResult step = integrator_->integrate(plant_, t_s, t_next_s, x);
    ++result.counters.control_steps;
    ode::IntegratorStats& totals = result.counters.integrator_totals;
    totals.steps += step.stats.steps;
    totals.rhs_evaluations += step.stats.rhs_evaluations;
    totals.error_test_failures += step.stats.error_test_failures;
    totals.jacobian_evaluations += step.stats.jacobian_evaluations;
    totals.nonlinear_iterations += step.stats.nonlinear_iterations;
    if (plant_.singular_rhs_evaluated()) {
      // The integrator probed a state the Euler angles cannot represent: its
      // result is not trustworthy; report from the last good state.
      result.status = RunStatus::EulerSingularity;
      result.message =
          "Euler-angle singularity: rhs evaluated at |cos(pitch)| < threshold between t = " + std::to_string(t_s) +
          " s and " + std::to_string(t_next_s) + " s";
      x = last_good;
      break;
    }
    if (!step.ok()) {
      result.status = step.status == ode::IntegratorStatus::NonFiniteState ? RunStatus::NonFiniteState
                                                                           : RunStatus::IntegratorFailure;
      result.message = "integrator '" + std::string(integrator_->name()) + "' failed (" +
                       std::string(ode::to_string(step.status)) + ") between t = " + std::to_string(t_s) + " s and " +
                       std::to_string(t_next_s) + " s: " + step.message;
      x = last_good;
      break;
    }
    if (renormalise) plant_.renormalise(x);
  }
  result.final_time_s = t_s;
  result.final_state = x;
  return result;
}

}  // namespace qsddre::experiments
