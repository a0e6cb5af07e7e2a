#include "experiments/core/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace qsddre::experiments {

void FlightSamples::reserve(std::size_t n) {
  time_s.reserve(n);
  position_m.reserve(n);
  body_to_world.reserve(n);
  thrust_n.reserve(n);
  torque_nm.reserve(n);
}

void FlightSamples::push_back(double t_s, const Eigen::Vector3d& position, const Eigen::Matrix3d& rotation,
                              double thrust, const Eigen::Vector3d& torque) {
  time_s.push_back(t_s);
  position_m.push_back(position);
  body_to_world.push_back(rotation);
  thrust_n.push_back(thrust);
  torque_nm.push_back(torque);
}

double heading_plane_pitch_rad(const Eigen::Matrix3d& body_to_world, double heading_yaw_rad) {
  const Eigen::Vector3d body_x = body_to_world.col(0);
  const Eigen::Vector3d heading(std::cos(heading_yaw_rad), std::sin(heading_yaw_rad), 0.0);
  return std::atan2(-body_x.z(), body_x.dot(heading));
}

FlightMetrics compute_metrics(const FlightSamples& s, const Eigen::Vector3d& start_m, const Eigen::Vector3d& target_m,
                              const MetricsOptions& options) {
  const std::size_t n = s.time_s.size();
  if (n == 0) throw std::invalid_argument("compute_metrics: no samples");
  if (s.position_m.size() != n || s.body_to_world.size() != n || s.thrust_n.size() != n || s.torque_nm.size() != n)
    throw std::invalid_argument("compute_metrics: series of unequal length");

  FlightMetrics m;
  m.position_error_mm = 1e3 * (s.position_m.back() - target_m).norm();

  const auto input_norm = [&](std::size_t i) {
    return std::sqrt(s.thrust_n[i] * s.thrust_n[i] + s.torque_nm[i].squaredNorm());
  };
  for (std::size_t i = 1; i < n; ++i)
    m.energy += 0.5 * (s.time_s[i] - s.time_s[i - 1]) * (input_norm(i) + input_norm(i - 1));

  const Eigen::Vector3d travel = target_m - start_m;
  const double distance_m = travel.norm();
  double max_progress = -std::numeric_limits<double>::infinity();
  if (distance_m > 0.0) {
    const Eigen::Vector3d direction = travel / distance_m;
    for (const auto& p : s.position_m) max_progress = std::max(max_progress, (p - start_m).dot(direction));
    m.max_overshoot_mm = 1e3 * std::max(0.0, max_progress - distance_m);
  }

  // Settle time: scan backwards for the last sample outside the band.
  const double band_m = options.settle_band_fraction * distance_m;
  m.settle_time_s = s.time_s.front();
  bool settled = true;
  for (std::size_t i = n; i-- > 0;) {
    if ((s.position_m[i] - target_m).norm() > band_m) {
      if (i + 1 == n)
        settled = false;
      else
        m.settle_time_s = s.time_s[i + 1];
      break;
    }
  }
  if (!settled) m.settle_time_s = std::numeric_limits<double>::quiet_NaN();

  double running_max_z = -std::numeric_limits<double>::infinity();
  m.min_altitude_m = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    const double z = s.position_m[i].z();
    running_max_z = std::max(running_max_z, z);
    m.altitude_loss_m = std::max(m.altitude_loss_m, running_max_z - z);
    m.min_altitude_m = std::min(m.min_altitude_m, z);
    m.peak_pitch_deg =
        std::max(m.peak_pitch_deg, std::abs(heading_plane_pitch_rad(s.body_to_world[i], options.heading_yaw_rad)) *
                                       180.0 / std::numbers::pi);
    m.peak_thrust_n = std::max(m.peak_thrust_n, s.thrust_n[i]);
    m.peak_torque_nm = std::max(m.peak_torque_nm, s.torque_nm[i].norm());
  }
  return m;
}

}  // namespace qsddre::experiments
