// The controller plug point's entry point (controller.hpp).
#include "models/control/controller.hpp"

#include <stdexcept>

#include "models/control/controller_stats.hpp"
#include "models/quadrotor/state_layout.hpp"

namespace qsddre::control {

ControllerStats Controller::stats() const {
  return {};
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
