#pragma once
// The paper's PD baseline of Section 7.1 on the 12-state Euler-angle plant,
// through the same cascade as the SDDRE (thrust formula, Eqs. 26-27, the
// Cobra override): registered as "pd". Notation: euler_view.hpp.
//
//   u_t   = -Kp_t e_t - Kd_t e_t'   (an acceleration, m/s^2, like the SDDRE's u_t)
//   tau_B = -Kp_o e_o - Kd_o e_o'   (N m, gains applied to the torque directly)
//
// Near pitch = +-90 deg W^-1 does not exist: the Euler plant stops the run
// (euler-singularity) before the controller is asked there.

#include "models/control/cascade.hpp"
#include "models/control/controller.hpp"
#include "models/control/pd_gains.hpp"
#include "models/quadrotor/parameters.hpp"

namespace qsddre::control {

class EulerPdController final : public Controller {
 public:
  /// plant: the controller's model (m and g of the cascade).
  EulerPdController(const quadrotor::QuadrotorParameters& plant, const PdGains& gains,
                    const PitchOverride& pitch_override = {})
      : plant_(plant), gains_(gains), pitch_override_(pitch_override) {}
  [[nodiscard]] std::string_view name() const override { return "pd"; }
  [[nodiscard]] PlantKind plant_kind() const override { return PlantKind::Euler; }
  [[nodiscard]] std::vector<std::string> diagnostic_names() const override;

 protected:
  ControlCommand do_compute(double t_s, const Eigen::Ref<const Eigen::VectorXd>& state, const Reference& reference,
                            Eigen::Ref<Eigen::VectorXd> diagnostics) override;

 private:
  quadrotor::QuadrotorParameters plant_;
  PdGains gains_;
  PitchOverride pitch_override_;
};

}  // namespace qsddre::control
