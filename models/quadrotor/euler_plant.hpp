#pragma once
// The 12-state Euler-angle plant, the conventional model the paper's PD and
// SMC baselines use (Section 7.1); layout in state_layout.hpp:
// [position_m | roll pitch yaw (ZYX) | velocity_m_per_s | p q r].
//
//   xi1' = xi1_dot                                     (world-frame velocity)
//   eta' = W(eta)^-1 nu2                               (ZYX kinematics)
//   xi1_dot' = (R3(eta) T_B - m g e3 - D xi1_dot) / m   Eqs. (7), (9)
//   nu2' = J^-1 (tau_B - nu2 x J nu2)                   Eq. (8)
//
// with R(eta) = Rz(yaw) Ry(pitch) Rx(roll) and nu2 = W(eta) eta'. Body rates
// are states (not Euler rates), so the dynamics are those of the quaternion
// plant and the two models agree wherever W is invertible.
//
// Singularity: W(eta)^-1 has 1/cos(pitch) entries and does not exist at
// pitch = +-90 deg (gimbal lock). The plant reports it instead of producing
// garbage: representation_error(x) names |cos(pitch)| when it falls below
// EulerPlantOptions::min_abs_cos_pitch, and rhs() marks
// singular_rhs_evaluated() when it was evaluated at such a state; the runner
// checks both and stops with status "euler-singularity". Threshold choice in
// papers/nekoo2022/choices.md.

#include "models/quadrotor/plant.hpp"
#include "models/quadrotor/state_layout.hpp"

namespace qsddre::quadrotor {

struct EulerPlantOptions {
  /// The representation is rejected when |cos(pitch)| < this (1e-2: pitch
  /// within 0.57 deg of +-90 deg, where W^-1 amplifies body rates 100-fold).
  double min_abs_cos_pitch = 1e-2;
};

/// W(eta) with nu2 = W(eta) eta' for ZYX angles [roll, pitch, yaw]:
/// [[1, 0, -s_theta], [0, c_phi, s_phi c_theta], [0, -s_phi, c_phi c_theta]].
[[nodiscard]] Eigen::Matrix3d euler_kinematic_matrix(const Eigen::Vector3d& roll_pitch_yaw_rad);
/// W(eta)^-1 (eta' = W^-1 nu2); defined for cos(pitch) != 0 only (the caller
/// checks; entries grow like 1/|cos(pitch)|).
[[nodiscard]] Eigen::Matrix3d inverse_euler_kinematic_matrix(const Eigen::Vector3d& roll_pitch_yaw_rad);

/// The Euler plant's x' as a plain function; precondition cos(pitch) != 0.
[[nodiscard]] EulerState euler_plant_derivative(const QuadrotorParameters& parameters, const EulerState& x,
                                                const ControlCommand& input);

class EulerPlant final : public QuadrotorPlant {
 public:
  /// Throws std::invalid_argument when min_abs_cos_pitch is not in [0, 1).
  explicit EulerPlant(const QuadrotorParameters& parameters = {}, const ActuatorLimits& limits = {},
                      const EulerPlantOptions& options = {});

  [[nodiscard]] PlantKind kind() const override { return PlantKind::Euler; }
  [[nodiscard]] std::string_view name() const override { return "euler"; }
  [[nodiscard]] int dimension() const override { return euler_state::kSize; }
  void rhs(double t, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> dxdt) const override;

  [[nodiscard]] std::optional<std::string> representation_error(
      const Eigen::Ref<const Eigen::VectorXd>& x) const override;
  [[nodiscard]] bool near_singularity(const Eigen::Ref<const Eigen::VectorXd>& x) const;
  [[nodiscard]] const EulerPlantOptions& options() const { return options_; }

  [[nodiscard]] Eigen::Vector3d position_m(const Eigen::Ref<const Eigen::VectorXd>& x) const override;
  [[nodiscard]] Eigen::Vector3d velocity_m_per_s(const Eigen::Ref<const Eigen::VectorXd>& x) const override;
  [[nodiscard]] Eigen::Vector3d body_rate_rad_per_s(const Eigen::Ref<const Eigen::VectorXd>& x) const override;
  [[nodiscard]] Quaternion attitude_quaternion(const Eigen::Ref<const Eigen::VectorXd>& x) const override;
  [[nodiscard]] Eigen::Vector3d euler_rad(const Eigen::Ref<const Eigen::VectorXd>& x) const override;
  [[nodiscard]] Eigen::VectorXd rest_state(const Eigen::Vector3d& position_m,
                                           const Eigen::Vector3d& roll_pitch_yaw_rad) const override;
  [[nodiscard]] std::vector<std::string> state_names() const override;

 private:
  EulerPlantOptions options_;
};

}  // namespace qsddre::quadrotor
