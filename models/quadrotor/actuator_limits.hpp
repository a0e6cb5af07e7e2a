#pragma once
// Actuator limits, an option of the plant (off by default: the paper's
// scenarios are unconstrained). When enabled, the runner clips every
// commanded input to the limits before holding it and counts the clipped
// channels; the logged command is the applied (clipped) one.

#include <Eigen/Core>
#include <limits>
#include <string>

#include "models/quadrotor/plant_input.hpp"

namespace qsddre::quadrotor {

struct ActuatorLimits {
  bool enabled = false;
  double min_thrust_n = 0.0;                                      ///< T_B lower bound, N
  double max_thrust_n = std::numeric_limits<double>::infinity();  ///< T_B upper bound, N
  /// Symmetric bound |tau_i| <= max_torque_nm(i) per body axis, N m.
  Eigen::Vector3d max_torque_nm = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
};

/// Empty when usable; otherwise names the field and its value.
[[nodiscard]] std::string validation_error(const ActuatorLimits& limits);

/// Which channels a saturation clipped.
struct SaturationFlags {
  bool thrust = false;
  bool torque_x = false;
  bool torque_y = false;
  bool torque_z = false;
  [[nodiscard]] bool any() const { return thrust || torque_x || torque_y || torque_z; }
};

/// Clips command in place to the limits (no-op when disabled); returns the
/// clipped channels. A non-finite command is left as it is (the runner
/// rejects it with its own status).
SaturationFlags saturate(const ActuatorLimits& limits, ControlCommand& command);

}  // namespace qsddre::quadrotor
