#include "models/quadrotor/actuator_limits.hpp"

#include <cmath>
#include <sstream>

namespace qsddre::quadrotor {

std::string validation_error(const ActuatorLimits& limits) {
  std::ostringstream os;
  if (std::isnan(limits.min_thrust_n) || std::isnan(limits.max_thrust_n) ||
      !(limits.min_thrust_n <= limits.max_thrust_n))
    os << "thrust range [" << limits.min_thrust_n << ", " << limits.max_thrust_n << "] N must satisfy min <= max";
  else if (limits.max_torque_nm.hasNaN() || (limits.max_torque_nm.array() < 0.0).any())
    os << "max_torque_nm = [" << limits.max_torque_nm.transpose() << "] must be >= 0";
  return os.str();
}

namespace {
bool clip(double& value, double lower, double upper) {
  if (value < lower) {
    value = lower;
    return true;
  }
  if (value > upper) {
    value = upper;
    return true;
  }
  return false;
}
}  // namespace

SaturationFlags saturate(const ActuatorLimits& limits, ControlCommand& command) {
  SaturationFlags flags;
  if (!limits.enabled) return flags;
  flags.thrust = clip(command.thrust_n, limits.min_thrust_n, limits.max_thrust_n);
  flags.torque_x = clip(command.torque_nm(0), -limits.max_torque_nm(0), limits.max_torque_nm(0));
  flags.torque_y = clip(command.torque_nm(1), -limits.max_torque_nm(1), limits.max_torque_nm(1));
  flags.torque_z = clip(command.torque_nm(2), -limits.max_torque_nm(2), limits.max_torque_nm(2));
  return flags;
}

}  // namespace qsddre::quadrotor
