// Flight metrics against series whose values are computed by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "experiments/core/metrics.hpp"

namespace qe = qsddre::experiments;

namespace {
Eigen::Matrix3d pitch_rotation(double pitch_rad) {  // Ry(pitch), body -> world
  Eigen::Matrix3d r;
  r << std::cos(pitch_rad), 0, std::sin(pitch_rad), 0, 1, 0, -std::sin(pitch_rad), 0, std::cos(pitch_rad);
  return r;
}
}  // namespace

TEST(Metrics, HoverThrustEnergyIsMassGravityTime) {
  // Constant input: the trapezoid rule is exact, 0.468 * 9.81 * 10 = 45.9108.
  qe::FlightSamples s;
  const double hover_n = 0.468 * 9.81;
  for (int i = 0; i <= 1000; ++i)
    s.push_back(0.01 * i, Eigen::Vector3d(0, 0, 1), Eigen::Matrix3d::Identity(), hover_n, Eigen::Vector3d::Zero());
  const auto m = qe::compute_metrics(s, Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 1));
  EXPECT_NEAR(m.energy, 45.9108, 1e-9);  // exact up to summation round-off
  EXPECT_DOUBLE_EQ(m.position_error_mm, 0.0);
  EXPECT_DOUBLE_EQ(m.settle_time_s, 0.0);
  EXPECT_DOUBLE_EQ(m.peak_thrust_n, hover_n);
}

TEST(Metrics, EnergyUsesTheNormOfThrustAndTorques) {
  // Two samples 2 s apart, inputs [3, 4, 0, 0] then [0, 0, 0, 12] -> norms 5 and 12:
  // trapezoid 2 * (5 + 12) / 2 = 17.
  qe::FlightSamples s;
  s.push_back(0.0, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity(), 3.0, Eigen::Vector3d(4, 0, 0));
  s.push_back(2.0, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity(), 0.0, Eigen::Vector3d(0, 0, 12));
  const auto m = qe::compute_metrics(s, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX());
  EXPECT_DOUBLE_EQ(m.energy, 17.0);
  EXPECT_DOUBLE_EQ(m.peak_torque_nm, 12.0);
  EXPECT_DOUBLE_EQ(m.peak_thrust_n, 3.0);
}

TEST(Metrics, OvershootSettleAltitudeByHand) {
  // Along x from 0 to target 1 m: 0, 0.5, 1.1, 0.95, 1.01, 1.0 at t = 0..5 s.
  // Overshoot 0.1 m = 100 mm; band 2 % of 1 m = 20 mm: last sample outside is
  // 0.95 at t = 3, so settle time 4 s. z: 1, 2, 0.5, 1.5, 1, 1 -> loss 1.5, min 0.5.
  const double xs[] = {0, 0.5, 1.1, 0.95, 1.01, 1.0};
  const double zs[] = {1, 2, 0.5, 1.5, 1, 1};
  qe::FlightSamples s;
  for (int i = 0; i < 6; ++i)
    s.push_back(i, Eigen::Vector3d(xs[i], 0, zs[i]), Eigen::Matrix3d::Identity(), 1.0, Eigen::Vector3d::Zero());
  const auto m = qe::compute_metrics(s, Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1, 0, 1));
  EXPECT_NEAR(m.max_overshoot_mm, 100.0, 1e-9);  // 1e3 * (1.1 - 1) in double
  EXPECT_DOUBLE_EQ(m.settle_time_s, 4.0);
  EXPECT_DOUBLE_EQ(m.altitude_loss_m, 1.5);
  EXPECT_DOUBLE_EQ(m.min_altitude_m, 0.5);
  EXPECT_DOUBLE_EQ(m.position_error_mm, 0.0);
}

TEST(Metrics, NeverSettlingGivesNaN) {
  qe::FlightSamples s;
  s.push_back(0, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity(), 1, Eigen::Vector3d::Zero());
  s.push_back(1, Eigen::Vector3d(0.5, 0, 0), Eigen::Matrix3d::Identity(), 1, Eigen::Vector3d::Zero());
  const auto m = qe::compute_metrics(s, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX());
  EXPECT_TRUE(std::isnan(m.settle_time_s));
  EXPECT_NEAR(m.position_error_mm, 500.0, 1e-12);
}

TEST(Metrics, PeakPitchExceedsNinetyDegrees) {
  // Rotations about body y by 0, 60, 120 deg: the heading-plane pitch is the
  // rotation angle itself, so the peak is 120 deg (asin would fold it to 60).
  qe::FlightSamples s;
  for (int i = 0; i < 3; ++i)
    s.push_back(i, Eigen::Vector3d::Zero(), pitch_rotation(i * std::numbers::pi / 3), 1, Eigen::Vector3d::Zero());
  const auto m = qe::compute_metrics(s, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX());
  EXPECT_NEAR(m.peak_pitch_deg, 120.0, 1e-12);  // atan2 of exact sin/cos: round-off only
  EXPECT_NEAR(qe::heading_plane_pitch_rad(pitch_rotation(-0.3), 0.0), -0.3, 1e-15);
}

TEST(Metrics, RejectsEmptyOrRaggedSeries) {
  qe::FlightSamples s;
  EXPECT_THROW((void)qe::compute_metrics(s, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()), std::invalid_argument);
  s.push_back(0, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity(), 1, Eigen::Vector3d::Zero());
  s.thrust_n.push_back(2.0);
  EXPECT_THROW((void)qe::compute_metrics(s, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()), std::invalid_argument);
}
