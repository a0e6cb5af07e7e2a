#include "models/control/hover_controller.hpp"

#include <cmath>
#include <stdexcept>

namespace qsddre::control {

HoverController::HoverController(const quadrotor::QuadrotorParameters& parameters, PlantKind plant_kind,
                                 double thrust_scale)
    : plant_kind_(plant_kind), thrust_n_(thrust_scale * parameters.hover_thrust_n()) {
  if (!std::isfinite(thrust_n_)) throw std::invalid_argument("HoverController: thrust is not finite");
}

ControlCommand HoverController::do_compute(double /*t_s*/, const Eigen::Ref<const Eigen::VectorXd>& /*state*/,
                                           const Reference& /*reference*/,
                                           Eigen::Ref<Eigen::VectorXd> /*diagnostics*/) {
  ControlCommand command;
  command.thrust_n = thrust_n_;
  return command;
}

}  // namespace qsddre::control
