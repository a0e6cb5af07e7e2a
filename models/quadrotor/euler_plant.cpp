#include "models/quadrotor/euler_plant.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "models/quadrotor/rigid_body_dynamics.hpp"

namespace qsddre::quadrotor {

namespace es = euler_state;

Eigen::Matrix3d euler_kinematic_matrix(const Eigen::Vector3d& rpy) {
  const double cr = std::cos(rpy(0)), sr = std::sin(rpy(0));
  const double cp = std::cos(rpy(1)), sp = std::sin(rpy(1));
  Eigen::Matrix3d w;
  w << 1, 0, -sp, 0, cr, sr * cp, 0, -sr, cr * cp;
  return w;
}

Eigen::Matrix3d inverse_euler_kinematic_matrix(const Eigen::Vector3d& rpy) {
  const double cr = std::cos(rpy(0)), sr = std::sin(rpy(0));
  const double cp = std::cos(rpy(1)), tp = std::tan(rpy(1));
  Eigen::Matrix3d w_inverse;
  w_inverse << 1, sr * tp, cr * tp, 0, cr, -sr, 0, sr / cp, cr / cp;
  return w_inverse;
}

EulerState euler_plant_derivative(const QuadrotorParameters& parameters, const EulerState& x,
                                  const ControlCommand& input) {
  const Eigen::Vector3d rpy = x.segment<3>(es::kEuler);
  const Eigen::Vector3d velocity = x.segment<3>(es::kVelocity);
  const Eigen::Vector3d rate = x.segment<3>(es::kBodyRate);
  EulerState dxdt;
  dxdt.segment<3>(es::kPosition) = velocity;
  dxdt.segment<3>(es::kEuler) = inverse_euler_kinematic_matrix(rpy) * rate;
  // R3(eta) = Rz Ry Rx e3
  const double cr = std::cos(rpy(0)), sr = std::sin(rpy(0));
  const double cp = std::cos(rpy(1)), sp = std::sin(rpy(1));
  const double cy = std::cos(rpy(2)), sy = std::sin(rpy(2));
  const Eigen::Vector3d axis(cy * sp * cr + sy * sr, sy * sp * cr - cy * sr, cp * cr);
  dxdt.segment<3>(es::kVelocity) = translational_acceleration(parameters, axis, input.thrust_n, velocity);
  dxdt.segment<3>(es::kBodyRate) = angular_acceleration(parameters, rate, input.torque_nm);
  return dxdt;
}

EulerPlant::EulerPlant(const QuadrotorParameters& parameters, const ActuatorLimits& limits,
                       const EulerPlantOptions& options)
    : QuadrotorPlant(parameters, limits), options_(options) {
  if (!(options.min_abs_cos_pitch >= 0.0 && options.min_abs_cos_pitch < 1.0))
    throw std::invalid_argument("EulerPlant: min_abs_cos_pitch = " + std::to_string(options.min_abs_cos_pitch) +
                                " must be in [0, 1)");
}

bool EulerPlant::near_singularity(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  return !(std::abs(std::cos(x(es::kEuler + 1))) >= options_.min_abs_cos_pitch);
}

void EulerPlant::rhs(double /*t*/, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> dxdt) const {
  if (near_singularity(x)) mark_singular_rhs_evaluated();
  dxdt = euler_plant_derivative(parameters(), x, held_input());
}

std::optional<std::string> EulerPlant::representation_error(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  if (!near_singularity(x)) return std::nullopt;
  std::ostringstream os;
  os << "Euler-angle singularity: |cos(pitch)| = " << std::abs(std::cos(x(es::kEuler + 1))) << " < "
     << options_.min_abs_cos_pitch << " at pitch = " << x(es::kEuler + 1) << " rad";
  return os.str();
}

Eigen::Vector3d EulerPlant::position_m(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  return x.segment<3>(es::kPosition);
}
Eigen::Vector3d EulerPlant::velocity_m_per_s(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  return x.segment<3>(es::kVelocity);
}
Eigen::Vector3d EulerPlant::body_rate_rad_per_s(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  return x.segment<3>(es::kBodyRate);
}
Quaternion EulerPlant::attitude_quaternion(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  return quaternion_from_euler(x.segment<3>(es::kEuler));
}
Eigen::Vector3d EulerPlant::euler_rad(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  return x.segment<3>(es::kEuler);
}

Eigen::VectorXd EulerPlant::rest_state(const Eigen::Vector3d& position_m,
                                       const Eigen::Vector3d& roll_pitch_yaw_rad) const {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(es::kSize);
  x.segment<3>(es::kPosition) = position_m;
  x.segment<3>(es::kEuler) = roll_pitch_yaw_rad;
  return x;
}

std::vector<std::string> EulerPlant::state_names() const {
  return {"x_m",        "y_m",        "z_m",        "roll_rad",    "pitch_rad",   "yaw_rad",
          "vx_m_per_s", "vy_m_per_s", "vz_m_per_s", "p_rad_per_s", "q_rad_per_s", "r_rad_per_s"};
}

}  // namespace qsddre::quadrotor
