// Fuzz entry point: the Monte Carlo campaign parser (see fuzz_entry_points.hpp).
#include <cmath>
#include <string_view>

#include "experiments/core/scenario.hpp"
#include "experiments/monte_carlo/campaign.hpp"
#include "tests/fuzz/fuzz_entry_points.hpp"

namespace qsddre::fuzz {

int fuzz_campaign(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  experiments::Campaign c;
  try {
    // A scenario given by file name resolves in the shipped scenario directory.
    c = experiments::parse_campaign(text, "fuzz.json", experiments::builtin_scenario_directory());
  } catch (const experiments::InputError& e) {
    fuzz_require(std::string_view(e.what()).find("fuzz.json") != std::string_view::npos, "InputError names the source");
    return 0;
  }
  fuzz_require(c.runs >= 1, "at least one run");
  fuzz_require(!c.controllers.empty(), "at least one controller");
  fuzz_require(std::isfinite(c.success_radius_m) && c.success_radius_m > 0.0, "success radius finite, > 0");
  fuzz_require(c.max_consecutive_solver_failures >= 0, "failure limit >= 0");
  fuzz_require(std::isfinite(c.scenario.final_time_s) && c.scenario.final_time_s > 0.0, "scenario tf_s finite, > 0");
  return 0;
}

}  // namespace qsddre::fuzz
