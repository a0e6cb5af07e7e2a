#include "models/control/controller_stats.hpp"

#include <algorithm>

namespace qsddre::control {

const riccati::RiccatiSolveStats* ControllerStats::find(std::string_view subsystem) const {
  for (const auto& [name, record] : solves)
    if (name == subsystem) return &record;
  return nullptr;
}

long ControllerStats::solver_failures() const {
  long total = 0;
  for (const auto& entry : solves) total += entry.second.failures();
  return total;
}

long ControllerStats::solver_warm_starts() const {
  long total = 0;
  for (const auto& entry : solves) total += entry.second.warm_starts;
  return total;
}

long ControllerStats::solver_fallbacks() const {
  long total = 0;
  for (const auto& entry : solves) total += entry.second.fallbacks;
  return total;
}

long ControllerStats::longest_solver_failure_streak() const {
  long longest = 0;
  for (const auto& entry : solves) longest = std::max(longest, entry.second.longest_failure_streak);
  return longest;
}

}  // namespace qsddre::control
