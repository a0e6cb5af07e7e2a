#include "models/control/euler_baseline.hpp"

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

std::vector<std::string> EulerBaseline::diagnostic_names() const {
  return {"roll_des_rad", "pitch_des_rad", "pitch_override_active"};
}

EulerView EulerBaseline::view(const Eigen::Ref<const Eigen::VectorXd>& state) {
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

CascadeSetpoint EulerBaseline::setpoint(double t_s, const Eigen::Vector3d& u_t, const EulerView& v, double yaw_des_rad,
                                        Eigen::Ref<Eigen::VectorXd> diagnostics) const {
  const CascadeSetpoint s = cascade_setpoint(plant_, pitch_override_, t_s, u_t, v.rotation.col(2), yaw_des_rad);
  diagnostics.head<3>() << s.roll_des_rad, s.pitch_des_rad, s.pitch_override_active;
  return s;
}

Eigen::Vector3d EulerBaseline::attitude_error(const Eigen::Vector3d& eta, const CascadeSetpoint& s) {
  return {eta.x() - s.roll_des_rad, eta.y() - s.pitch_des_rad, wrapped(eta.z() - s.yaw_des_rad)};
}

}  // namespace qsddre::control
