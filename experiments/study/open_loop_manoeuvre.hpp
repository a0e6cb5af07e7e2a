#pragma once
// A smooth open-loop input schedule for integrator studies: thrust around
// hover and body torques that are sums of sines, whatever the state. Smooth
// in t, so between zero-order-hold updates the plant's right-hand side is
// smooth and integrators show their nominal order.

#include "models/control/controller.hpp"
#include "models/quadrotor/parameters.hpp"

namespace qsddre::experiments {

class OpenLoopManoeuvre final : public control::Controller {
 public:
  /// torque_amplitude_nm: peak of each torque channel (default tumbles the
  /// default quadrotor through tens of degrees per second).
  explicit OpenLoopManoeuvre(const quadrotor::QuadrotorParameters& parameters, double torque_amplitude_nm = 2e-2);

  [[nodiscard]] std::string_view name() const override { return "open-loop-manoeuvre"; }
  [[nodiscard]] control::PlantKind plant_kind() const override { return control::PlantKind::Quaternion; }

 protected:
  control::ControlCommand do_compute(double t_s, const Eigen::Ref<const Eigen::VectorXd>& state,
                                     const control::Reference& reference,
                                     Eigen::Ref<Eigen::VectorXd> diagnostics) override;

 private:
  double hover_thrust_n_;
  double torque_amplitude_nm_;
};

}  // namespace qsddre::experiments
