// Fuzz entry point: the scenario JSON parser (see fuzz_entry_points.hpp).
#include <cmath>
#include <string_view>

#include "experiments/core/scenario.hpp"
#include "tests/fuzz/fuzz_entry_points.hpp"

namespace qsddre::fuzz {

int fuzz_scenario(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  experiments::Scenario s;
  try {
    s = experiments::parse_scenario(text, "fuzz.json");
  } catch (const experiments::InputError& e) {
    fuzz_require(std::string_view(e.what()).find("fuzz.json") != std::string_view::npos, "InputError names the source");
    return 0;
  }
  // What load_scenario promises about an accepted scenario.
  fuzz_require(std::isfinite(s.final_time_s) && s.final_time_s > 0.0, "tf_s finite and > 0");
  fuzz_require(s.controller.sddre.final_time_s == s.final_time_s, "controller final time is tf_s");
  fuzz_require(std::isfinite(s.control_rate_hz) && s.log_rate_hz > 0.0 && s.log_rate_hz <= s.control_rate_hz,
               "0 < log_rate_hz <= control_rate_hz, finite");
  fuzz_require(std::isfinite(s.integrator_max_step_s) && s.integrator_max_step_s > 0.0, "integrator step finite, > 0");
  fuzz_require(!s.controllers.empty(), "at least one controller");
  fuzz_require(s.controller.plant.mass_kg > 0.0 && s.controller.plant.inertia_kg_m2.minCoeff() > 0.0,
               "mass and inertia positive");
  fuzz_require(s.initial.position_m.allFinite() && s.initial.euler_rad.allFinite() &&
                   s.initial.velocity_m_per_s.allFinite() && s.initial.body_rate_rad_per_s.allFinite() &&
                   s.target.position_m.allFinite() && std::isfinite(s.target.yaw_rad),
               "initial state and target finite");
  fuzz_require(s.controller.sddre.translation.input_weight.diagonal().minCoeff() > 0.0 &&
                   s.controller.sddre.orientation.input_weight.diagonal().minCoeff() > 0.0,
               "R diagonals positive");
  return 0;
}

}  // namespace qsddre::fuzz
