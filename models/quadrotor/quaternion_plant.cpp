#include "models/quadrotor/quaternion_plant.hpp"

#include <cmath>

#include "models/quadrotor/rigid_body_dynamics.hpp"

namespace qsddre::quadrotor {

namespace qs = quaternion_state;

// Eq. (9)
QuaternionState quaternion_plant_derivative(const QuadrotorParameters& parameters, const QuaternionState& x,
                                            const ControlCommand& input) {
  const Quaternion q = x.segment<4>(qs::kQuaternion);
  const Eigen::Vector3d velocity = x.segment<3>(qs::kVelocity);
  const Eigen::Vector3d rate = x.segment<3>(qs::kBodyRate);
  QuaternionState dxdt;
  // Position rate = world-frame velocity (choice documented in the header).
  dxdt.segment<3>(qs::kPosition) = velocity;
  // Eq. (4): q' = 1/2 Q(q) [0; nu2]
  dxdt.segment<4>(qs::kQuaternion) = 0.5 * quaternion_product_matrix(q).rightCols<3>() * rate;
  // Eqs. (7), (9)
  dxdt.segment<3>(qs::kVelocity) = translational_acceleration(parameters, thrust_axis(q), input.thrust_n, velocity);
  // Eq. (8)
  dxdt.segment<3>(qs::kBodyRate) = angular_acceleration(parameters, rate, input.torque_nm);
  return dxdt;
}

QuaternionPlant::QuaternionPlant(const QuadrotorParameters& parameters, const ActuatorLimits& limits)
    : QuadrotorPlant(parameters, limits) {}

void QuaternionPlant::rhs(double /*t*/, const Eigen::Ref<const Eigen::VectorXd>& x,
                          Eigen::Ref<Eigen::VectorXd> dxdt) const {
  dxdt = quaternion_plant_derivative(parameters(), x, held_input());
}

void QuaternionPlant::renormalise(Eigen::Ref<Eigen::VectorXd> x) const {
  const double norm = x.segment<4>(qs::kQuaternion).norm();
  if (norm > 0.0 && std::isfinite(norm)) x.segment<4>(qs::kQuaternion) /= norm;
}

Eigen::Vector3d QuaternionPlant::position_m(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  return x.segment<3>(qs::kPosition);
}
Eigen::Vector3d QuaternionPlant::velocity_m_per_s(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  return x.segment<3>(qs::kVelocity);
}
Eigen::Vector3d QuaternionPlant::body_rate_rad_per_s(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  return x.segment<3>(qs::kBodyRate);
}
Quaternion QuaternionPlant::attitude_quaternion(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  return x.segment<4>(qs::kQuaternion);
}
Eigen::Vector3d QuaternionPlant::euler_rad(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  return euler_from_quaternion(x.segment<4>(qs::kQuaternion));
}

Eigen::VectorXd QuaternionPlant::rest_state(const Eigen::Vector3d& position_m,
                                            const Eigen::Vector3d& roll_pitch_yaw_rad) const {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(qs::kSize);
  x.segment<3>(qs::kPosition) = position_m;
  x.segment<4>(qs::kQuaternion) = quaternion_from_euler(roll_pitch_yaw_rad);
  return x;
}

std::vector<std::string> QuaternionPlant::state_names() const {
  return {"x_m",        "y_m",        "z_m",        "q0",          "q1",          "q2",         "q3",
          "vx_m_per_s", "vy_m_per_s", "vz_m_per_s", "p_rad_per_s", "q_rad_per_s", "r_rad_per_s"};
}

}  // namespace qsddre::quadrotor
