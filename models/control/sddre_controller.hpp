#pragma once
// The SDDRE cascade of Section 6 on the 13-state quaternion plant, registered
// as "sddre" (finite horizon, solvers chosen by name per subsystem) and
// "sdre" (both subsystems with the "steady-state" solver).
//
// Per control step at time t, state x, target (p_des, v_des, psi_des):
//  1. Translation: (A_t, B_t) = translation_sdc(x); K_t from the translation
//     solver at horizon tau = max(tf - t, 0) (at and after tf the horizon is
//     0, so K_t = F_t: the terminal weight is the gain);
//     u_t = -R_t^-1 B_t^T K_t [p - p_des; v - v_des]          Eq. (25)
//  2. Thrust and desired roll/pitch from u_t (cascade.hpp, Eqs. 26-27, Cobra
//     override), desired quaternion q_des from Eq. (5).
//  3. Hemisphere: q is replaced by -q when the scalar part of q_des (x) q* is
//     negative, so that q and -q give the same command (both A_o and e_q use
//     the adjusted q).
//  4. e_q = -q_des (x) q* (QuaternionErrorConvention); orientation:
//     (A_o, B_o) = orientation_sdc(x); K_o from the orientation solver;
//     tau_B = -R_o^-1 B_o^T K_o [vec(e_q); nu2 - 0]             Eq. (28)
//
// Failure policy (SolverFailurePolicy::KeepLastGain): a failure status of a
// solver keeps the last good K of that subsystem (K = F before the first
// success), is counted, and is logged in the diagnostics; the message of the
// last failure is kept. The command is never NaN from a failed solve.
// Consecutive failures are counted per subsystem (a success resets the
// streak); a streak longer than options.max_consecutive_solver_failures sets
// solver_failure_limit_message() and the runner ends the run with status
// solver-failure-limit.
// Solver objects are created once, in the constructor; compute() does not
// allocate (a failure message is copied only when a failure happens).

#include <memory>
#include <string>

#include "models/control/controller.hpp"
#include "models/control/controller_options.hpp"
#include "solvers/riccati/finite_horizon/finite_horizon_riccati_solver.hpp"

namespace qsddre::control {

struct SddreCounters {
  long steps = 0;
  long translation_failures = 0;
  long orientation_failures = 0;
  long translation_warm_starts = 0;
  long orientation_warm_starts = 0;
  long translation_fallbacks = 0;
  long orientation_fallbacks = 0;
  long translation_failure_streak = 0;  ///< consecutive failed steps, now
  long orientation_failure_streak = 0;
  long longest_failure_streak = 0;  ///< over the run, either subsystem
};

class SddreController final : public Controller {
 public:
  /// name is the registered name ("sddre" or "sdre"); throws UnknownNameError
  /// for an unknown solver name and std::invalid_argument for unusable options.
  SddreController(std::string name, const ControllerOptions& options);

  [[nodiscard]] std::string_view name() const override { return name_; }
  [[nodiscard]] PlantKind plant_kind() const override { return PlantKind::Quaternion; }
  [[nodiscard]] std::vector<std::string> diagnostic_names() const override;
  ControlCommand compute(double t_s, const Eigen::Ref<const Eigen::VectorXd>& state, const Reference& reference,
                         Eigen::Ref<Eigen::VectorXd> diagnostics) override;
  void reset() override;
  [[nodiscard]] std::string_view solver_failure_limit_message() const override { return failure_limit_message_; }

  [[nodiscard]] const SddreCounters& counters() const { return counters_; }
  [[nodiscard]] const std::string& last_failure_message() const { return last_failure_; }
  [[nodiscard]] const riccati::SubsystemRiccatiSolver& translation_solver() const { return *translation_solver_; }
  [[nodiscard]] const riccati::SubsystemRiccatiSolver& orientation_solver() const { return *orientation_solver_; }

 private:
  std::string name_;
  ControllerOptions options_;
  std::unique_ptr<riccati::SubsystemRiccatiSolver> translation_solver_;
  std::unique_ptr<riccati::SubsystemRiccatiSolver> orientation_solver_;
  Eigen::Matrix3d translation_input_weight_inverse_;
  Eigen::Matrix3d orientation_input_weight_inverse_;
  riccati::SubsystemProblem translation_problem_;
  riccati::SubsystemProblem orientation_problem_;
  Matrix6d translation_gain_matrix_;  ///< last good K_t
  Matrix6d orientation_gain_matrix_;  ///< last good K_o
  SddreCounters counters_;
  std::string last_failure_;
  std::string failure_limit_message_;  ///< set once, when a streak passes the limit
};

}  // namespace qsddre::control
