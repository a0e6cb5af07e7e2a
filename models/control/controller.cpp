// The controller plug point's entry point and stats (controller.hpp).
#include "models/control/controller.hpp"

#include <algorithm>
#include <stdexcept>

#include "models/quadrotor/state_layout.hpp"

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

ControlCommand Controller::compute(double t_s, const Eigen::Ref<const Eigen::VectorXd>& state,
                                   const Reference& reference, Eigen::Ref<Eigen::VectorXd> diagnostics) {
  const bool quaternion = plant_kind() == PlantKind::Quaternion;
  const Eigen::Index state_size = quaternion ? quadrotor::quaternion_state::kSize : quadrotor::euler_state::kSize;
  if (state.size() != state_size)
    throw std::invalid_argument("controller " + std::string(name()) + ": state has " + std::to_string(state.size()) +
                                " entries, the " + (quaternion ? "quaternion" : "Euler") + " plant's state has " +
                                std::to_string(state_size));
  // Once per object (diagnostic_names() allocates; compute() must not).
  if (diagnostic_count_ < 0) diagnostic_count_ = static_cast<Eigen::Index>(diagnostic_names().size());
  if (diagnostics.size() != diagnostic_count_)
    throw std::invalid_argument("controller " + std::string(name()) + ": diagnostics has " +
                                std::to_string(diagnostics.size()) + " entries, diagnostic_names() has " +
                                std::to_string(diagnostic_count_));
  return do_compute(t_s, state, reference, diagnostics);
}

}  // namespace qsddre::control
