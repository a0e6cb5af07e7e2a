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

#include "models/control/controller_options.hpp"

namespace qsddre::control {

struct CascadeSetpoint {
  double thrust_n = 0.0;
  double roll_des_rad = 0.0;
  double pitch_des_rad = 0.0;
  double yaw_des_rad = 0.0;
  bool pitch_override_active = false;
};

/// thrust_axis is R3 of the current attitude (world frame).
[[nodiscard]] CascadeSetpoint cascade_setpoint(const ControllerOptions& options, double t_s,
                                               const Eigen::Vector3d& acceleration_command_m_per_s2,
                                               const Eigen::Vector3d& thrust_axis, double yaw_des_rad);

}  // namespace qsddre::control
