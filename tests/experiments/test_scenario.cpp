// Scenario files: the shipped ones load with the paper's values, and every
// kind of malformed input is rejected with a message naming the JSON path.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "experiments/core/scenario.hpp"

namespace qe = qsddre::experiments;

namespace {

std::string shipped(const std::string& name) {
  std::ifstream in(qe::builtin_scenario_directory() / name);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Replaces the first occurrence of `from` (which must exist) in the regulation file.
std::string regulation_with(const std::string& from, const std::string& to) {
  std::string text = shipped("regulation.json");
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

/// The error message of parsing text ("" if it parsed).
std::string error_of(const std::string& text) {
  try {
    (void)qe::parse_scenario(text, "test.json");
  } catch (const qe::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Scenario, RegulationHasThePapersValues) {
  const auto s = qe::parse_scenario(shipped("regulation.json"), "regulation.json");
  EXPECT_EQ(s.name, "regulation");
  EXPECT_DOUBLE_EQ(s.controller.plant.mass_kg, 0.468);
  EXPECT_DOUBLE_EQ(s.controller.plant.inertia_kg_m2.z(), 8.801e-3);
  EXPECT_EQ(s.target.position_m, Eigen::Vector3d(-2, 3, 1.5));
  EXPECT_DOUBLE_EQ(s.final_time_s, 10.0);
  EXPECT_DOUBLE_EQ(s.controller.sddre.final_time_s, 10.0);
  EXPECT_DOUBLE_EQ(s.controller.sddre.translation.terminal_weight(3, 3), 100 * 0.2);  // F_t = 100 Q_t
  EXPECT_DOUBLE_EQ(s.controller.sddre.orientation.terminal_weight(0, 0), 10 * 2.0);   // F_o = 10 Q_o
  EXPECT_DOUBLE_EQ(s.controller.sddre.orientation.state_weight(4, 4), 0.0);
  EXPECT_DOUBLE_EQ(s.controller.smc.boundary_layer, 0.2);
  EXPECT_FALSE(s.controller.pitch_override.enabled);
  EXPECT_EQ(s.controllers.size(), 4u);
}

TEST(Scenario, CobraHasTheOverrideWindowAndSection72Weights) {
  const auto s = qe::parse_scenario(shipped("cobra.json"), "cobra.json");
  EXPECT_EQ(s.target.position_m, Eigen::Vector3d(5, 1, 1.25));
  EXPECT_TRUE(s.controller.pitch_override.enabled);
  EXPECT_DOUBLE_EQ(s.controller.pitch_override.start_s, 1.0);
  EXPECT_DOUBLE_EQ(s.controller.pitch_override.end_s, 1.35);
  EXPECT_TRUE(s.controller.pitch_override.active(1.2));
  EXPECT_FALSE(s.controller.pitch_override.active(1.36));
  EXPECT_DOUBLE_EQ(s.controller.sddre.translation.terminal_weight(0, 0), 10.0);  // F_t = 10 Q_t
  EXPECT_DOUBLE_EQ(s.controller.sddre.translation.state_weight(3, 3), 0.5);
}

TEST(Scenario, MissingKeyNamesThePath) {
  const auto e = error_of(regulation_with("\"mass_kg\": 0.468,", ""));
  EXPECT_NE(e.find("/plant/mass_kg: missing key"), std::string::npos) << e;
}

TEST(Scenario, WrongTypeNamesThePathAndType) {
  const auto e = error_of(regulation_with("\"tf_s\": 10", "\"tf_s\": \"ten\""));
  EXPECT_NE(e.find("/tf_s: must be a number, got string \"ten\""), std::string::npos) << e;
  const auto e2 = error_of(regulation_with("\"drag_kg_per_s\": [0.25, 0.25, 0.25]", "\"drag_kg_per_s\": [0.25, 0.25]"));
  EXPECT_NE(e2.find("/plant/drag_kg_per_s: must have 3 entries, got 2"), std::string::npos) << e2;
}

TEST(Scenario, NonFiniteNumberIsRejected) {
  // JSON has no NaN or Inf literal; an overflowing literal is the only
  // non-finite number a file can hold. It is caught while lexing, so the
  // message names the line and key instead of the JSON path.
  const auto e = error_of(regulation_with("\"Q_diag\": [0.1,", "\"Q_diag\": [1e999,"));
  EXPECT_NE(e.find("key \"Q_diag\", number 1e999: must be finite"), std::string::npos) << e;
  const auto e2 = error_of(regulation_with("\"tf_s\": 10", "\"tf_s\": NaN"));
  EXPECT_NE(e2.find("not valid JSON"), std::string::npos) << e2;
}

TEST(Scenario, NegativeFinalTimeIsRejected) {
  const auto e = error_of(regulation_with("\"tf_s\": 10", "\"tf_s\": -1"));
  EXPECT_NE(e.find("/tf_s: must be > 0, got -1"), std::string::npos) << e;
}

TEST(Scenario, UnknownNamesListTheValidChoices) {
  const auto e = error_of(regulation_with("\"pd\", \"smc\"", "\"pd\", \"lqr\""));
  EXPECT_NE(e.find("/controllers/1: unknown controller \"lqr\"; valid choices:"), std::string::npos) << e;
  const auto e2 =
      error_of(regulation_with("\"translation_solver\": \"lyapunov-negative\"", "\"translation_solver\": \"magic\""));
  EXPECT_NE(e2.find("/sddre/translation_solver: unknown riccati solver \"magic\""), std::string::npos) << e2;
  const auto e3 = error_of(regulation_with("\"integrator\": \"rk4\"", "\"integrator\": \"euler\""));
  EXPECT_NE(e3.find("/integrator: unknown integrator \"euler\""), std::string::npos) << e3;
}

TEST(Scenario, UnknownKeyAndBadJsonAreRejected) {
  const auto e = error_of(regulation_with("\"tf_s\": 10", "\"tf_s\": 10, \"tf\": 5"));
  EXPECT_NE(e.find("/tf: unknown key"), std::string::npos) << e;
  const auto e2 = error_of("{ \"name\": ");
  EXPECT_NE(e2.find("not valid JSON"), std::string::npos) << e2;
  const auto e3 = error_of(regulation_with("\"R_diag\": [1, 1, 1]", "\"R_diag\": [1, 0, 1]"));
  EXPECT_NE(e3.find("/sddre/translation/R_diag/1: must be > 0, got 0"), std::string::npos) << e3;
}

TEST(Scenario, UnreadableFileIsAnInputError) {
  EXPECT_THROW((void)qe::load_scenario("/nonexistent/scenario.json"), qe::InputError);
}

TEST(Scenario, WorkBoundsAreCheckedBeforeAnyFlight) {
  // 1e9 s at 1 kHz: 1e12 control steps, past the 1e8 bound.
  auto e = error_of(regulation_with("\"tf_s\": 10", "\"tf_s\": 1e9"));
  EXPECT_NE(e.find("/tf_s: tf_s * control_rate_hz = 1e+12 control steps"), std::string::npos) << e;
  // 1e-10 s at 1 kHz: not one control step.
  e = error_of(regulation_with("\"tf_s\": 10", "\"tf_s\": 1e-10"));
  EXPECT_NE(e.find("control steps"), std::string::npos) << e;
  // 1 ms control period / 1e-12 s = 1e9 integrator steps per control step.
  e = error_of(regulation_with("\"integrator_max_step_s\": 1e-3", "\"integrator_max_step_s\": 1e-12"));
  EXPECT_NE(e.find("/integrator_max_step_s: must be >= 1e-6 control periods, got 1e-12"), std::string::npos) << e;
  // The bounds themselves are accepted: 1e8 steps; 5e5 integrator steps per control step.
  EXPECT_EQ(error_of(regulation_with("\"tf_s\": 10", "\"tf_s\": 1e5")), "");
  EXPECT_EQ(error_of(regulation_with("\"integrator_max_step_s\": 1e-3", "\"integrator_max_step_s\": 2e-9")), "");
}
