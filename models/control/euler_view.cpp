#include "models/control/euler_view.hpp"

#include <cmath>
#include <numbers>

#include "models/quadrotor/euler_plant.hpp"
#include "models/quadrotor/quaternion.hpp"
#include "models/quadrotor/state_layout.hpp"

namespace qsddre::control {
namespace {

double wrapped(double angle_rad) {
  return std::remainder(angle_rad, 2.0 * std::numbers::pi);
}

}  // namespace

EulerView euler_view(const Eigen::Ref<const Eigen::VectorXd>& state) {
  namespace es = quadrotor::euler_state;
  EulerView v;
  v.position = state.segment<3>(es::kPosition);
  v.eta = state.segment<3>(es::kEuler);
  v.velocity = state.segment<3>(es::kVelocity);
  v.body_rate = state.segment<3>(es::kBodyRate);
  v.eta_rate = quadrotor::inverse_euler_kinematic_matrix(v.eta) * v.body_rate;
  v.rotation = quadrotor::rotation_matrix_from_euler(v.eta);
  return v;
}

Eigen::Vector3d attitude_error(const Eigen::Vector3d& eta, const CascadeSetpoint& s) {
  return {eta.x() - s.roll_des_rad, eta.y() - s.pitch_des_rad, wrapped(eta.z() - s.yaw_des_rad)};
}

std::vector<std::string> euler_setpoint_diagnostic_names() {
  return {"roll_des_rad", "pitch_des_rad", "pitch_override_active"};
}

void write_euler_setpoint_diagnostics(const CascadeSetpoint& s, Eigen::Ref<Eigen::VectorXd> diagnostics) {
  diagnostics.head<3>() << s.roll_des_rad, s.pitch_des_rad, s.pitch_override_active;
}

}  // namespace qsddre::control
