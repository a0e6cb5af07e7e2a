#pragma once
// Scenarios are data (experiments/scenarios/*.json): plant parameters, initial
// state, target, final time, control and log rates, integrator, the
// controllers to fly and all their weights and gains, and the Cobra pitch
// override. load_scenario() validates everything before any work is done and
// throws InputError naming the JSON path of the offending key and the
// problem (missing key, wrong type, non-finite number, out-of-range value,
// unknown key, unknown controller / solver / integrator name).
//
// Format (every key required unless marked optional):
//   name, description (string)
//   plant: mass_kg, gravity_m_per_s2, drag_kg_per_s[3], inertia_kg_m2[3]
//   initial_state: position_m[3], euler_rad[3] (roll, pitch, yaw),
//                  velocity_m_per_s[3], body_rate_rad_per_s[3]
//   target: position_m[3], velocity_m_per_s[3], yaw_rad
//   tf_s, control_rate_hz, log_rate_hz, integrator, integrator_max_step_s
//   controllers: [names]
//   sddre: translation_solver, orientation_solver,
//          translation / orientation: {Q_diag[6], R_diag[3], F_diag[6]}
//   pd: kp_translation[3], kd_translation[3], kp_orientation[3], kd_orientation[3]
//   smc: lambda_translation[3], lambda_orientation[3], k_translation[3],
//        k_orientation[3], boundary_layer
//   pitch_override (optional): {start_s, end_s, pitch_rad}
//   variants (optional): [names of readings of the paper, readings.hpp]

#include <Eigen/Core>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "experiments/core/input_error.hpp"
#include "models/control/controller.hpp"
#include "models/control/controller_options.hpp"
#include "solvers/riccati/solver_options.hpp"

namespace qsddre::experiments {

class JsonNode;

struct InitialState {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d euler_rad = Eigen::Vector3d::Zero();  ///< roll, pitch, yaw
  Eigen::Vector3d velocity_m_per_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d body_rate_rad_per_s = Eigen::Vector3d::Zero();
};

struct Scenario {
  std::string name;
  std::string description;
  /// The controllers' options: the plant model, the pitch override, PD and
  /// SMC gains, SDDRE options (weights, solvers; its final_time_s equals
  /// final_time_s below).
  control::ControllerOptions controller;
  InitialState initial;
  control::Reference target;
  double final_time_s = 10.0;
  double control_rate_hz = 1000.0;
  double log_rate_hz = 100.0;
  std::string integrator = "rk4";
  double integrator_max_step_s = 1e-3;
  std::vector<std::string> controllers;
  std::vector<std::string> variants;  ///< readings applied to `controller` (readings.hpp)
  /// The SDDRE solvers' options as KEY, VALUE text: the file's
  /// "sddre/solver_options", then --solver-option; applied to
  /// controller.solver_options after checking the solvers declare them.
  std::vector<riccati::SolverOptionSetting> solver_option_settings;
};

/// Parses and validates a scenario; source names the file in error messages.
[[nodiscard]] Scenario parse_scenario(std::string_view json_text, std::string_view source);

/// Reads and validates a scenario file (InputError if unreadable or invalid).
[[nodiscard]] Scenario load_scenario(const std::filesystem::path& path);

/// Checks the names a command line may override (controllers, solvers,
/// integrator) against the registries; throws InputError naming `what`.
void validate_names(const Scenario& scenario, std::string_view source);

/// The object `key` of `node` ({"KEY": number or string, ...}, a
/// "solver_options" object of a scenario or a campaign) as KEY, VALUE text;
/// fails naming the JSON path when it is not an object or a value is neither.
[[nodiscard]] std::vector<riccati::SolverOptionSetting> read_solver_option_settings(const JsonNode& node,
                                                                                    std::string_view key);

/// Applies scenario.solver_option_settings to scenario.controller.sddre.solver_options
/// after checking that both SDDRE solvers declare each key; InputError
/// ("<where>: solver option k=v: ...") otherwise.
void apply_solver_option_settings(Scenario& scenario, std::string_view where);

/// The scenario files: <prefix>/share/qsddre/scenarios when this program is
/// an installed one (<prefix>/bin/<program>), else the source tree's
/// experiments/scenarios.
[[nodiscard]] std::filesystem::path builtin_scenario_directory();

/// <prefix>/share/qsddre/<name> when the running program is <prefix>/bin/<program>
/// of an installed package and that directory exists; `source_tree_directory` otherwise.
[[nodiscard]] std::filesystem::path installed_data_directory(std::string_view name,
                                                             const std::filesystem::path& source_tree_directory);

}  // namespace qsddre::experiments
