#pragma once
// The translational (Eq. 7, with the drag D of Eq. 9) and rotational (Eq. 8)
// dynamics both plants share; they differ only in the attitude representation.

#include <Eigen/Core>

#include "models/quadrotor/parameters.hpp"

namespace qsddre::quadrotor {

/// xi1'' = (R3 T_B - m g e3 - D xi1') / m, world frame (Eqs. 7 and 9), m/s^2.
/// thrust_axis_world is R3, the body z axis in world coordinates.
[[nodiscard]] Eigen::Vector3d translational_acceleration(const QuadrotorParameters& parameters,
                                                         const Eigen::Vector3d& thrust_axis_world, double thrust_n,
                                                         const Eigen::Vector3d& velocity_m_per_s);

/// nu2' = J^-1 (tau_B - nu2 x J nu2), body frame (Eq. 8), rad/s^2.
[[nodiscard]] Eigen::Vector3d angular_acceleration(const QuadrotorParameters& parameters,
                                                   const Eigen::Vector3d& body_rate_rad_per_s,
                                                   const Eigen::Vector3d& torque_nm);

}  // namespace qsddre::quadrotor
