#pragma once
// The 13-state quaternion plant of the paper, Eq. (9); layout in
// state_layout.hpp: [position_m | q0..q3 | velocity_m_per_s | p q r].
//
//   xi1' = xi1_dot                                   (world-frame velocity)
//   q'   = 1/2 Q(q) [0; nu2]                          Eq. (4)
//   xi1_dot' = (R3(q) T_B - m g e3 - D xi1_dot) / m   Eqs. (7), (9)
//   nu2' = J^-1 (tau_B - nu2 x J nu2)                 Eq. (8)
//
// Position rate: Eq. (9) prints R(q) v1 (v1 a body-frame velocity, Eq. 6)
// but its state vector holds xi1_dot, the world-frame velocity, and its
// velocity equation is written for xi1_dot. With world velocity as the state
// the position rate is the velocity itself; R(q) xi1_dot would rotate an
// already world-frame vector a second time. We implement xi1' = xi1_dot
// (papers/nekoo2022/choices.md, "Eq. (9) position rate").
//
// The quaternion is integrated as four free coordinates (its norm drifts
// with the integrator's error); the runner's renormalisation policy
// projects it back (renormalise()).

#include "models/quadrotor/plant.hpp"
#include "models/quadrotor/sdc_factorisation.hpp"
#include "models/quadrotor/state_layout.hpp"

namespace qsddre::quadrotor {

/// Eq. (9) as a plain function: x' for state x under input u. No allocation.
[[nodiscard]] QuaternionState quaternion_plant_derivative(const QuadrotorParameters& parameters,
                                                          const QuaternionState& x, const ControlCommand& input);

class QuaternionPlant final : public QuadrotorPlant {
 public:
  explicit QuaternionPlant(const QuadrotorParameters& parameters = {}, const ActuatorLimits& limits = {});

  [[nodiscard]] PlantKind kind() const override { return PlantKind::Quaternion; }
  [[nodiscard]] std::string_view name() const override { return "quaternion"; }
  [[nodiscard]] int dimension() const override { return quaternion_state::kSize; }
  /// Eq. (9) with the held input.
  void rhs(double t, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> dxdt) const override;

  void renormalise(Eigen::Ref<Eigen::VectorXd> x) const override;

  [[nodiscard]] Eigen::Vector3d position_m(const Eigen::Ref<const Eigen::VectorXd>& x) const override;
  [[nodiscard]] Eigen::Vector3d velocity_m_per_s(const Eigen::Ref<const Eigen::VectorXd>& x) const override;
  [[nodiscard]] Eigen::Vector3d body_rate_rad_per_s(const Eigen::Ref<const Eigen::VectorXd>& x) const override;
  [[nodiscard]] Quaternion attitude_quaternion(const Eigen::Ref<const Eigen::VectorXd>& x) const override;
  [[nodiscard]] Eigen::Vector3d euler_rad(const Eigen::Ref<const Eigen::VectorXd>& x) const override;
  [[nodiscard]] Eigen::VectorXd rest_state(const Eigen::Vector3d& position_m,
                                           const Eigen::Vector3d& roll_pitch_yaw_rad) const override;
  [[nodiscard]] std::vector<std::string> state_names() const override;

  /// Section 6 factorisations at x (see sdc_factorisation.hpp).
  [[nodiscard]] SubsystemSdc translation_sdc(const QuaternionState& x, const SdcOptions& options = {}) const {
    return quadrotor::translation_sdc(parameters(), x, options);
  }
  [[nodiscard]] SubsystemSdc orientation_sdc(const QuaternionState& x, const SdcOptions& options = {}) const {
    return quadrotor::orientation_sdc(parameters(), x, options);
  }
};

}  // namespace qsddre::quadrotor
