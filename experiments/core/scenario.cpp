#include "experiments/core/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "models/control/controller_registry.hpp"
#include "solvers/ode/integrator.hpp"
#include "solvers/riccati/finite_horizon_solver.hpp"

#ifndef QSDDRE_SCENARIO_DIR
#define QSDDRE_SCENARIO_DIR "experiments/scenarios"
#endif

namespace qsddre::experiments {
namespace {

using nlohmann::json;

/// A JSON object together with its JSON-pointer path, for error messages.
class Node {
 public:
  Node(const json& value, std::string path, std::string_view source)
      : value_(value), path_(std::move(path)), source_(source) {
    if (!value_.is_object()) fail(path_, "must be an object, got " + type_of(value_));
  }

  /// Rejects keys this reader does not know (a typo must not be ignored).
  void allow_only(std::initializer_list<std::string_view> keys) const {
    const std::set<std::string_view> known(keys);
    for (const auto& [key, v] : value_.items())
      if (known.count(key) == 0) fail(child(key), "unknown key");
  }

  [[nodiscard]] bool has(std::string_view key) const { return value_.contains(key); }

  [[nodiscard]] Node object(std::string_view key) const { return Node(get(key), child(key), source_); }

  [[nodiscard]] double number(std::string_view key) const { return finite_number(get(key), child(key)); }

  [[nodiscard]] double positive(std::string_view key) const {
    const double v = number(key);
    if (!(v > 0.0)) fail(child(key), "must be > 0, got " + format(v));
    return v;
  }

  [[nodiscard]] double non_negative(std::string_view key) const {
    const double v = number(key);
    if (v < 0.0) fail(child(key), "must be >= 0, got " + format(v));
    return v;
  }

  template <int Size>
  [[nodiscard]] Eigen::Matrix<double, Size, 1> vector(std::string_view key) const {
    const json& a = get(key);
    if (!a.is_array()) fail(child(key), "must be an array of " + std::to_string(Size) + " numbers, got " + type_of(a));
    if (a.size() != static_cast<std::size_t>(Size))
      fail(child(key), "must have " + std::to_string(Size) + " entries, got " + std::to_string(a.size()));
    Eigen::Matrix<double, Size, 1> out;
    for (int i = 0; i < Size; ++i) out(i) = finite_number(a[static_cast<std::size_t>(i)], child(key) + "/" + std::to_string(i));
    return out;
  }

  template <int Size>
  [[nodiscard]] Eigen::Matrix<double, Size, 1> non_negative_vector(std::string_view key) const {
    auto v = vector<Size>(key);
    for (int i = 0; i < Size; ++i)
      if (v(i) < 0.0) fail(child(key) + "/" + std::to_string(i), "must be >= 0, got " + format(v(i)));
    return v;
  }

  template <int Size>
  [[nodiscard]] Eigen::Matrix<double, Size, 1> positive_vector(std::string_view key) const {
    auto v = vector<Size>(key);
    for (int i = 0; i < Size; ++i)
      if (!(v(i) > 0.0)) fail(child(key) + "/" + std::to_string(i), "must be > 0, got " + format(v(i)));
    return v;
  }

  [[nodiscard]] std::string string(std::string_view key) const {
    const json& s = get(key);
    if (!s.is_string()) fail(child(key), "must be a string, got " + type_of(s));
    return s.get<std::string>();
  }

  [[nodiscard]] std::vector<std::string> strings(std::string_view key) const {
    const json& a = get(key);
    if (!a.is_array() || a.empty()) fail(child(key), "must be a non-empty array of strings, got " + type_of(a));
    std::vector<std::string> out;
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (!a[i].is_string()) fail(child(key) + "/" + std::to_string(i), "must be a string, got " + type_of(a[i]));
      out.push_back(a[i].get<std::string>());
    }
    return out;
  }

  [[noreturn]] void fail(const std::string& path, const std::string& problem) const {
    throw ScenarioError("scenario " + std::string(source_) + ": " + (path.empty() ? "/" : path) + ": " + problem);
  }

  [[nodiscard]] std::string child(std::string_view key) const { return path_ + "/" + std::string(key); }

 private:
  const json& get(std::string_view key) const {
    const auto it = value_.find(key);
    if (it == value_.end()) fail(child(key), "missing key");
    return *it;
  }

  double finite_number(const json& v, const std::string& path) const {
    if (!v.is_number()) fail(path, "must be a number, got " + type_of(v));
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(path, "must be finite, got " + format(d));
    return d;
  }

  static std::string type_of(const json& v) {
    if (v.is_string()) return "string \"" + v.get<std::string>() + "\"";
    return std::string(v.type_name()) + (v.is_primitive() && !v.is_null() ? " " + v.dump() : "");
  }

  static std::string format(double v) {
    std::ostringstream os;
    os.precision(17);
    os << v;
    return os.str();
  }

  const json& value_;
  std::string path_;
  std::string_view source_;
};

/// A literal that overflows double (1e999) is the only way JSON text can
/// carry a non-finite number, and nlohmann rejects it while lexing, before any
/// path is known. Locate it: "line L, key "K"" from the literal in the message.
std::string overflow_location(std::string_view text, const std::string& message) {
  const auto open = message.find('\'');
  const auto close = message.rfind('\'');
  if (open == std::string::npos || close <= open) return "a number";
  const std::string literal = message.substr(open + 1, close - open - 1);
  const auto at = text.find(literal);
  if (at == std::string_view::npos) return "number " + literal;
  const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n');
  std::string where = "line " + std::to_string(line);
  const auto colon = text.rfind(':', at);
  if (colon != std::string_view::npos) {
    const auto key_end = text.rfind('"', colon);
    const auto key_begin = key_end == std::string_view::npos ? key_end : text.rfind('"', key_end - 1);
    if (key_begin != std::string_view::npos)
      where += ", key \"" + std::string(text.substr(key_begin + 1, key_end - key_begin - 1)) + "\"";
  }
  return where + ", number " + literal;
}

Eigen::Matrix<double, 6, 6> diagonal6(const Eigen::Matrix<double, 6, 1>& d) { return d.asDiagonal(); }

control::SubsystemWeights read_weights(const Node& n) {
  n.allow_only({"Q_diag", "R_diag", "F_diag"});
  control::SubsystemWeights w;
  w.state_weight = diagonal6(n.non_negative_vector<6>("Q_diag"));  // PSD: Q_o has zeros
  w.input_weight = n.positive_vector<3>("R_diag").asDiagonal();     // R must be positive definite
  w.terminal_weight = diagonal6(n.non_negative_vector<6>("F_diag"));
  return w;
}

}  // namespace

Scenario parse_scenario(std::string_view json_text, std::string_view source) {
  json root;
  try {
    root = json::parse(json_text);
  } catch (const json::out_of_range& e) {
    throw ScenarioError("scenario " + std::string(source) + ": " + overflow_location(json_text, e.what()) +
                        ": must be finite (" + e.what() + ")");
  } catch (const json::exception& e) {
    throw ScenarioError("scenario " + std::string(source) + ": not valid JSON: " + e.what());
  }
  const Node top(root, "", source);
  top.allow_only({"name", "description", "plant", "initial_state", "target", "tf_s", "control_rate_hz",
                  "log_rate_hz", "integrator", "integrator_max_step_s", "controllers", "sddre", "pd", "smc",
                  "pitch_override"});
  Scenario s;
  s.name = top.string("name");
  s.description = top.string("description");

  const Node plant = top.object("plant");
  plant.allow_only({"mass_kg", "gravity_m_per_s2", "drag_kg_per_s", "inertia_kg_m2"});
  auto& p = s.controller.plant;
  p.mass_kg = plant.positive("mass_kg");
  p.gravity_m_per_s2 = plant.non_negative("gravity_m_per_s2");
  p.drag_kg_per_s = plant.non_negative_vector<3>("drag_kg_per_s");
  p.inertia_kg_m2 = plant.positive_vector<3>("inertia_kg_m2");

  const Node init = top.object("initial_state");
  init.allow_only({"position_m", "euler_rad", "velocity_m_per_s", "body_rate_rad_per_s"});
  s.initial.position_m = init.vector<3>("position_m");
  s.initial.euler_rad = init.vector<3>("euler_rad");
  s.initial.velocity_m_per_s = init.vector<3>("velocity_m_per_s");
  s.initial.body_rate_rad_per_s = init.vector<3>("body_rate_rad_per_s");

  const Node target = top.object("target");
  target.allow_only({"position_m", "velocity_m_per_s", "yaw_rad"});
  s.target.position_m = target.vector<3>("position_m");
  s.target.velocity_m_per_s = target.vector<3>("velocity_m_per_s");
  s.target.yaw_rad = target.number("yaw_rad");

  s.final_time_s = top.positive("tf_s");
  s.controller.final_time_s = s.final_time_s;
  s.control_rate_hz = top.positive("control_rate_hz");
  s.log_rate_hz = top.positive("log_rate_hz");
  if (s.log_rate_hz > s.control_rate_hz)
    top.fail("/log_rate_hz", "must not exceed control_rate_hz (" + std::to_string(s.control_rate_hz) + ")");
  s.integrator = top.string("integrator");
  s.integrator_max_step_s = top.positive("integrator_max_step_s");
  s.controllers = top.strings("controllers");

  const Node sddre = top.object("sddre");
  sddre.allow_only({"translation_solver", "orientation_solver", "translation", "orientation"});
  s.controller.translation_solver = sddre.string("translation_solver");
  s.controller.orientation_solver = sddre.string("orientation_solver");
  s.controller.translation = read_weights(sddre.object("translation"));
  s.controller.orientation = read_weights(sddre.object("orientation"));

  const Node pd = top.object("pd");
  pd.allow_only({"kp_translation", "kd_translation", "kp_orientation", "kd_orientation"});
  s.controller.pd.kp_translation = pd.non_negative_vector<3>("kp_translation");
  s.controller.pd.kd_translation = pd.non_negative_vector<3>("kd_translation");
  s.controller.pd.kp_orientation = pd.non_negative_vector<3>("kp_orientation");
  s.controller.pd.kd_orientation = pd.non_negative_vector<3>("kd_orientation");

  const Node smc = top.object("smc");
  smc.allow_only({"lambda_translation", "lambda_orientation", "k_translation", "k_orientation", "boundary_layer"});
  s.controller.smc.lambda_translation = smc.positive_vector<3>("lambda_translation");
  s.controller.smc.lambda_orientation = smc.positive_vector<3>("lambda_orientation");
  s.controller.smc.k_translation = smc.non_negative_vector<3>("k_translation");
  s.controller.smc.k_orientation = smc.non_negative_vector<3>("k_orientation");
  s.controller.smc.boundary_layer = smc.positive("boundary_layer");

  if (top.has("pitch_override")) {
    const Node po = top.object("pitch_override");
    po.allow_only({"start_s", "end_s", "pitch_rad"});
    auto& o = s.controller.pitch_override;
    o.enabled = true;
    o.start_s = po.non_negative("start_s");
    o.end_s = po.number("end_s");
    if (o.end_s < o.start_s) po.fail(po.child("end_s"), "must be >= start_s, got " + std::to_string(o.end_s));
    o.pitch_rad = po.number("pitch_rad");
  }
  validate_names(s, source);
  return s;
}

void validate_names(const Scenario& s, std::string_view source) {
  const auto check = [&](std::string_view path, const std::string& name, const auto& registry) {
    if (!registry.contains(name))
      throw ScenarioError("scenario " + std::string(source) + ": " + std::string(path) + ": unknown " +
                          registry.kind() + " \"" + name + "\"; valid choices: " + registry.joined_names());
  };
  for (std::size_t i = 0; i < s.controllers.size(); ++i)
    check("/controllers/" + std::to_string(i), s.controllers[i], control::controller_registry());
  check("/sddre/translation_solver", s.controller.translation_solver, riccati::riccati_solver_registry<6, 3>());
  check("/sddre/orientation_solver", s.controller.orientation_solver, riccati::riccati_solver_registry<6, 3>());
  check("/integrator", s.integrator, ode::integrator_registry());
}

Scenario load_scenario(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw ScenarioError("scenario " + path.string() + ": cannot be read");
  std::stringstream text;
  text << in.rdbuf();
  return parse_scenario(text.str(), path.string());
}

std::filesystem::path builtin_scenario_directory() { return QSDDRE_SCENARIO_DIR; }

}  // namespace qsddre::experiments
