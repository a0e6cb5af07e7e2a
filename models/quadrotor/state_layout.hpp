#pragma once
// State vector layouts of the two plants (fixed; every module indexes through
// these constants, never through bare numbers).
//
// Quaternion plant, 13 states (paper Eq. 9):
//   [ position_m (world, 3) | quaternion q0 q1 q2 q3 (scalar first, body->world, 4)
//   | velocity_m_per_s (world, 3) | body_rate_rad_per_s p q r (body, 3) ]
// Euler-angle plant, 12 states (ZYX: yaw, then pitch, then roll):
//   [ position_m (world, 3) | roll pitch yaw _rad (3)
//   | velocity_m_per_s (world, 3) | body_rate_rad_per_s p q r (body, 3) ]
// Both plants share the translational (Eq. 7) and rotational (Eq. 8)
// dynamics; they differ only in how attitude is represented and propagated.

#include <Eigen/Core>

namespace qsddre::quadrotor {

namespace quaternion_state {
inline constexpr int kPosition = 0;
inline constexpr int kQuaternion = 3;
inline constexpr int kVelocity = 7;
inline constexpr int kBodyRate = 10;
inline constexpr int kSize = 13;
}  // namespace quaternion_state

namespace euler_state {
inline constexpr int kPosition = 0;
inline constexpr int kEuler = 3;  ///< roll, pitch, yaw (rad)
inline constexpr int kVelocity = 6;
inline constexpr int kBodyRate = 9;
inline constexpr int kSize = 12;
}  // namespace euler_state

using QuaternionState = Eigen::Matrix<double, quaternion_state::kSize, 1>;
using EulerState = Eigen::Matrix<double, euler_state::kSize, 1>;

}  // namespace qsddre::quadrotor
