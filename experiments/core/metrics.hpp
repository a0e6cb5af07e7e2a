#pragma once
// Figures of merit of one closed-loop flight (paper Table I and Section 7.2),
// computed from the logged series (one entry per logged sample, in time
// order; the last sample is taken to be at tf).
//
// Definitions (see papers/nekoo2022/README.md):
//  - position_error_mm: ||p(tf) - p_target|| (Table I "position error").
//  - energy: integral over [t0, tf] of ||[T_B, tau_x, tau_y, tau_z]|| dt by
//    the trapezoid rule on the logged samples (Table I "energy"; hover thrust
//    alone over 10 s gives 0.468 * 9.81 * 10 = 45.91).
//  - max_overshoot_mm: with d the unit vector from start to target, the
//    largest excursion of (p - p_start) . d beyond ||p_target - p_start||
//    (0 when the approach never passes the target along d).
//  - settle_time_s: the first time after which ||p - p_target|| stays within
//    settle_band_fraction (default 2 %) of ||p_target - p_start||; NaN if it
//    never settles.
//  - peak_pitch_deg: largest |pitch| where pitch = atan2(-x_b . e3, x_b . h),
//    x_b the body x axis in the world frame and h = [cos psi, sin psi, 0] the
//    desired heading. For zero roll and yaw = psi it equals the ZYX pitch
//    angle (positive pitch tilts thrust towards +h, Eq. 26) and it keeps
//    growing past 90 deg when the nose goes over the vertical (no asin).
//  - min_altitude_m: min z. altitude_loss_m: largest drop of z below its
//    running maximum (the fall during the Cobra).
//  - peak_thrust_n: max T_B; peak_torque_nm: max ||tau_B||.

#include <Eigen/Core>
#include <vector>

namespace qsddre::experiments {

struct FlightSamples {
  std::vector<double> time_s;
  std::vector<Eigen::Vector3d> position_m;
  std::vector<Eigen::Matrix3d> body_to_world;  ///< rotation matrix R (body -> world) per sample
  std::vector<double> thrust_n;
  std::vector<Eigen::Vector3d> torque_nm;

  void reserve(std::size_t n);
  void push_back(double t_s, const Eigen::Vector3d& position, const Eigen::Matrix3d& rotation, double thrust,
                 const Eigen::Vector3d& torque);
  [[nodiscard]] std::size_t size() const { return time_s.size(); }
};

struct FlightMetrics {
  double position_error_mm = 0.0;
  double energy = 0.0;
  double max_overshoot_mm = 0.0;
  double settle_time_s = 0.0;
  double peak_pitch_deg = 0.0;
  double min_altitude_m = 0.0;
  double altitude_loss_m = 0.0;
  double peak_thrust_n = 0.0;
  double peak_torque_nm = 0.0;
};

struct MetricsOptions {
  double settle_band_fraction = 0.02;  ///< settle band, fraction of the start-target distance
  double heading_yaw_rad = 0.0;        ///< psi defining the pitch plane
};

/// Throws std::invalid_argument when the series are empty or of unequal length.
[[nodiscard]] FlightMetrics compute_metrics(const FlightSamples& samples, const Eigen::Vector3d& start_m,
                                            const Eigen::Vector3d& target_m, const MetricsOptions& options = {});

/// The pitch of the body x axis in the heading plane, rad, in (-pi, pi].
[[nodiscard]] double heading_plane_pitch_rad(const Eigen::Matrix3d& body_to_world, double heading_yaw_rad);

}  // namespace qsddre::experiments
