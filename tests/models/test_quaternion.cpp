// Quaternion conventions (models/quadrotor/quaternion.hpp): references are the
// elementary rotation matrices, Eigen's own quaternion class, and algebraic
// identities, never the functions under test alone.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "models/quadrotor/quaternion.hpp"
#include "tests/common/eigen_matchers.hpp"

namespace qsddre::quadrotor {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Round-off of a few double operations on unit-size quantities.
constexpr double kRoundOff = 1e-14;

Quaternion random_unit_quaternion(std::mt19937& rng) {
  std::normal_distribution<double> normal;
  return normalized_quaternion(Quaternion(normal(rng), normal(rng), normal(rng), normal(rng)));
}

TEST(Quaternion, ProductMatchesEigenHamiltonProduct) {
  std::mt19937 rng(1);
  for (int i = 0; i < 20; ++i) {
    const Quaternion q = random_unit_quaternion(rng), p = random_unit_quaternion(rng);
    const Eigen::Quaterniond eq(q(0), q(1), q(2), q(3)), ep(p(0), p(1), p(2), p(3));
    const Eigen::Quaterniond product = eq * ep;  // Eigen: Hamilton, w first in the constructor
    EXPECT_MATRIX_NEAR(quaternion_product(q, p), Quaternion(product.w(), product.x(), product.y(), product.z()),
                       kRoundOff);
  }
}

TEST(Quaternion, BasisProductsFollowHamilton) {
  const Quaternion i(0, 1, 0, 0), j(0, 0, 1, 0), k(0, 0, 0, 1);
  EXPECT_MATRIX_NEAR(quaternion_product(i, j), k, 0.0);  // exact: products of 0 and 1
  EXPECT_MATRIX_NEAR(quaternion_product(j, k), i, 0.0);
  EXPECT_MATRIX_NEAR(quaternion_product(i, i), Quaternion(-1, 0, 0, 0), 0.0);
}

TEST(Quaternion, RotationMatrixIsSandwichProductBodyToWorld) {
  std::mt19937 rng(2);
  for (int i = 0; i < 20; ++i) {
    const Quaternion q = random_unit_quaternion(rng);
    const Eigen::Vector3d v_body(0.3, -1.2, 0.7);
    const Quaternion sandwich = quaternion_product(
        quaternion_product(q, Quaternion(0, v_body(0), v_body(1), v_body(2))), quaternion_conjugate(q));
    EXPECT_MATRIX_NEAR(rotation_matrix(q) * v_body, sandwich.tail<3>(), kRoundOff);
    EXPECT_MATRIX_NEAR(thrust_axis(q), rotation_matrix(q).col(2), kRoundOff);
    EXPECT_MATRIX_NEAR(rotation_matrix(q) * rotation_matrix(q).transpose(), Eigen::Matrix3d::Identity(), kRoundOff);
    EXPECT_NEAR(rotation_matrix(q).determinant(), 1.0, kRoundOff);
  }
}

TEST(Quaternion, QAndMinusQGiveTheSameRotation) {
  std::mt19937 rng(3);
  for (int i = 0; i < 20; ++i) {
    const Quaternion q = random_unit_quaternion(rng);
    EXPECT_MATRIX_NEAR(rotation_matrix(-q), rotation_matrix(q), 0.0);  // quadratic in q: bitwise equal
    EXPECT_MATRIX_NEAR(euler_from_quaternion(-q), euler_from_quaternion(q), kRoundOff);
    EXPECT_GE(canonical_hemisphere(q)(0), 0.0);
    EXPECT_GE(canonical_hemisphere(-q)(0), 0.0);
  }
}

TEST(Quaternion, EulerEq5MatchesElementaryRotations) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> angle(-kPi, kPi), pitch(-0.49 * kPi, 0.49 * kPi);
  for (int i = 0; i < 50; ++i) {
    const Eigen::Vector3d rpy(angle(rng), pitch(rng), angle(rng));
    const Quaternion q = quaternion_from_euler(rpy);
    EXPECT_GE(q(0), 0.0);
    EXPECT_NEAR(q.norm(), 1.0, kRoundOff);
    EXPECT_MATRIX_NEAR(rotation_matrix(q), rotation_matrix_from_euler(rpy), kRoundOff);
    // Euler -> quaternion -> Euler; pitch away from +-90 deg, where the
    // inverse is well conditioned (asin'(x) = 1/cos(pitch) <= 32 here).
    EXPECT_MATRIX_NEAR(euler_from_quaternion(q), rpy, 1e-12);
    // rotation matrix -> quaternion -> rotation matrix
    EXPECT_MATRIX_NEAR(quaternion_from_rotation_matrix(rotation_matrix(q)), q, kRoundOff);
  }
}

TEST(Quaternion, EulerInverseClampsAtGimbalLock) {
  // Pitch exactly 90 deg: the asin argument rounds to slightly above 1
  // without the clamp; the result must be finite and give the same rotation.
  const Eigen::Vector3d rpy(0.3, kPi / 2, -0.4);
  const Quaternion q = quaternion_from_euler(rpy);
  const Eigen::Vector3d back = euler_from_quaternion(q);
  ASSERT_TRUE(back.allFinite());
  EXPECT_NEAR(back(1), kPi / 2, 1e-7);  // asin near 1 loses half the digits: sqrt(eps) ~ 1.5e-8 rad
  // At gimbal lock the roll-yaw split is not unique; the rotation is, to the
  // accuracy of the recovered pitch.
  EXPECT_MATRIX_NEAR(rotation_matrix_from_euler(back), rotation_matrix(q), 1e-7);
}

TEST(Quaternion, AxisAngleRoundTripAndEq1) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle(0.0, kPi);
  std::normal_distribution<double> normal;
  for (int i = 0; i < 20; ++i) {
    const Eigen::Vector3d axis = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
    const double theta = angle(rng);
    const Quaternion q = quaternion_from_axis_angle(axis, theta);
    // Independent reference: Eigen's AngleAxis rotation matrix.
    EXPECT_MATRIX_NEAR(rotation_matrix(q), Eigen::AngleAxisd(theta, axis).toRotationMatrix(), kRoundOff);
    const AxisAngle back = axis_angle_from_quaternion(q);
    EXPECT_NEAR(back.angle_rad, theta, 1e-13);   // atan2 form: accurate over [0, pi]
    EXPECT_MATRIX_NEAR(back.axis, axis, 1e-12);  // 1/sin(theta/2) amplification, theta >= ~1e-3 here
  }
  // An angle beyond pi comes back canonical: 2 pi - theta about -axis.
  const AxisAngle wrapped = axis_angle_from_quaternion(quaternion_from_axis_angle(Eigen::Vector3d::UnitZ(), 1.5 * kPi));
  EXPECT_NEAR(wrapped.angle_rad, 0.5 * kPi, kRoundOff);
  EXPECT_MATRIX_NEAR(wrapped.axis, Eigen::Vector3d(-Eigen::Vector3d::UnitZ()), kRoundOff);
  EXPECT_THROW((void)quaternion_from_axis_angle(Eigen::Vector3d::Zero(), 1.0), std::invalid_argument);
}

TEST(Quaternion, ConjugateInvertsAndNormalisationThrowsOnZero) {
  std::mt19937 rng(6);
  const Quaternion q = random_unit_quaternion(rng);
  EXPECT_MATRIX_NEAR(quaternion_product(q, quaternion_conjugate(q)), identity_quaternion(), kRoundOff);
  EXPECT_MATRIX_NEAR(normalized_quaternion(3.0 * q), q, kRoundOff);
  EXPECT_THROW((void)normalized_quaternion(Quaternion::Zero()), std::invalid_argument);
}

TEST(Quaternion, CrossProductMatrix) {
  const Eigen::Vector3d a(1.0, -2.0, 0.5), b(0.3, 0.2, -1.0);
  EXPECT_MATRIX_NEAR(cross_product_matrix(a) * b, a.cross(b), kRoundOff);
}

}  // namespace
}  // namespace qsddre::quadrotor
