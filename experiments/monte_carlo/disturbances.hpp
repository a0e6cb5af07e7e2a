#pragma once
// What a campaign does to a flight besides its initial state and the
// controller's model: a wind-gust force on the plant, and noise on the
// state the controller sees. Both are decorators, so any plant and any
// controller take them (experiments/core/flight.hpp FlightConditions).
//
// Gust (the "1 - cos" discrete-gust shape): a world-frame force
//   F(t) = peak_force_n * direction * (1 - cos(2 pi (t - start_s) / duration_s)) / 2
// for start_s <= t <= start_s + duration_s, zero otherwise, added to the
// translational dynamics (Eq. 7) as F / m with the plant's true mass.
//
// Measurement noise: every compute() the controller gets
//   position + n_p, velocity + n_v, body rate + n_w,
//   attitude rotated by a small body-frame rotation n_a (quaternion plant:
//   q (x) [1, n_a / 2], renormalised; Euler plant: angles + n_a),
// each component white Gaussian with its standard deviation; the stream is
// seeded per run and restarts on reset(), so a run replays exactly. The
// plant itself integrates the true state.

#include <Eigen/Core>
#include <cstdint>
#include <memory>

#include "experiments/monte_carlo/random.hpp"
#include "models/control/controller.hpp"
#include "models/control/controller_stats.hpp"
#include "models/quadrotor/plant.hpp"

namespace qsddre::experiments {

struct WindGust {
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();  ///< unit, world frame
  double peak_force_n = 0.0;
  double start_s = 0.0;
  double duration_s = 1.0;
  [[nodiscard]] Eigen::Vector3d force_n(double t_s) const;
};

/// The wrapped plant with the gust force added; everything else delegated.
[[nodiscard]] std::unique_ptr<quadrotor::QuadrotorPlant> with_gust(std::unique_ptr<quadrotor::QuadrotorPlant> plant,
                                                                   const WindGust& gust);

struct MeasurementNoise {
  double position_m = 0.0;
  double velocity_m_per_s = 0.0;
  double attitude_rad = 0.0;
  double body_rate_rad_per_s = 0.0;
  [[nodiscard]] bool any() const {
    return position_m > 0.0 || velocity_m_per_s > 0.0 || attitude_rad > 0.0 || body_rate_rad_per_s > 0.0;
  }
};

/// The wrapped controller fed a noisy copy of the state; everything else delegated.
[[nodiscard]] std::unique_ptr<control::Controller> with_measurement_noise(
    std::unique_ptr<control::Controller> controller, const MeasurementNoise& noise, std::uint64_t seed);

}  // namespace qsddre::experiments
