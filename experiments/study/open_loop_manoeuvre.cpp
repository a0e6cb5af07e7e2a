#include "experiments/study/open_loop_manoeuvre.hpp"

#include <cmath>
#include <numbers>

namespace qsddre::experiments {

OpenLoopManoeuvre::OpenLoopManoeuvre(const quadrotor::QuadrotorParameters& parameters, double torque_amplitude_nm)
    : hover_thrust_n_(parameters.hover_thrust_n()), torque_amplitude_nm_(torque_amplitude_nm) {}

control::ControlCommand OpenLoopManoeuvre::do_compute(double t_s, const Eigen::Ref<const Eigen::VectorXd>& /*state*/,
                                                      const control::Reference& /*reference*/,
                                                      Eigen::Ref<Eigen::VectorXd> /*diagnostics*/) {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  control::ControlCommand command;
  command.thrust_n = hover_thrust_n_ * (1.0 + 0.1 * std::sin(two_pi * 0.4 * t_s));
  command.torque_nm = torque_amplitude_nm_ * Eigen::Vector3d(std::sin(two_pi * 0.5 * t_s), std::cos(two_pi * 0.3 * t_s),
                                                             0.5 * std::sin(two_pi * 0.7 * t_s));
  return command;
}

}  // namespace qsddre::experiments
