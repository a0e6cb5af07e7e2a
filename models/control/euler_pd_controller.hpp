#pragma once
// The paper's PD baseline of Section 7.1 on the 12-state Euler-angle plant,
// through the same cascade as the SDDRE (thrust formula, Eqs. 26-27, the
// Cobra override): registered as "pd". Notation: euler_baseline.hpp.
//
//   u_t   = -Kp_t e_t - Kd_t e_t'   (an acceleration, m/s^2, like the SDDRE's u_t)
//   tau_B = -Kp_o e_o - Kd_o e_o'   (N m, gains applied to the torque directly)

#include "models/control/euler_baseline.hpp"
#include "models/control/pd_gains.hpp"

namespace qsddre::control {

class EulerPdController final : public EulerBaseline {
 public:
  /// plant: the controller's model (m and g of the cascade).
  EulerPdController(const quadrotor::QuadrotorParameters& plant, const PdGains& gains,
                    const PitchOverride& pitch_override = {})
      : EulerBaseline(plant, pitch_override), gains_(gains) {}
  [[nodiscard]] std::string_view name() const override { return "pd"; }

 protected:
  ControlCommand do_compute(double t_s, const Eigen::Ref<const Eigen::VectorXd>& state, const Reference& reference,
                            Eigen::Ref<Eigen::VectorXd> diagnostics) override;

 private:
  PdGains gains_;
};

}  // namespace qsddre::control
