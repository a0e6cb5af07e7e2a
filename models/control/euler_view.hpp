#pragma once
// The 12-state Euler-angle plant state as the Euler baselines read it
// (euler_pd_controller.hpp, euler_smc_controller.hpp): e_t = p - p_des,
// e_t' = v - v_des (world frame); eta = [roll, pitch, yaw],
// eta' = W(eta)^-1 nu2 (Euler rates), e_o = eta - eta_des (yaw error wrapped
// to (-pi, pi]), e_o' = eta' (desired rates zero).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "models/control/cascade.hpp"

namespace qsddre::control {

struct EulerView {
  Eigen::Vector3d position, eta, velocity, body_rate, eta_rate;
  Eigen::Matrix3d rotation;
};

/// The view of an Euler-plant state (models/quadrotor/state_layout.hpp).
[[nodiscard]] EulerView euler_view(const Eigen::Ref<const Eigen::VectorXd>& state);

/// e_o = eta - eta_des with the yaw error wrapped to (-pi, pi].
[[nodiscard]] Eigen::Vector3d attitude_error(const Eigen::Vector3d& eta, const CascadeSetpoint& setpoint);

/// The diagnostics both baselines log: the cascade's setpoint.
[[nodiscard]] std::vector<std::string> euler_setpoint_diagnostic_names();
void write_euler_setpoint_diagnostics(const CascadeSetpoint& setpoint, Eigen::Ref<Eigen::VectorXd> diagnostics);

}  // namespace qsddre::control
