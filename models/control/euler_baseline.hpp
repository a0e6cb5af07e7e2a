#pragma once
// What the Euler-angle baselines of Section 7.1 (EulerPdController,
// EulerSmcController) share: the plant they fly (the 12-state Euler model),
// the controller's model of it, the cascade with its pitch override, the
// diagnostics they log (the cascade's setpoint) and the view of the state
// both laws read.
//
// Notation: e_t = p - p_des, e_t' = v - v_des (world frame);
// eta = [roll, pitch, yaw], eta_des from the cascade, eta' = W(eta)^-1 nu2
// (Euler rates), e_o = eta - eta_des (yaw error wrapped to (-pi, pi]),
// e_o' = eta' (desired rates zero).
// Near pitch = +-90 deg W^-1 does not exist: the Euler plant stops the run
// (euler-singularity) before the controller is asked there.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "models/control/cascade.hpp"
#include "models/control/controller.hpp"
#include "models/quadrotor/parameters.hpp"

namespace qsddre::control {

/// An Euler-plant state as the baselines read it (models/quadrotor/state_layout.hpp).
struct EulerView {
  Eigen::Vector3d position, eta, velocity, body_rate, eta_rate;
  Eigen::Matrix3d rotation;
};

class EulerBaseline : public Controller {
 public:
  [[nodiscard]] PlantKind plant_kind() const final { return PlantKind::Euler; }
  /// roll_des_rad, pitch_des_rad, pitch_override_active: the cascade's setpoint.
  [[nodiscard]] std::vector<std::string> diagnostic_names() const final;

 protected:
  /// plant: the controller's model (m and g of the cascade; the SMC law also reads D and J).
  EulerBaseline(const quadrotor::QuadrotorParameters& plant, const PitchOverride& pitch_override)
      : plant_(plant), pitch_override_(pitch_override) {}

  [[nodiscard]] const quadrotor::QuadrotorParameters& plant_model() const { return plant_; }
  [[nodiscard]] static EulerView view(const Eigen::Ref<const Eigen::VectorXd>& state);
  /// The cascade's setpoint for the acceleration command u_t at the view's
  /// attitude (cascade.hpp), written to diagnostics.
  CascadeSetpoint setpoint(double t_s, const Eigen::Vector3d& u_t, const EulerView& v, double yaw_des_rad,
                           Eigen::Ref<Eigen::VectorXd> diagnostics) const;
  /// e_o = eta - eta_des with the yaw error wrapped to (-pi, pi].
  [[nodiscard]] static Eigen::Vector3d attitude_error(const Eigen::Vector3d& eta, const CascadeSetpoint& setpoint);

 private:
  quadrotor::QuadrotorParameters plant_;
  PitchOverride pitch_override_;
};

}  // namespace qsddre::control
