#include "experiments/monte_carlo/campaign.hpp"

#include <algorithm>
#include <climits>
#include <fstream>
#include <set>
#include <sstream>

#include "experiments/core/json_node.hpp"
#include "models/control/controller_registry.hpp"
#include "solvers/riccati/finite_horizon/finite_horizon_riccati_solver.hpp"
#include "solvers/riccati/solver_options.hpp"
#include "solvers/riccati/solver_registry.hpp"

#ifndef QSDDRE_CAMPAIGN_DIR
#define QSDDRE_CAMPAIGN_DIR "experiments/campaigns"
#endif

namespace qsddre::experiments {
namespace {

using nlohmann::json;

std::string read_text(const std::filesystem::path& path, std::string_view what) {
  if (std::filesystem::is_directory(path))
    throw InputError(std::string(what) + " " + path.string() + ": is a directory");
  std::ifstream in(path);
  if (!in) throw InputError(std::string(what) + " " + path.string() + ": cannot be read");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The "scenario" value as an object: a file name is read and inlined.
json resolved_scenario(const JsonNode& top, std::string_view source, const std::filesystem::path& directory) {
  const json& value = top.raw("scenario");
  if (value.is_object()) return value;
  const std::string name = top.string("scenario");  // fails naming /scenario unless a string
  std::filesystem::path path = directory / name;
  if (!std::filesystem::exists(path)) path = builtin_scenario_directory() / name;
  if (!std::filesystem::exists(path))
    top.fail("/scenario", "scenario file \"" + name + "\" found neither beside " + std::string(source) + " nor in " +
                              builtin_scenario_directory().string());
  return parse_json_document(read_text(path, "scenario"), path.string(), "scenario");
}

UniformRange range(const JsonNode& n, std::string_view key, double min_lo) {
  const Eigen::Vector2d v = n.vector<2>(key);
  if (v(0) < min_lo)
    n.fail(n.child(key) + "/0", "must be >= " + JsonNode::format(min_lo) + ", got " + JsonNode::format(v(0)));
  if (v(1) < v(0))
    n.fail(n.child(key) + "/1",
           "must be >= the lower bound " + JsonNode::format(v(0)) + ", got " + JsonNode::format(v(1)));
  return {v(0), v(1)};
}

void read_controllers(const JsonNode& top, Campaign& c) {
  const std::vector<std::string> names = top.strings("controllers");
  const std::vector<std::string> solvers = top.strings("sddre_solvers");
  const auto& controllers = control::controller_registry();
  const auto& solver_registry = riccati::riccati_solver_registry();
  for (std::size_t i = 0; i < solvers.size(); ++i)
    if (!solver_registry.contains(solvers[i]))
      top.fail("/sddre_solvers/" + std::to_string(i), solver_registry.unknown_name_message(solvers[i]));
  std::set<std::string> labels;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (!controllers.contains(names[i]))
      top.fail("/controllers/" + std::to_string(i), controllers.unknown_name_message(names[i]));
    if (names[i] == "sddre") {
      for (const auto& solver : solvers) c.controllers.push_back({"sddre/" + solver, names[i], solver});
    } else {
      c.controllers.push_back({names[i], names[i], ""});
    }
  }
  for (const auto& entry : c.controllers)
    if (!labels.insert(entry.label).second) top.fail("/controllers", "\"" + entry.label + "\" is listed twice");
}

// The campaign's solver_options, checked against every SDDRE solver it flies
// and applied on top of the scenario's (each flight copies c.scenario).
void read_solver_options(const JsonNode& top, Campaign& c) {
  const std::vector<riccati::SolverOptionSetting> settings = read_solver_option_settings(top, "solver_options");
  std::vector<std::string> solvers;
  for (const auto& entry : c.controllers)
    if (!entry.solver.empty()) solvers.push_back(entry.solver);
  if (solvers.empty() && !settings.empty())
    top.fail("/solver_options", "the campaign flies no sddre/<solver> to take solver options");
  try {
    riccati::apply_solver_options(c.scenario.controller.sddre.solver_options, settings, solvers);
  } catch (const std::invalid_argument& e) {
    top.fail("/solver_options", e.what());
  }
}

void read_distributions(const JsonNode& top, Campaign& c) {
  CampaignDistributions& d = c.distributions;
  const JsonNode init = top.object("initial_state");
  init.allow_only({"position_offset_m", "velocity_m_per_s", "body_rate_rad_per_s", "attitude"});
  d.position_offset_m = init.non_negative_vector<3>("position_offset_m");
  d.velocity_m_per_s = init.non_negative_vector<3>("velocity_m_per_s");
  d.body_rate_rad_per_s = init.non_negative_vector<3>("body_rate_rad_per_s");
  const std::string attitude = init.string("attitude");
  if (attitude != "uniform-so3" && attitude != "scenario")
    init.fail(init.child("attitude"),
              "unknown attitude distribution \"" + attitude + "\"; valid choices: scenario, uniform-so3");
  d.uniform_attitude = attitude == "uniform-so3";

  const JsonNode mismatch = top.object("model_mismatch");
  mismatch.allow_only({"mass_fraction", "inertia_fraction"});
  d.mass_fraction = mismatch.in_range("mass_fraction", 0.0, 0.9);  // a model mass must stay > 0
  d.inertia_fraction = mismatch.in_range("inertia_fraction", 0.0, 0.9);

  const JsonNode gust = top.object("wind_gust");
  gust.allow_only({"peak_force_n", "start_s", "duration_s"});
  d.gust_peak_force_n = range(gust, "peak_force_n", 0.0);
  d.gust_start_s = range(gust, "start_s", 0.0);
  d.gust_duration_s = range(gust, "duration_s", 0.0);
  if (!(d.gust_duration_s.lo > 0.0)) gust.fail(gust.child("duration_s") + "/0", "must be > 0");

  const JsonNode noise = top.object("measurement_noise");
  noise.allow_only({"position_m", "velocity_m_per_s", "attitude_rad", "body_rate_rad_per_s"});
  d.noise_position_m = noise.non_negative("position_m");
  d.noise_velocity_m_per_s = noise.non_negative("velocity_m_per_s");
  d.noise_attitude_rad = noise.non_negative("attitude_rad");
  d.noise_body_rate_rad_per_s = noise.non_negative("body_rate_rad_per_s");
}

/// Rewrites "controllers" / "sddre_solvers" to fly only the given labels.
void select_controllers(json& root, const std::vector<std::string>& labels) {
  const auto& controllers = control::controller_registry();
  const auto& solvers = riccati::riccati_solver_registry();
  json names = json::array();
  json sddre_solvers = json::array();
  bool all_sddre_solvers = false;
  for (auto label = labels.begin(); label != labels.end(); ++label)
    if (std::find(labels.begin(), label, *label) != label) throw InputError("--controller " + *label + ": given twice");
  for (const auto& label : labels) {
    const bool sddre = label == "sddre" || label.rfind("sddre/", 0) == 0;
    if (sddre && std::find(names.begin(), names.end(), "sddre") == names.end()) names.push_back("sddre");
    if (label == "sddre") {
      all_sddre_solvers = true;
    } else if (sddre) {
      const std::string solver = label.substr(6);
      if (!solvers.contains(solver))
        throw InputError("--controller " + label + ": " + solvers.unknown_name_message(solver));
      sddre_solvers.push_back(solver);
    } else if (!controllers.contains(label)) {
      throw InputError("--controller: " + controllers.unknown_name_message(label) +
                       " (sddre as sddre/<solver> for one solver)");
    } else {
      names.push_back(label);
    }
  }
  root["controllers"] = names;
  if (!all_sddre_solvers && !sddre_solvers.empty()) root["sddre_solvers"] = sddre_solvers;
}

}  // namespace

Campaign parse_campaign(std::string_view json_text, std::string_view source, const std::filesystem::path& directory,
                        const CampaignOverrides& overrides) {
  json root = parse_json_document(json_text, source, "campaign");
  {
    const JsonNode top(root, "", source, "campaign");
    top.allow_only({"name", "description", "seed", "runs", "scenario", "controllers", "sddre_solvers",
                    "success_radius_m", "max_consecutive_solver_failures", "solver_options", "envelope",
                    "initial_state", "model_mismatch", "actuator_limits", "wind_gust", "measurement_noise"});
    json scenario = resolved_scenario(top, source, directory);
    if (overrides.quick && scenario.is_object()) {
      scenario["control_rate_hz"] = 250.0;
      scenario["log_rate_hz"] = 50.0;
    }
    if (overrides.tf_s > 0.0 && scenario.is_object()) scenario["tf_s"] = overrides.tf_s;
    root["scenario"] = std::move(scenario);
    if (overrides.runs > 0) root["runs"] = overrides.runs;
    if (!overrides.controllers.empty()) select_controllers(root, overrides.controllers);
    if (!overrides.solver_options.empty()) {
      if (!root.contains("solver_options")) root["solver_options"] = json::object();
      if (!root["solver_options"].is_object()) top.fail("/solver_options", "must be an object {\"key\": value}");
      for (const auto& text : overrides.solver_options) {
        riccati::SolverOptionSetting setting;
        try {
          setting = riccati::parse_solver_option(text);
        } catch (const std::invalid_argument& e) {
          throw InputError(std::string("--solver-option: ") + e.what());
        }
        root["solver_options"][setting.first] = setting.second;
      }
    }
  }
  const JsonNode top(root, "", source, "campaign");
  Campaign c;
  c.name = top.string("name");
  c.description = top.string("description");
  c.seed = static_cast<std::uint64_t>(top.integer("seed", 0, LLONG_MAX));
  c.runs = static_cast<long>(top.integer("runs", 1, 100'000'000));
  c.scenario = parse_scenario(root["scenario"].dump(), std::string(source) + " (key /scenario)");
  read_controllers(top, c);
  if (top.has("solver_options")) read_solver_options(top, c);
  c.success_radius_m = top.positive("success_radius_m");
  c.max_consecutive_solver_failures = static_cast<long>(top.integer("max_consecutive_solver_failures", 0, LONG_MAX));

  const JsonNode envelope = top.object("envelope");
  envelope.allow_only({"ground_z_m", "max_position_radius_m", "max_speed_m_per_s", "max_body_rate_rad_per_s"});
  c.envelope.ground_z_m = envelope.number("ground_z_m");
  c.envelope.max_position_radius_m = envelope.positive("max_position_radius_m");
  c.envelope.max_speed_m_per_s = envelope.positive("max_speed_m_per_s");
  c.envelope.max_body_rate_rad_per_s = envelope.positive("max_body_rate_rad_per_s");

  if (top.has("actuator_limits")) {
    const JsonNode limits = top.object("actuator_limits");
    limits.allow_only({"max_thrust_to_weight", "max_torque_nm"});
    c.actuator_limits.enabled = true;
    c.actuator_limits.min_thrust_n = 0.0;
    c.actuator_limits.max_thrust_n =
        limits.positive("max_thrust_to_weight") * c.scenario.controller.plant.hover_thrust_n();
    c.actuator_limits.max_torque_nm = limits.positive_vector<3>("max_torque_nm");
  }
  read_distributions(top, c);
  c.resolved_json = root.dump(2) + "\n";
  return c;
}

Campaign load_campaign(const std::filesystem::path& path, const CampaignOverrides& overrides) {
  return parse_campaign(read_text(path, "campaign"), path.string(), path.parent_path(), overrides);
}

std::filesystem::path builtin_campaign_directory() {
  return installed_data_directory("campaigns", QSDDRE_CAMPAIGN_DIR);
}

}  // namespace qsddre::experiments
