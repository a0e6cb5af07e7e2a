#pragma once
// A Monte Carlo campaign: a base scenario plus distributions of
// what varies from run to run, read from a JSON file
// (experiments/campaigns/standard.json is the documented default; format in
// experiments/campaigns/README.md). parse_campaign() validates every key
// before any work starts and throws InputError naming the JSON path of
// the offending key (missing, wrong type, non-finite, out of range, unknown
// key or name).
//
// Keys (all required unless marked optional; [lo, hi] = uniform range):
//   name, description, seed (integer >= 0), runs (cases, >= 1)
//   scenario: a file name (resolved beside the campaign file, then in
//             experiments/scenarios) or an inline scenario object
//   controllers: [names]; sddre_solvers: [solver names] -- every "sddre"
//             entry flies once per solver, labelled sddre/<solver>
//   success_radius_m: a run succeeds when it completes (no ground crash, no
//             non-finite state, no other stop) within this distance of the
//             target at tf
//   max_consecutive_solver_failures (integer >= 0)
//   solver_options (optional): {"KEY": value} for the flown SDDRE solvers
//             (solvers/riccati/solver_options.hpp), each declared by every
//             sddre/<solver> the campaign flies; on top of the scenario's
//   envelope: ground_z_m, max_position_radius_m, max_speed_m_per_s,
//             max_body_rate_rad_per_s
//   initial_state: position_offset_m[3], velocity_m_per_s[3],
//             body_rate_rad_per_s[3] (each axis uniform in [-a, a], around
//             the scenario's), attitude: "uniform-so3" | "scenario"
//   model_mismatch: mass_fraction, inertia_fraction (the controller's
//             model = plant * (1 + u), u uniform in [-f, f], per inertia axis)
//   actuator_limits (optional; off when absent): max_thrust_to_weight
//             (thrust in [0, ratio * m g]), max_torque_nm[3]
//   wind_gust: peak_force_n [lo, hi], start_s [lo, hi], duration_s [lo, hi];
//             a horizontal 1 - cos gust of uniform direction
//   measurement_noise: position_m, velocity_m_per_s, attitude_rad,
//             body_rate_rad_per_s (standard deviations of white Gaussian
//             noise on the state the controller sees, every control step)

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "experiments/core/closed_loop_runner.hpp"
#include "experiments/core/scenario.hpp"
#include "models/quadrotor/actuator_limits.hpp"

namespace qsddre::experiments {

/// One flown controller configuration of a campaign.
struct CampaignController {
  std::string label;       ///< "sddre/lyapunov-negative", "sdre", "pd", ...
  std::string controller;  ///< registered controller name
  std::string solver;      ///< both SDDRE subsystems' solver; empty = the scenario's
};

struct UniformRange {
  double lo = 0.0;
  double hi = 0.0;
};

struct CampaignDistributions {
  Eigen::Vector3d position_offset_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_m_per_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d body_rate_rad_per_s = Eigen::Vector3d::Zero();
  bool uniform_attitude = false;  ///< "uniform-so3"; false = the scenario's attitude
  double mass_fraction = 0.0;
  double inertia_fraction = 0.0;
  UniformRange gust_peak_force_n;
  UniformRange gust_start_s;
  UniformRange gust_duration_s;
  double noise_position_m = 0.0;
  double noise_velocity_m_per_s = 0.0;
  double noise_attitude_rad = 0.0;
  double noise_body_rate_rad_per_s = 0.0;
};

struct Campaign {
  std::string name;
  std::string description;
  std::uint64_t seed = 0;
  long runs = 1;
  Scenario scenario;
  std::vector<CampaignController> controllers;
  double success_radius_m = 0.1;
  long max_consecutive_solver_failures = 0;
  FlightEnvelope envelope;
  quadrotor::ActuatorLimits actuator_limits;  ///< max_thrust_n already in N
  CampaignDistributions distributions;
  /// The campaign as run, canonical JSON (scenario inlined, overrides
  /// applied): equal texts mean the same campaign (resume and merge check it).
  std::string resolved_json;
};

/// Command-line changes applied before validation (they become part of
/// resolved_json).
struct CampaignOverrides {
  long runs = 0;       ///< 0 = the file's
  bool quick = false;  ///< 250 Hz control, 50 Hz log: a quarter of the work (CI)
  double tf_s = 0.0;   ///< 0 = the scenario's
  /// Labels to fly ("sddre/<solver>", "sddre" = every sddre_solvers entry,
  /// "sdre", "pd", "smc"), in this order; empty = the file's list. Unknown
  /// names are an InputError naming --controller.
  std::vector<std::string> controllers;
  /// --solver-option KEY=VALUE texts: set in the campaign's solver_options
  /// (after the file's), so they are part of resolved_json.
  std::vector<std::string> solver_options;
};

/// source names the file in messages; directory resolves a scenario file name.
[[nodiscard]] Campaign parse_campaign(std::string_view json_text, std::string_view source,
                                      const std::filesystem::path& directory, const CampaignOverrides& overrides = {});
[[nodiscard]] Campaign load_campaign(const std::filesystem::path& path, const CampaignOverrides& overrides = {});

/// <prefix>/share/qsddre/campaigns for an installed program, else experiments/campaigns in the source tree.
[[nodiscard]] std::filesystem::path builtin_campaign_directory();

}  // namespace qsddre::experiments
