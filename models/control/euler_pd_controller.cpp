#include "models/control/euler_pd_controller.hpp"

namespace qsddre::control {

ControlCommand EulerPdController::do_compute(double t_s, const Eigen::Ref<const Eigen::VectorXd>& state,
                                             const Reference& reference, Eigen::Ref<Eigen::VectorXd> diagnostics) {
  const EulerView v = view(state);
  const PdGains& g = gains_;
  const Eigen::Vector3d u_t = -g.kp_translation.cwiseProduct(v.position - reference.position_m) -
                              g.kd_translation.cwiseProduct(v.velocity - reference.velocity_m_per_s);
  const CascadeSetpoint s = setpoint(t_s, u_t, v, reference.yaw_rad, diagnostics);
  ControlCommand command;
  command.thrust_n = s.thrust_n;
  command.torque_nm =
      -g.kp_orientation.cwiseProduct(attitude_error(v.eta, s)) - g.kd_orientation.cwiseProduct(v.eta_rate);
  return command;
}

}  // namespace qsddre::control
