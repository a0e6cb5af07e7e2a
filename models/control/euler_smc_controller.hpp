#pragma once
// The paper's sliding-mode baseline of Section 7.1 on the 12-state
// Euler-angle plant, through the same cascade as the SDDRE (thrust formula,
// Eqs. 26-27, the Cobra override): registered as "smc". Notation:
// euler_baseline.hpp.
//
//   s_i = e_i' + Lambda_i e_i,  u_i = B_i^-1 (xi_i''_des - f_i - K_i tanh(s_i / sigma)),
//   xi''_des = 0 (Section 7.1).
// Translation: B_t = I/m, f_t = -D xi1'/m, so u_t (N) = D xi1' - m K_t
// tanh(s_t / sigma) and the cascade takes u_t / m. Orientation: B_o = J_c^-1,
// f_o = -J_c^-1 C eta', J_c = W^T J W; the generalised torque
// u_o = C eta' - J_c K_o tanh(s_o / sigma) is mapped to body torques by
// tau_B = W^-T u_o, which with C eta' = W^T (J W' eta' + nu2 x J nu2) is
// exactly tau_B = nu2 x J nu2 + J (W' eta' + W alpha),
// alpha = -K_o tanh(s_o / sigma): feedback linearisation of the exact
// Euler-angle dynamics (no C matrix formula needed). The printed law has no
// -Lambda e' term; we follow it.
// Readings of the printed law (SmcGains, measured by `ambiguities`): u_t fed
// as printed in N as the acceleration (SmcTranslationOutput::AsPrinted); the
// surface as extracted, s = e + Lambda e (SmcSurface::ErrorOnly); the sign of
// the tanh term (SmcTanhSign::Plus); K_o tanh(s_o / sigma) as a generalised
// torque outside B_o^-1 (SmcOrientationUnits::Torque).

#include "models/control/euler_baseline.hpp"
#include "models/control/smc_gains.hpp"

namespace qsddre::control {

class EulerSmcController final : public EulerBaseline {
 public:
  /// plant: the controller's model (m, g, drag D and inertia J of the law).
  EulerSmcController(const quadrotor::QuadrotorParameters& plant, const SmcGains& gains,
                     const PitchOverride& pitch_override = {})
      : EulerBaseline(plant, pitch_override), gains_(gains) {}
  [[nodiscard]] std::string_view name() const override { return "smc"; }

 protected:
  ControlCommand do_compute(double t_s, const Eigen::Ref<const Eigen::VectorXd>& state, const Reference& reference,
                            Eigen::Ref<Eigen::VectorXd> diagnostics) override;

 private:
  SmcGains gains_;
};

}  // namespace qsddre::control
