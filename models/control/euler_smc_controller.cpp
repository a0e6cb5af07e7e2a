#include "models/control/euler_smc_controller.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>

#include "models/quadrotor/euler_plant.hpp"

namespace qsddre::control {
namespace {

Eigen::Vector3d tanh_of(const Eigen::Vector3d& s, double sigma) {
  return (s / sigma).array().tanh().matrix();
}

/// Time derivative of W(eta) (euler_plant.hpp) along eta'.
Eigen::Matrix3d kinematic_matrix_rate(const Eigen::Vector3d& eta, const Eigen::Vector3d& eta_rate) {
  const double sp = std::sin(eta.x()), cp = std::cos(eta.x());
  const double st = std::sin(eta.y()), ct = std::cos(eta.y());
  const double dp = eta_rate.x(), dt = eta_rate.y();
  Eigen::Matrix3d w_dot;
  w_dot << 0, 0, -ct * dt,                       //
      0, -sp * dp, cp * ct * dp - sp * st * dt,  //
      0, -cp * dp, -sp * ct * dp - cp * st * dt;
  return w_dot;
}

}  // namespace

ControlCommand EulerSmcController::do_compute(double t_s, const Eigen::Ref<const Eigen::VectorXd>& state,
                                              const Reference& reference, Eigen::Ref<Eigen::VectorXd> diagnostics) {
  const EulerView v = view(state);
  const SmcGains& g = gains_;
  const quadrotor::QuadrotorParameters& plant = plant_model();
  const double sign = g.tanh_sign == SmcTanhSign::Minus ? -1.0 : 1.0;
  // s = e' + Lambda e (or, read literally, e + Lambda e).
  const auto surface = [&](const Eigen::Vector3d& e, const Eigen::Vector3d& e_rate, const Eigen::Vector3d& lambda) {
    return Eigen::Vector3d((g.surface == SmcSurface::RatePlusError ? e_rate : e) + lambda.cwiseProduct(e));
  };
  // Translation: u_t = m (D xi1'/m -/+ K_t tanh(s_t / sigma)) (N).
  const Eigen::Vector3d e_t = v.position - reference.position_m;
  const Eigen::Vector3d s_t = surface(e_t, v.velocity - reference.velocity_m_per_s, g.lambda_translation);
  const Eigen::Vector3d force_n = plant.drag_kg_per_s.cwiseProduct(v.velocity) +
                                  sign * plant.mass_kg * g.k_translation.cwiseProduct(tanh_of(s_t, g.boundary_layer));
  const Eigen::Vector3d u_t =
      g.translation_output == SmcTranslationOutput::DividedByMass ? Eigen::Vector3d(force_n / plant.mass_kg) : force_n;
  const CascadeSetpoint s = setpoint(t_s, u_t, v, reference.yaw_rad, diagnostics);
  // Orientation: s_o = eta' + Lambda_o e_o; alpha = eta''_cmd = -/+ K_o tanh(s_o / sigma);
  // tau_B = nu2 x J nu2 + J (W' eta' + W alpha)  (= W^-T (C eta' + J_c alpha)).
  // With SmcOrientationUnits::Torque the K_o term is a generalised torque outside J_c:
  // tau_B = nu2 x J nu2 + J W' eta' + W^-T (-/+ K_o tanh(s_o / sigma)).
  const Eigen::Vector3d e_o = attitude_error(v.eta, s);
  const Eigen::Vector3d s_o = surface(e_o, v.eta_rate, g.lambda_orientation);
  const Eigen::Vector3d correction = sign * g.k_orientation.cwiseProduct(tanh_of(s_o, g.boundary_layer));
  const Eigen::Matrix3d inertia = plant.inertia_kg_m2.asDiagonal();
  const Eigen::Matrix3d w = quadrotor::euler_kinematic_matrix(v.eta);
  const Eigen::Vector3d rate_term = kinematic_matrix_rate(v.eta, v.eta_rate) * v.eta_rate;
  const Eigen::Vector3d torque_nm =
      g.orientation_units == SmcOrientationUnits::Acceleration
          ? Eigen::Vector3d(v.body_rate.cross(inertia * v.body_rate) + inertia * (rate_term + w * correction))
          : Eigen::Vector3d(v.body_rate.cross(inertia * v.body_rate) + inertia * rate_term +
                            w.transpose().partialPivLu().solve(correction));
  ControlCommand command;
  command.thrust_n = s.thrust_n;
  command.torque_nm = torque_nm;
  return command;
}

}  // namespace qsddre::control
