#pragma once
// Quaternion algebra of the paper, Section 2 (Eqs. 1-5).
//
// Conventions (tested in tests/models/test_quaternion.cpp):
// - Order: scalar first, q = [q0, q1, q2, q3] = [cos(theta/2), r sin(theta/2)]
//   (Eq. 1), r the unit rotation axis, theta the angle.
// - Product: Hamilton, q (x) p = Q(q) p with Q(q) of Eq. (3) (i j = k).
// - Frames: q rotates body -> world:
//     v_world = R(q) v_body = vec(q (x) [0; v_body] (x) q*),
//   R(q) as printed under Eq. (3). Its last column R3(q) is the thrust axis
//   in world coordinates (Eq. 7). World z points up (gravity is -g e3).
// - Hemisphere: q and -q are the same rotation. The canonical
//   representative has q0 >= 0 (the paper's choice after Eq. 1). Functions
//   that construct a quaternion (from Euler angles, axis-angle, a rotation
//   matrix) return the canonical one; product, conjugate, normalisation and
//   the plant's kinematics do not canonicalise (an integrated attitude path
//   is continuous and may cross q0 = 0).
// - Euler angles: ZYX, stored [roll phi, pitch theta, yaw psi] (rad):
//   R = Rz(psi) Ry(theta) Rx(phi), i.e. yaw about world z, then pitch about
//   the new y, then roll about the new x. Eq. (5) and its inverse.
// All functions assume a unit quaternion where a rotation is meant.

#include <Eigen/Core>

namespace qsddre::quadrotor {

using Quaternion = Eigen::Vector4d;  ///< [q0, q1, q2, q3], scalar first

/// The identity rotation [1, 0, 0, 0].
[[nodiscard]] Quaternion identity_quaternion();

/// Q(q) of Eq. (3): q (x) p = Q(q) p.
[[nodiscard]] Eigen::Matrix4d quaternion_product_matrix(const Quaternion& q);

/// Hamilton product q (x) p, Eq. (3).
[[nodiscard]] Quaternion quaternion_product(const Quaternion& q, const Quaternion& p);

/// q* = [q0; -q_v], Eq. (2); the inverse of a unit quaternion.
[[nodiscard]] Quaternion quaternion_conjugate(const Quaternion& q);

/// R(q) as printed under Eq. (3): v_world = R(q) v_body.
[[nodiscard]] Eigen::Matrix3d rotation_matrix(const Quaternion& q);

/// R3(q), the last column of R(q): the body z (thrust) axis in world axes.
[[nodiscard]] Eigen::Vector3d thrust_axis(const Quaternion& q);

/// Eq. (5): ZYX Euler angles [roll, pitch, yaw] (rad) -> canonical quaternion.
[[nodiscard]] Quaternion quaternion_from_euler(const Eigen::Vector3d& roll_pitch_yaw_rad);

/// Inverse of Eq. (5), the paper's atan2/asin formula; the asin argument is
/// clamped to [-1, 1] so round-off never yields NaN. Pitch in [-pi/2, pi/2],
/// roll and yaw in [-pi, pi]. Same result for q and -q. At gimbal lock
/// (|sin(pitch)| within 4 eps of 1), where only yaw -+ roll is defined and the
/// formula's atan2 arguments are pure round-off, it returns roll = 0 and
/// yaw = 2 atan2(q3, q0).
[[nodiscard]] Eigen::Vector3d euler_from_quaternion(const Quaternion& q);

/// R = Rz(yaw) Ry(pitch) Rx(roll), computed from the elementary rotations
/// (independently of the quaternion path).
[[nodiscard]] Eigen::Matrix3d rotation_matrix_from_euler(const Eigen::Vector3d& roll_pitch_yaw_rad);

/// Canonical quaternion of a rotation matrix (Shepperd's method: the largest
/// of the four diagonal combinations is the pivot, so it is accurate for every
/// rotation).
[[nodiscard]] Quaternion quaternion_from_rotation_matrix(const Eigen::Matrix3d& rotation);

/// Eq. (1): rotation of angle_rad about axis (normalised here; throws
/// std::invalid_argument when the axis is zero or not finite). Canonical.
[[nodiscard]] Quaternion quaternion_from_axis_angle(const Eigen::Vector3d& axis, double angle_rad);

struct AxisAngle {
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  ///< unit vector
  double angle_rad = 0.0;                           ///< in [0, pi]
};

/// Inverse of Eq. (1) for the canonical representative of q (so the angle
/// is in [0, pi]); for the identity the axis is e_x.
[[nodiscard]] AxisAngle axis_angle_from_quaternion(const Quaternion& q);

/// q / |q|. Throws std::invalid_argument when |q| is zero or not finite.
[[nodiscard]] Quaternion normalized_quaternion(const Quaternion& q);

/// q with q0 >= 0: -q when q0 < 0, q otherwise (q0 = 0 is left as it is).
[[nodiscard]] Quaternion canonical_hemisphere(const Quaternion& q);

/// [v x], the matrix with [v x] w = v x w.
[[nodiscard]] Eigen::Matrix3d cross_product_matrix(const Eigen::Vector3d& v);

}  // namespace qsddre::quadrotor
