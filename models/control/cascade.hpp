#pragma once
// The cascade of Section 6 shared by every controller: a translation law
// gives a world-frame acceleration command u_t (m/s^2); the thrust and the
// desired roll and pitch follow from it, the desired yaw is the reference's.
//
//   T_B        = m R3(q) . (u_t + g e3)                           (after Eq. 25)
//   theta_des  = atan((u1 cos psi + u2 sin psi) / (u3 + g))        Eq. (26)
//   phi_des    = asin((u1 sin psi - u2 cos psi) / |u_t + g e3|)    Eq. (27)
//
// Eq. (26) is the printed tan^-1 of the ratio (not atan2): the desired
// attitude stays upright when u3 + g < 0 (the thrust then goes negative).
// The Cobra manoeuvre (Section 7.2) replaces Eq. (26) by theta_des = pi/2 on
// its window (PitchOverride).

#include <Eigen/Core>

#include "models/quadrotor/parameters.hpp"

namespace qsddre::control {

/// Cobra manoeuvre (Section 7.2): theta_des = pitch_rad replaces Eq. (26)
/// for start_s <= t <= end_s.
struct PitchOverride {
  bool enabled = false;
  double start_s = 1.0;
  double end_s = 1.35;
  double pitch_rad = 1.5707963267948966;
  [[nodiscard]] bool active(double t_s) const { return enabled && t_s >= start_s && t_s <= end_s; }
};

struct CascadeSetpoint {
  double thrust_n = 0.0;
  double roll_des_rad = 0.0;
  double pitch_des_rad = 0.0;
  double yaw_des_rad = 0.0;
  bool pitch_override_active = false;
};

/// thrust_axis is R3 of the current attitude (world frame); plant gives m and g.
[[nodiscard]] CascadeSetpoint cascade_setpoint(const quadrotor::QuadrotorParameters& plant,
                                               const PitchOverride& pitch_override, double t_s,
                                               const Eigen::Vector3d& acceleration_command_m_per_s2,
                                               const Eigen::Vector3d& thrust_axis, double yaw_des_rad);

}  // namespace qsddre::control
