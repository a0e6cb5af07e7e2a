#include "models/control/sddre_controller.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <stdexcept>

#include "models/control/cascade.hpp"
#include "models/quadrotor/quaternion.hpp"
#include "models/quadrotor/sdc_factorisation.hpp"
#include "models/quadrotor/state_layout.hpp"
#include "solvers/riccati/solver_registry.hpp"

namespace qsddre::control {
namespace {

namespace qs = quadrotor::quaternion_state;

/// The diagnostics columns, in the order do_compute writes them.
constexpr std::array kDiagnosticNames = {"horizon_s",
                                         "translation_status",
                                         "translation_failures",
                                         "translation_warm_started",
                                         "translation_fell_back",
                                         "translation_residual",
                                         "orientation_status",
                                         "orientation_failures",
                                         "orientation_warm_started",
                                         "orientation_fell_back",
                                         "orientation_residual",
                                         "roll_des_rad",
                                         "pitch_des_rad",
                                         "pitch_override_active"};
using quadrotor::Quaternion;

Eigen::Matrix3d checked_inverse(const Eigen::Matrix3d& r, const char* subsystem) {
  const Eigen::Matrix3d inv = r.inverse();
  if (!inv.allFinite()) throw std::invalid_argument(std::string(subsystem) + " input weight R is singular");
  return inv;
}

/// The vector part of the quaternion error (Eq. 28, e_q after it) for the
/// hemisphere-adjusted q.
Eigen::Vector3d quaternion_error_vector(QuaternionErrorConvention convention, const Quaternion& q_des,
                                        const Quaternion& q) {
  switch (convention) {
    case QuaternionErrorConvention::PaperNegated:
      return -quadrotor::quaternion_product(q_des, quadrotor::quaternion_conjugate(q)).tail<3>();
    case QuaternionErrorConvention::BodyFrame:
      return quadrotor::quaternion_product(quadrotor::quaternion_conjugate(q_des), q).tail<3>();
    case QuaternionErrorConvention::Unnegated:
      return quadrotor::quaternion_product(q_des, quadrotor::quaternion_conjugate(q)).tail<3>();
  }
  return Eigen::Vector3d::Zero();
}

}  // namespace

SddreController::Subsystem::Subsystem(const char* subsystem_name, const std::string& solver_name,
                                      const SubsystemWeights& weights,
                                      const riccati::RiccatiSolverOptions& solver_options)
    : name(subsystem_name),
      solver(riccati::riccati_solver_registry().create<riccati::SubsystemRiccatiSolver>(solver_name, solver_options)),
      input_weight_inverse(checked_inverse(weights.input_weight, subsystem_name)) {
  problem.Q = weights.state_weight;
  problem.R = weights.input_weight;
  problem.F = weights.terminal_weight;
  reset();
}

void SddreController::Subsystem::reset() {
  solver->reset();
  gain_matrix = problem.F;
  stats = {};
}

riccati::SubsystemRiccatiSolver::Result SddreController::Subsystem::solve(const Matrix6d& A,
                                                                          const Eigen::Matrix<double, 6, 3>& B,
                                                                          double horizon_s, double t_s,
                                                                          std::string& last_failure) {
  problem.A = A;
  problem.B = B;
  auto result = solver->solve(problem, horizon_s);
  if (stats.record(result, horizon_s))
    gain_matrix = result.K;
  else
    last_failure = std::string(name) + " at t = " + std::to_string(t_s) + " s: " + result.message;
  return result;
}

Eigen::Vector3d SddreController::Subsystem::input(const Vector6d& x) const {
  return -input_weight_inverse * problem.B.transpose() * gain_matrix * x;
}

SddreController::SddreController(std::string name, const quadrotor::QuadrotorParameters& plant,
                                 const SddreOptions& options, const PitchOverride& pitch_override)
    : name_(std::move(name)),
      plant_(plant),
      options_(options),
      pitch_override_(pitch_override),
      translation_("translation", options_.translation_solver, options_.translation, options_.solver_options),
      orientation_("orientation", options_.orientation_solver, options_.orientation, options_.solver_options) {
  reset();
}

void SddreController::reset() {
  translation_.reset();
  orientation_.reset();
  steps_ = 0;
  last_failure_.clear();
  failure_limit_message_.clear();
}

std::vector<std::string> SddreController::diagnostic_names() const {
  return {kDiagnosticNames.begin(), kDiagnosticNames.end()};
}

ControllerStats SddreController::stats() const {
  return {{{translation_.name, translation_.stats}, {orientation_.name, orientation_.stats}}, last_failure_};
}

ControlCommand SddreController::do_compute(double t_s, const Eigen::Ref<const Eigen::VectorXd>& state,
                                           const Reference& reference, Eigen::Ref<Eigen::VectorXd> diagnostics) {
  quadrotor::QuaternionState x = state;
  ++steps_;
  const auto& plant = plant_;
  const double horizon_s = std::max(options_.final_time_s - t_s, 0.0);  // at/after tf: K = F

  // 1. Translation subsystem, Eq. (25).
  const quadrotor::SubsystemSdc translation = quadrotor::translation_sdc(plant, x, options_.sdc);
  const auto kt = translation_.solve(translation.state_matrix, translation.input_matrix, horizon_s, t_s, last_failure_);
  Vector6d translation_error;
  translation_error << x.segment<3>(qs::kPosition) - reference.position_m,
      x.segment<3>(qs::kVelocity) - reference.velocity_m_per_s;
  Eigen::Vector3d u_t = translation_.input(translation_error);
  if (options_.sdc.translation_input == quadrotor::TranslationInput::Force) u_t /= plant.mass_kg;  // u_t in N

  // 2. Thrust and desired attitude, Eqs. (26), (27), (5).
  Quaternion q = x.segment<4>(qs::kQuaternion);
  const CascadeSetpoint setpoint =
      cascade_setpoint(plant_, pitch_override_, t_s, u_t, quadrotor::thrust_axis(q), reference.yaw_rad);
  const Quaternion q_des = quadrotor::quaternion_from_euler(
      Eigen::Vector3d(setpoint.roll_des_rad, setpoint.pitch_des_rad, setpoint.yaw_des_rad));

  // 3. Hemisphere of q closest to q_des: q and -q give the same command.
  if (quadrotor::quaternion_product(q_des, quadrotor::quaternion_conjugate(q))(0) < 0.0) {
    q = -q;
    x.segment<4>(qs::kQuaternion) = q;
  }

  // 4. Orientation subsystem, Eq. (28) with x_o = [vec(e_q); nu2 - nu2_des], nu2_des = 0.
  const quadrotor::SubsystemSdc orientation = quadrotor::orientation_sdc(plant, x, options_.sdc);
  const auto ko = orientation_.solve(orientation.state_matrix, orientation.input_matrix, horizon_s, t_s, last_failure_);
  Vector6d orientation_error;
  orientation_error << quaternion_error_vector(options_.quaternion_error, q_des, q), x.segment<3>(qs::kBodyRate);

  const long limit = options_.max_consecutive_solver_failures;
  if (failure_limit_message_.empty()) {
    for (const Subsystem* sub : {&translation_, &orientation_}) {
      if (sub->stats.failure_streak <= limit) continue;
      failure_limit_message_ = std::string(sub->name) + " solver '" + std::string(sub->solver->name()) + "' failed " +
                               std::to_string(sub->stats.failure_streak) + " consecutive control steps (limit " +
                               std::to_string(limit) + "); last failure: " + last_failure_;
      break;
    }
  }

  ControlCommand command;
  command.thrust_n = setpoint.thrust_n;
  command.torque_nm = orientation_.input(orientation_error);

  diagnostics.head<kDiagnosticNames.size()>() << horizon_s, static_cast<double>(kt.status),
      static_cast<double>(translation_.stats.failures()), kt.diagnostics.warm_started ? 1.0 : 0.0,
      kt.diagnostics.fell_back ? 1.0 : 0.0, kt.diagnostics.relative_residual, static_cast<double>(ko.status),
      static_cast<double>(orientation_.stats.failures()), ko.diagnostics.warm_started ? 1.0 : 0.0,
      ko.diagnostics.fell_back ? 1.0 : 0.0, ko.diagnostics.relative_residual, setpoint.roll_des_rad,
      setpoint.pitch_des_rad, setpoint.pitch_override_active ? 1.0 : 0.0;
  return command;
}

}  // namespace qsddre::control
