#include "experiments/core/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "experiments/core/json_node.hpp"
#include "experiments/core/readings.hpp"
#include "models/control/controller_registry.hpp"
#include "solvers/common/format.hpp"
#include "solvers/ode/integrator.hpp"
#include "solvers/riccati/finite_horizon/finite_horizon_riccati_solver.hpp"
#include "solvers/riccati/solver_registry.hpp"

#ifndef QSDDRE_SCENARIO_DIR
#define QSDDRE_SCENARIO_DIR "experiments/scenarios"
#endif

namespace qsddre::experiments {
namespace {

Eigen::Matrix<double, 6, 6> diagonal6(const Eigen::Matrix<double, 6, 1>& d) {
  return d.asDiagonal();
}

control::SubsystemWeights read_weights(const JsonNode& n) {
  n.allow_only({"Q_diag", "R_diag", "F_diag"});
  control::SubsystemWeights w;
  w.state_weight = diagonal6(n.non_negative_vector<6>("Q_diag"));  // PSD: Q_o has zeros
  w.input_weight = n.positive_vector<3>("R_diag").asDiagonal();    // R must be positive definite
  w.terminal_weight = diagonal6(n.non_negative_vector<6>("F_diag"));
  return w;
}

// Work bounds, checked before a flight starts: the runner takes
// round(tf_s * control_rate_hz) control steps (at least one; 1e8 is days of
// flight at 1 kHz and the most a long step counter is trusted with here), and
// the integrator at most ceil(control period / integrator_max_step_s) steps
// per control step (1e6 = far finer than any integrator needs; beyond it the
// run would stop with too-much-work after doing part of the work).
constexpr double kMaxControlSteps = 1e8;
constexpr double kMaxIntegratorStepsPerControlStep = 1e6;

void check_step_counts(const Scenario& s, std::string_view source) {
  const auto fail = [&](const char* path, const std::string& problem) {
    throw InputError("scenario " + std::string(source) + ": " + path + ": " + problem);
  };
  const double control_steps = s.final_time_s * s.control_rate_hz;
  if (!(control_steps >= 0.5 && control_steps <= kMaxControlSteps))
    fail("/tf_s", "tf_s * control_rate_hz = " + format_number(control_steps) + " control steps (tf_s = " +
                      format_number(s.final_time_s) + ", control_rate_hz = " + format_number(s.control_rate_hz) +
                      "), must be in [1, " + format_number(kMaxControlSteps) + "]");
  const double substeps = 1.0 / s.control_rate_hz / s.integrator_max_step_s;
  if (!(substeps <= kMaxIntegratorStepsPerControlStep))
    fail("/integrator_max_step_s", "must be >= 1e-6 control periods, got " + format_number(s.integrator_max_step_s) +
                                       " s (" + format_number(substeps) + " integrator steps per control step at " +
                                       format_number(s.control_rate_hz) + " Hz)");
}

}  // namespace

Scenario parse_scenario(std::string_view json_text, std::string_view source) {
  const nlohmann::json root = parse_json_document(json_text, source, "scenario");
  const JsonNode top(root, "", source, "scenario");
  top.allow_only({"name", "description", "plant", "initial_state", "target", "tf_s", "control_rate_hz", "log_rate_hz",
                  "integrator", "integrator_max_step_s", "controllers", "sddre", "pd", "smc", "pitch_override",
                  "variants"});
  Scenario s;
  s.name = top.string("name");
  s.description = top.string("description");

  const JsonNode plant = top.object("plant");
  plant.allow_only({"mass_kg", "gravity_m_per_s2", "drag_kg_per_s", "inertia_kg_m2"});
  auto& p = s.controller.plant;
  p.mass_kg = plant.positive("mass_kg");
  p.gravity_m_per_s2 = plant.non_negative("gravity_m_per_s2");
  p.drag_kg_per_s = plant.non_negative_vector<3>("drag_kg_per_s");
  p.inertia_kg_m2 = plant.positive_vector<3>("inertia_kg_m2");

  const JsonNode init = top.object("initial_state");
  init.allow_only({"position_m", "euler_rad", "velocity_m_per_s", "body_rate_rad_per_s"});
  s.initial.position_m = init.vector<3>("position_m");
  s.initial.euler_rad = init.vector<3>("euler_rad");
  s.initial.velocity_m_per_s = init.vector<3>("velocity_m_per_s");
  s.initial.body_rate_rad_per_s = init.vector<3>("body_rate_rad_per_s");

  const JsonNode target = top.object("target");
  target.allow_only({"position_m", "velocity_m_per_s", "yaw_rad"});
  s.target.position_m = target.vector<3>("position_m");
  s.target.velocity_m_per_s = target.vector<3>("velocity_m_per_s");
  s.target.yaw_rad = target.number("yaw_rad");

  s.final_time_s = top.positive("tf_s");
  s.controller.sddre.final_time_s = s.final_time_s;
  s.control_rate_hz = top.positive("control_rate_hz");
  s.log_rate_hz = top.positive("log_rate_hz");
  if (s.log_rate_hz > s.control_rate_hz)
    top.fail("/log_rate_hz", "must not exceed control_rate_hz (" + std::to_string(s.control_rate_hz) + ")");
  s.integrator = top.string("integrator");
  s.integrator_max_step_s = top.positive("integrator_max_step_s");
  check_step_counts(s, source);
  s.controllers = top.strings("controllers");

  const JsonNode sddre = top.object("sddre");
  sddre.allow_only({"translation_solver", "orientation_solver", "translation", "orientation", "solver_options"});
  s.controller.sddre.translation_solver = sddre.string("translation_solver");
  s.controller.sddre.orientation_solver = sddre.string("orientation_solver");
  s.controller.sddre.translation = read_weights(sddre.object("translation"));
  s.controller.sddre.orientation = read_weights(sddre.object("orientation"));
  if (sddre.has("solver_options")) s.solver_option_settings = read_solver_option_settings(sddre, "solver_options");

  const JsonNode pd = top.object("pd");
  pd.allow_only({"kp_translation", "kd_translation", "kp_orientation", "kd_orientation"});
  s.controller.pd.kp_translation = pd.non_negative_vector<3>("kp_translation");
  s.controller.pd.kd_translation = pd.non_negative_vector<3>("kd_translation");
  s.controller.pd.kp_orientation = pd.non_negative_vector<3>("kp_orientation");
  s.controller.pd.kd_orientation = pd.non_negative_vector<3>("kd_orientation");

  const JsonNode smc = top.object("smc");
  smc.allow_only({"lambda_translation", "lambda_orientation", "k_translation", "k_orientation", "boundary_layer"});
  s.controller.smc.lambda_translation = smc.positive_vector<3>("lambda_translation");
  s.controller.smc.lambda_orientation = smc.positive_vector<3>("lambda_orientation");
  s.controller.smc.k_translation = smc.non_negative_vector<3>("k_translation");
  s.controller.smc.k_orientation = smc.non_negative_vector<3>("k_orientation");
  s.controller.smc.boundary_layer = smc.positive("boundary_layer");

  if (top.has("pitch_override")) {
    const JsonNode po = top.object("pitch_override");
    po.allow_only({"start_s", "end_s", "pitch_rad"});
    auto& o = s.controller.pitch_override;
    o.enabled = true;
    o.start_s = po.non_negative("start_s");
    o.end_s = po.number("end_s");
    if (o.end_s < o.start_s) po.fail(po.child("end_s"), "must be >= start_s, got " + std::to_string(o.end_s));
    o.pitch_rad = po.number("pitch_rad");
  }
  if (top.has("variants")) {
    s.variants = top.strings("variants");
    for (std::size_t i = 0; i < s.variants.size(); ++i) {
      const Reading* reading = find_reading(s.variants[i]);
      if (reading == nullptr)
        top.fail("/variants/" + std::to_string(i),
                 "unknown reading \"" + s.variants[i] + "\"; valid choices: " + reading_names());
      reading->apply(s.controller);
    }
  }
  validate_names(s, source);
  apply_solver_option_settings(s, "scenario " + std::string(source) + ": /sddre/solver_options");
  return s;
}

std::vector<riccati::SolverOptionSetting> read_solver_option_settings(const JsonNode& node, std::string_view key) {
  const nlohmann::json& options = node.raw(key);
  if (!options.is_object()) node.fail(node.child(key), "must be an object {\"key\": value}");
  std::vector<riccati::SolverOptionSetting> settings;
  for (const auto& [name, value] : options.items()) {
    if (value.is_string())
      settings.emplace_back(name, value.get<std::string>());
    else if (value.is_number())
      settings.emplace_back(name, JsonNode::format(value.get<double>()));
    else
      node.fail(node.child(key) + "/" + name, "must be a number or a string");
  }
  return settings;
}

void apply_solver_option_settings(Scenario& s, std::string_view where) {
  try {
    riccati::apply_solver_options(s.controller.sddre.solver_options, s.solver_option_settings,
                                  {s.controller.sddre.translation_solver, s.controller.sddre.orientation_solver});
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string(where) + ": " + e.what());
  }
}

void validate_names(const Scenario& s, std::string_view source) {
  const auto check = [&](std::string_view path, const std::string& name, const auto& registry) {
    if (!registry.contains(name))
      throw InputError("scenario " + std::string(source) + ": " + std::string(path) + ": " +
                       registry.unknown_name_message(name));
  };
  for (std::size_t i = 0; i < s.controllers.size(); ++i)
    check("/controllers/" + std::to_string(i), s.controllers[i], control::controller_registry());
  check("/sddre/translation_solver", s.controller.sddre.translation_solver, riccati::riccati_solver_registry());
  check("/sddre/orientation_solver", s.controller.sddre.orientation_solver, riccati::riccati_solver_registry());
  check("/integrator", s.integrator, ode::integrator_registry());
}

Scenario load_scenario(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError("scenario " + path.string() + ": cannot be read");
  std::stringstream text;
  text << in.rdbuf();
  return parse_scenario(text.str(), path.string());
}

std::filesystem::path installed_data_directory(std::string_view name,
                                               const std::filesystem::path& source_tree_directory) {
  std::error_code ec;
  const std::filesystem::path program = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return source_tree_directory;
  const std::filesystem::path installed = program.parent_path().parent_path() / "share" / "qsddre" / name;
  return std::filesystem::is_directory(installed, ec) ? installed : source_tree_directory;
}

std::filesystem::path builtin_scenario_directory() {
  return installed_data_directory("scenarios", QSDDRE_SCENARIO_DIR);
}

}  // namespace qsddre::experiments
