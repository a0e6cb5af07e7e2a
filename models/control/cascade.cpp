#include "models/control/cascade.hpp"

#include <algorithm>
#include <cmath>

namespace qsddre::control {

CascadeSetpoint cascade_setpoint(const quadrotor::QuadrotorParameters& plant, const PitchOverride& pitch_override,
                                 double t_s, const Eigen::Vector3d& u, const Eigen::Vector3d& thrust_axis,
                                 double yaw_des_rad) {
  const double m = plant.mass_kg;
  const double g = plant.gravity_m_per_s2;
  const Eigen::Vector3d specific_force = u + g * Eigen::Vector3d::UnitZ();
  CascadeSetpoint s;
  s.yaw_des_rad = yaw_des_rad;
  s.thrust_n = m * thrust_axis.dot(specific_force);  // the cascade thrust formula after Eq. (25)
  const double c = std::cos(yaw_des_rad);
  const double sn = std::sin(yaw_des_rad);
  const double pitch_numerator = u.x() * c + u.y() * sn;
  const double pitch_denominator = u.z() + g;
  // Eq. (26); 0/0 (no specific force at all) keeps the attitude level.
  s.pitch_des_rad =
      (pitch_numerator == 0.0 && pitch_denominator == 0.0) ? 0.0 : std::atan(pitch_numerator / pitch_denominator);
  const double force_norm = specific_force.norm();
  // Eq. (27); the asin argument is bounded by 1 in exact arithmetic, clamped for round-off.
  s.roll_des_rad = force_norm > 0.0 ? std::asin(std::clamp((u.x() * sn - u.y() * c) / force_norm, -1.0, 1.0)) : 0.0;
  if (pitch_override.active(t_s)) {  // Section 7.2: replaces Eq. (26)
    s.pitch_des_rad = pitch_override.pitch_rad;
    s.pitch_override_active = true;
  }
  return s;
}

}  // namespace qsddre::control
