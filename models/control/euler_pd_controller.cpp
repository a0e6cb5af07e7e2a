#include "models/control/euler_pd_controller.hpp"

#include "models/control/euler_view.hpp"

namespace qsddre::control {

std::vector<std::string> EulerPdController::diagnostic_names() const {
  return euler_setpoint_diagnostic_names();
}

ControlCommand EulerPdController::do_compute(double t_s, const Eigen::Ref<const Eigen::VectorXd>& state,
                                             const Reference& reference, Eigen::Ref<Eigen::VectorXd> diagnostics) {
  const EulerView v = euler_view(state);
  const PdGains& g = gains_;
  const Eigen::Vector3d u_t = -g.kp_translation.cwiseProduct(v.position - reference.position_m) -
                              g.kd_translation.cwiseProduct(v.velocity - reference.velocity_m_per_s);
  const CascadeSetpoint s = cascade_setpoint(plant_, pitch_override_, t_s, u_t, v.rotation.col(2), reference.yaw_rad);
  ControlCommand command;
  command.thrust_n = s.thrust_n;
  command.torque_nm =
      -g.kp_orientation.cwiseProduct(attitude_error(v.eta, s)) - g.kd_orientation.cwiseProduct(v.eta_rate);
  write_euler_setpoint_diagnostics(s, diagnostics);
  return command;
}

}  // namespace qsddre::control
