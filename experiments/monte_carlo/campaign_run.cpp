#include "experiments/monte_carlo/campaign_run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace qsddre::experiments {
namespace {

constexpr double kDegrees = 180.0 / std::numbers::pi;

Eigen::Vector3d symmetric_uniform(Rng& rng, const Eigen::Vector3d& half_width) {
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) v(i) = rng.uniform(-half_width(i), half_width(i));
  return v;
}

double uniform(Rng& rng, const UniformRange& r) {
  return rng.uniform(r.lo, r.hi);
}

/// Angle between the body z axis and world z: acos(R33), R33 = 1 - 2 (x^2 + y^2).
double tilt_deg(const quadrotor::Quaternion& q) {
  const quadrotor::Quaternion u = q.normalized();
  return std::acos(std::clamp(1.0 - 2.0 * (u(1) * u(1) + u(2) * u(2)), -1.0, 1.0)) * kDegrees;
}

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> cells;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= line.size(); ++i) {
    if (i == line.size() || line[i] == ',') {
      cells.push_back(line.substr(start, i - start));
      start = i + 1;
    }
  }
  return cells;
}

bool parse_double(std::string_view s, double& out) {
  if (s.empty()) return false;
  const std::string text(s);
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size();
}

bool parse_long(std::string_view s, long& out) {
  if (s.empty()) return false;
  const std::string text(s);
  char* end = nullptr;
  out = std::strtol(text.c_str(), &end, 10);
  return end == text.c_str() + text.size();
}

}  // namespace

CaseConditions sample_case(const Campaign& c, long index) {
  if (index < 0 || index >= c.runs)
    throw std::out_of_range("case " + std::to_string(index) + " is outside [0, " + std::to_string(c.runs) + ")");
  const CampaignDistributions& d = c.distributions;
  Rng rng(stream_seed(c.seed, static_cast<std::uint64_t>(index), RandomStream::Conditions));
  CaseConditions k;  // drawn in a fixed order: the sequence is part of the format
  k.index = index;
  k.initial = c.scenario.initial;
  k.initial.position_m += symmetric_uniform(rng, d.position_offset_m);
  k.initial.velocity_m_per_s += symmetric_uniform(rng, d.velocity_m_per_s);
  k.initial.body_rate_rad_per_s += symmetric_uniform(rng, d.body_rate_rad_per_s);
  k.initial_attitude = quadrotor::quaternion_from_euler(k.initial.euler_rad);
  if (d.uniform_attitude) {
    k.initial_attitude = uniform_rotation(rng);
    k.initial.euler_rad = quadrotor::euler_from_quaternion(k.initial_attitude);  // ZYX of the same rotation
  }
  const quadrotor::QuadrotorParameters& plant = c.scenario.controller.plant;
  k.controller_model = plant;
  k.controller_model.mass_kg = plant.mass_kg * (1.0 + rng.uniform(-d.mass_fraction, d.mass_fraction));
  for (int i = 0; i < 3; ++i)
    k.controller_model.inertia_kg_m2(i) =
        plant.inertia_kg_m2(i) * (1.0 + rng.uniform(-d.inertia_fraction, d.inertia_fraction));
  const double heading = rng.uniform(0.0, 2.0 * std::numbers::pi);
  k.gust.direction = Eigen::Vector3d(std::cos(heading), std::sin(heading), 0.0);
  k.gust.peak_force_n = uniform(rng, d.gust_peak_force_n);
  k.gust.start_s = uniform(rng, d.gust_start_s);
  k.gust.duration_s = uniform(rng, d.gust_duration_s);
  k.noise_seed = stream_seed(c.seed, static_cast<std::uint64_t>(index), RandomStream::MeasurementNoise);
  return k;
}

std::string run_csv_header() {
  return "case,controller,status,success,final_error_m,energy,peak_tilt_deg,initial_tilt_deg,solver_failures,"
         "longest_failure_streak,saturated_steps,stop_time_s,mass_model_error,gust_peak_force_n";
}

std::string format_run(const RunRecord& r) {
  return std::to_string(r.case_index) + "," + r.controller + "," + r.status + "," + (r.success ? "1" : "0") + "," +
         number(r.final_error_m) + "," + number(r.energy) + "," + number(r.peak_tilt_deg) + "," +
         number(r.initial_tilt_deg) + "," + std::to_string(r.solver_failures) + "," +
         std::to_string(r.longest_failure_streak) + "," + std::to_string(r.saturated_steps) + "," +
         number(r.stop_time_s) + "," + number(r.mass_model_error) + "," + number(r.gust_peak_force_n);
}

std::optional<RunRecord> parse_run(std::string_view line) {
  const std::vector<std::string_view> cells = split(line);
  if (cells.size() != 14) return std::nullopt;
  RunRecord r;
  long success = 0;
  r.controller = std::string(cells[1]);
  r.status = std::string(cells[2]);
  const bool ok = parse_long(cells[0], r.case_index) && !r.controller.empty() && !r.status.empty() &&
                  parse_long(cells[3], success) && (success == 0 || success == 1) &&
                  parse_double(cells[4], r.final_error_m) && parse_double(cells[5], r.energy) &&
                  parse_double(cells[6], r.peak_tilt_deg) && parse_double(cells[7], r.initial_tilt_deg) &&
                  parse_long(cells[8], r.solver_failures) && parse_long(cells[9], r.longest_failure_streak) &&
                  parse_long(cells[10], r.saturated_steps) && parse_double(cells[11], r.stop_time_s) &&
                  parse_double(cells[12], r.mass_model_error) && parse_double(cells[13], r.gust_peak_force_n);
  if (!ok) return std::nullopt;
  r.success = success == 1;
  return r;
}

RunRecord fly_case(const Campaign& c, long index, std::size_t controller, FlightOutcome* outcome) {
  const CampaignController& entry = c.controllers.at(controller);
  const CaseConditions k = sample_case(c, index);
  Scenario s = c.scenario;
  s.initial = k.initial;
  s.controller.plant = k.controller_model;  // the controller's (mismatched) model
  s.controller.sddre.max_consecutive_solver_failures = c.max_consecutive_solver_failures;
  if (!entry.solver.empty())
    s.controller.sddre.translation_solver = s.controller.sddre.orientation_solver = entry.solver;

  FlightConditions conditions;
  conditions.plant_parameters = c.scenario.controller.plant;  // the true plant
  conditions.actuator_limits = c.actuator_limits;
  conditions.envelope = c.envelope;
  if (k.gust.peak_force_n > 0.0)
    conditions.wrap_plant = [&k](std::unique_ptr<quadrotor::QuadrotorPlant> p) {
      return with_gust(std::move(p), k.gust);
    };
  const CampaignDistributions& d = c.distributions;
  const MeasurementNoise noise{d.noise_position_m, d.noise_velocity_m_per_s, d.noise_attitude_rad,
                               d.noise_body_rate_rad_per_s};
  if (noise.any())
    conditions.wrap_controller = [&](std::unique_ptr<control::Controller> ctl) {
      return with_measurement_noise(std::move(ctl), noise, k.noise_seed);
    };
  FlightOutcome f = fly(s, entry.controller, conditions);

  RunRecord r;
  r.case_index = index;
  r.controller = entry.label;
  r.status = std::string(to_string(f.status));
  r.final_error_m = 1e-3 * f.metrics.position_error_mm;
  r.success = f.status == RunStatus::Completed && r.final_error_m <= c.success_radius_m;
  r.energy = f.metrics.energy;
  double min_body_z_z = 1.0;
  if (f.series.row_count() > 0)
    for (const double z : f.series.column("body_z_z")) min_body_z_z = std::min(min_body_z_z, z);
  r.peak_tilt_deg = std::acos(std::clamp(min_body_z_z, -1.0, 1.0)) * kDegrees;
  r.initial_tilt_deg = tilt_deg(k.initial_attitude);
  r.solver_failures = f.solver_failures;
  r.longest_failure_streak = f.longest_solver_failure_streak;
  r.saturated_steps = f.counters.saturated_steps;
  r.stop_time_s = f.stop_time_s;
  r.mass_model_error = k.controller_model.mass_kg / c.scenario.controller.plant.mass_kg - 1.0;
  r.gust_peak_force_n = k.gust.peak_force_n;
  if (outcome) *outcome = std::move(f);
  return r;
}

}  // namespace qsddre::experiments
