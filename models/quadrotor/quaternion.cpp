#include "models/quadrotor/quaternion.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace qsddre::quadrotor {

namespace {
// |sin(pitch)| from which the inverse of Eq. (5) switches to its gimbal-lock
// branch: 1 - 4 eps, i.e. |cos(pitch)| < 4e-8, where the error of the generic
// formula (~eps / |cos(pitch)|) and of the lock branch (~|cos(pitch)|) meet.
constexpr double kGimbalLockSinPitch = 1.0 - 8.9e-16;
}  // namespace

Quaternion identity_quaternion() {
  return Quaternion(1.0, 0.0, 0.0, 0.0);
}

// Eq. (3)
Eigen::Matrix4d quaternion_product_matrix(const Quaternion& q) {
  Eigen::Matrix4d m;
  m << q(0), -q(1), -q(2), -q(3),  //
      q(1), q(0), -q(3), q(2),     //
      q(2), q(3), q(0), -q(1),     //
      q(3), -q(2), q(1), q(0);
  return m;
}

Quaternion quaternion_product(const Quaternion& q, const Quaternion& p) {
  return quaternion_product_matrix(q) * p;
}

// Eq. (2)
Quaternion quaternion_conjugate(const Quaternion& q) {
  return Quaternion(q(0), -q(1), -q(2), -q(3));
}

// R(q) as printed under Eq. (3)
Eigen::Matrix3d rotation_matrix(const Quaternion& q) {
  const double q0 = q(0), q1 = q(1), q2 = q(2), q3 = q(3);
  Eigen::Matrix3d r;
  r << q0 * q0 + q1 * q1 - q2 * q2 - q3 * q3, 2 * q1 * q2 - 2 * q0 * q3, 2 * q0 * q2 + 2 * q1 * q3,  //
      2 * q0 * q3 + 2 * q1 * q2, q0 * q0 - q1 * q1 + q2 * q2 - q3 * q3, 2 * q2 * q3 - 2 * q0 * q1,   //
      2 * q1 * q3 - 2 * q0 * q2, 2 * q0 * q1 + 2 * q2 * q3, q0 * q0 - q1 * q1 - q2 * q2 + q3 * q3;
  return r;
}

Eigen::Vector3d thrust_axis(const Quaternion& q) {
  const double q0 = q(0), q1 = q(1), q2 = q(2), q3 = q(3);
  return Eigen::Vector3d(2 * q0 * q2 + 2 * q1 * q3, 2 * q2 * q3 - 2 * q0 * q1, q0 * q0 - q1 * q1 - q2 * q2 + q3 * q3);
}

// Eq. (5)
Quaternion quaternion_from_euler(const Eigen::Vector3d& rpy) {
  const double cr = std::cos(0.5 * rpy(0)), sr = std::sin(0.5 * rpy(0));
  const double cp = std::cos(0.5 * rpy(1)), sp = std::sin(0.5 * rpy(1));
  const double cy = std::cos(0.5 * rpy(2)), sy = std::sin(0.5 * rpy(2));
  return canonical_hemisphere(Quaternion(cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy,
                                         cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy));
}

// Inverse of Eq. (5)
Eigen::Vector3d euler_from_quaternion(const Quaternion& q) {
  const double q0 = q(0), q1 = q(1), q2 = q(2), q3 = q(3);
  const double sin_pitch = std::clamp(2 * (q0 * q2 - q1 * q3), -1.0, 1.0);
  const double pitch = std::asin(sin_pitch);
  if (std::abs(sin_pitch) >= kGimbalLockSinPitch) {
    // Gimbal lock: both atan2 arguments are round-off; only yaw -+ roll is
    // defined. Roll = 0, yaw = 2 atan2(q3, q0) (from Eq. 5 at pitch = +-pi/2).
    return Eigen::Vector3d(0.0, pitch, std::remainder(2.0 * std::atan2(q3, q0), 2.0 * std::acos(-1.0)));
  }
  const double roll = std::atan2(2 * (q0 * q1 + q2 * q3), q0 * q0 - q1 * q1 - q2 * q2 + q3 * q3);
  const double yaw = std::atan2(2 * (q0 * q3 + q1 * q2), q0 * q0 + q1 * q1 - q2 * q2 - q3 * q3);
  return Eigen::Vector3d(roll, pitch, yaw);
}

Eigen::Matrix3d rotation_matrix_from_euler(const Eigen::Vector3d& rpy) {
  const double cr = std::cos(rpy(0)), sr = std::sin(rpy(0));
  const double cp = std::cos(rpy(1)), sp = std::sin(rpy(1));
  const double cy = std::cos(rpy(2)), sy = std::sin(rpy(2));
  Eigen::Matrix3d rx, ry, rz;
  rx << 1, 0, 0, 0, cr, -sr, 0, sr, cr;
  ry << cp, 0, sp, 0, 1, 0, -sp, 0, cp;
  rz << cy, -sy, 0, sy, cy, 0, 0, 0, 1;
  return rz * ry * rx;
}

Quaternion quaternion_from_rotation_matrix(const Eigen::Matrix3d& r) {
  // Shepperd: 4 q_i^2 for the four components; pivot on the largest.
  const double trace = r.trace();
  const double d0 = 1 + trace, d1 = 1 + 2 * r(0, 0) - trace, d2 = 1 + 2 * r(1, 1) - trace, d3 = 1 + 2 * r(2, 2) - trace;
  Quaternion q;
  if (d0 >= d1 && d0 >= d2 && d0 >= d3) {
    const double s = 2 * std::sqrt(d0);  // 4 q0
    q << 0.25 * s, (r(2, 1) - r(1, 2)) / s, (r(0, 2) - r(2, 0)) / s, (r(1, 0) - r(0, 1)) / s;
  } else if (d1 >= d2 && d1 >= d3) {
    const double s = 2 * std::sqrt(d1);  // 4 q1
    q << (r(2, 1) - r(1, 2)) / s, 0.25 * s, (r(0, 1) + r(1, 0)) / s, (r(0, 2) + r(2, 0)) / s;
  } else if (d2 >= d3) {
    const double s = 2 * std::sqrt(d2);  // 4 q2
    q << (r(0, 2) - r(2, 0)) / s, (r(0, 1) + r(1, 0)) / s, 0.25 * s, (r(1, 2) + r(2, 1)) / s;
  } else {
    const double s = 2 * std::sqrt(d3);  // 4 q3
    q << (r(1, 0) - r(0, 1)) / s, (r(0, 2) + r(2, 0)) / s, (r(1, 2) + r(2, 1)) / s, 0.25 * s;
  }
  return canonical_hemisphere(q.normalized());
}

// Eq. (1)
Quaternion quaternion_from_axis_angle(const Eigen::Vector3d& axis, double angle_rad) {
  const double norm = axis.norm();
  if (!(norm > 0.0) || !std::isfinite(norm) || !std::isfinite(angle_rad))
    throw std::invalid_argument("quaternion_from_axis_angle: axis must be finite and non-zero and angle finite");
  const Eigen::Vector3d v = std::sin(0.5 * angle_rad) / norm * axis;
  return canonical_hemisphere(Quaternion(std::cos(0.5 * angle_rad), v(0), v(1), v(2)));
}

AxisAngle axis_angle_from_quaternion(const Quaternion& q) {
  const Quaternion c = canonical_hemisphere(q);
  const Eigen::Vector3d v = c.tail<3>();
  const double sin_half = v.norm();
  AxisAngle out;
  out.angle_rad = 2.0 * std::atan2(sin_half, c(0));  // accurate at both ends of [0, pi]
  if (sin_half > 0.0) out.axis = v / sin_half;
  return out;
}

Quaternion normalized_quaternion(const Quaternion& q) {
  const double norm = q.norm();
  if (!(norm > 0.0) || !std::isfinite(norm))
    throw std::invalid_argument("normalized_quaternion: |q| must be finite and non-zero");
  return q / norm;
}

Quaternion canonical_hemisphere(const Quaternion& q) {
  return q(0) < 0.0 ? Quaternion(-q) : q;
}

Eigen::Matrix3d cross_product_matrix(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v(2), v(1), v(2), 0, -v(0), -v(1), v(0), 0;
  return m;
}

}  // namespace qsddre::quadrotor
