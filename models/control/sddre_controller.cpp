#include "models/control/sddre_controller.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <stdexcept>

#include "models/control/cascade.hpp"
#include "models/quadrotor/quaternion.hpp"
#include "models/quadrotor/sdc_factorisation.hpp"
#include "models/quadrotor/state_layout.hpp"

namespace qsddre::control {
namespace {

namespace qs = quadrotor::quaternion_state;
using quadrotor::Quaternion;

Eigen::Matrix3d checked_inverse(const Eigen::Matrix3d& r, const char* what) {
  const Eigen::Matrix3d inv = r.inverse();
  if (!inv.allFinite()) throw std::invalid_argument(std::string(what) + " is singular");
  return inv;
}

/// Records a solve in the counters; returns whether K may be used.
bool accept(const riccati::SubsystemRiccatiSolver::Result& result, long& failures, long& warm_starts, long& fallbacks,
            long& streak, long& longest_streak) {
  if (result.diagnostics.warm_started) ++warm_starts;
  if (result.diagnostics.fell_back) ++fallbacks;
  if (!result.ok()) {
    ++failures;
    longest_streak = std::max(longest_streak, ++streak);
  } else {
    streak = 0;
  }
  return result.ok();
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

SddreController::SddreController(std::string name, const ControllerOptions& options)
    : name_(std::move(name)), options_(options) {
  const auto& registry = riccati::riccati_solver_registry<6, 3>();
  translation_solver_ = registry.create(options_.translation_solver, options_.solver_options);
  orientation_solver_ = registry.create(options_.orientation_solver, options_.solver_options);
  translation_input_weight_inverse_ = checked_inverse(options_.translation.input_weight, "translation R_t");
  orientation_input_weight_inverse_ = checked_inverse(options_.orientation.input_weight, "orientation R_o");
  translation_problem_.Q = options_.translation.state_weight;
  translation_problem_.R = options_.translation.input_weight;
  translation_problem_.F = options_.translation.terminal_weight;
  orientation_problem_.Q = options_.orientation.state_weight;
  orientation_problem_.R = options_.orientation.input_weight;
  orientation_problem_.F = options_.orientation.terminal_weight;
  reset();
}

void SddreController::reset() {
  translation_solver_->reset();
  orientation_solver_->reset();
  translation_gain_matrix_ = options_.translation.terminal_weight;
  orientation_gain_matrix_ = options_.orientation.terminal_weight;
  counters_ = {};
  last_failure_.clear();
  failure_limit_message_.clear();
}

std::vector<std::string> SddreController::diagnostic_names() const {
  return {"horizon_s",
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
}

ControlCommand SddreController::compute(double t_s, const Eigen::Ref<const Eigen::VectorXd>& state,
                                        const Reference& reference, Eigen::Ref<Eigen::VectorXd> diagnostics) {
  if (state.size() != qs::kSize) throw std::invalid_argument("SddreController: state must have 13 entries");
  quadrotor::QuaternionState x = state;
  ++counters_.steps;
  const auto& plant = options_.plant;
  const double horizon_s = std::max(options_.final_time_s - t_s, 0.0);  // at/after tf: K = F

  // 1. Translation subsystem, Eq. (25).
  const quadrotor::SubsystemSdc translation = quadrotor::translation_sdc(plant, x, options_.sdc);
  translation_problem_.A = translation.state_matrix;
  translation_problem_.B = translation.input_matrix;
  const auto kt = translation_solver_->solve(translation_problem_, horizon_s);
  if (accept(kt, counters_.translation_failures, counters_.translation_warm_starts, counters_.translation_fallbacks,
             counters_.translation_failure_streak, counters_.longest_failure_streak))
    translation_gain_matrix_ = kt.K;
  else
    last_failure_ = "translation at t = " + std::to_string(t_s) + " s: " + kt.message;
  Vector6d translation_error;
  translation_error << x.segment<3>(qs::kPosition) - reference.position_m,
      x.segment<3>(qs::kVelocity) - reference.velocity_m_per_s;
  Eigen::Vector3d u_t = -translation_input_weight_inverse_ * translation.input_matrix.transpose() *
                        translation_gain_matrix_ * translation_error;
  if (options_.sdc.translation_input == quadrotor::TranslationInput::Force) u_t /= plant.mass_kg;  // u_t in N

  // 2. Thrust and desired attitude, Eqs. (26), (27), (5).
  Quaternion q = x.segment<4>(qs::kQuaternion);
  const CascadeSetpoint setpoint = cascade_setpoint(options_, t_s, u_t, quadrotor::thrust_axis(q), reference.yaw_rad);
  const Quaternion q_des = quadrotor::quaternion_from_euler(
      Eigen::Vector3d(setpoint.roll_des_rad, setpoint.pitch_des_rad, setpoint.yaw_des_rad));

  // 3. Hemisphere of q closest to q_des: q and -q give the same command.
  if (quadrotor::quaternion_product(q_des, quadrotor::quaternion_conjugate(q))(0) < 0.0) {
    q = -q;
    x.segment<4>(qs::kQuaternion) = q;
  }

  // 4. Orientation subsystem, Eq. (28) with x_o = [vec(e_q); nu2 - nu2_des], nu2_des = 0.
  const quadrotor::SubsystemSdc orientation = quadrotor::orientation_sdc(plant, x, options_.sdc);
  orientation_problem_.A = orientation.state_matrix;
  orientation_problem_.B = orientation.input_matrix;
  const auto ko = orientation_solver_->solve(orientation_problem_, horizon_s);
  if (accept(ko, counters_.orientation_failures, counters_.orientation_warm_starts, counters_.orientation_fallbacks,
             counters_.orientation_failure_streak, counters_.longest_failure_streak))
    orientation_gain_matrix_ = ko.K;
  else
    last_failure_ = "orientation at t = " + std::to_string(t_s) + " s: " + ko.message;
  Vector6d orientation_error;
  orientation_error << quaternion_error_vector(options_.quaternion_error, q_des, q), x.segment<3>(qs::kBodyRate);

  const long limit = options_.max_consecutive_solver_failures;
  if (failure_limit_message_.empty() &&
      (counters_.translation_failure_streak > limit || counters_.orientation_failure_streak > limit)) {
    const bool translation = counters_.translation_failure_streak > limit;
    failure_limit_message_ =
        std::string(translation ? "translation" : "orientation") + " solver '" +
        std::string(translation ? translation_solver_->name() : orientation_solver_->name()) + "' failed " +
        std::to_string(translation ? counters_.translation_failure_streak : counters_.orientation_failure_streak) +
        " consecutive control steps (limit " + std::to_string(limit) + "); last failure: " + last_failure_;
  }

  ControlCommand command;
  command.thrust_n = setpoint.thrust_n;
  command.torque_nm = -orientation_input_weight_inverse_ * orientation.input_matrix.transpose() *
                      orientation_gain_matrix_ * orientation_error;

  if (diagnostics.size() >= 14) {
    diagnostics.head<14>() << horizon_s, static_cast<double>(kt.status),
        static_cast<double>(counters_.translation_failures), kt.diagnostics.warm_started ? 1.0 : 0.0,
        kt.diagnostics.fell_back ? 1.0 : 0.0, kt.diagnostics.relative_residual, static_cast<double>(ko.status),
        static_cast<double>(counters_.orientation_failures), ko.diagnostics.warm_started ? 1.0 : 0.0,
        ko.diagnostics.fell_back ? 1.0 : 0.0, ko.diagnostics.relative_residual, setpoint.roll_des_rad,
        setpoint.pitch_des_rad, setpoint.pitch_override_active ? 1.0 : 0.0;
  }
  return command;
}

}  // namespace qsddre::control
