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
// streak); a streak longer than SddreOptions::max_consecutive_solver_failures sets
// solver_failure_limit_message() and the runner ends the run with status
// solver-failure-limit.
// Solver objects are created once, in the constructor; compute() does not
// allocate (a failure message is copied only when a failure happens).

#include <algorithm>
#include <memory>
#include <string>

#include "models/control/cascade.hpp"
#include "models/control/controller.hpp"
#include "models/control/controller_stats.hpp"
#include "models/control/sddre_options.hpp"
#include "models/quadrotor/parameters.hpp"
#include "solvers/riccati/finite_horizon/finite_horizon_riccati_solver.hpp"
#include "solvers/riccati/finite_horizon/riccati_solve_stats.hpp"

namespace qsddre::control {

struct SddreCounters {
  long steps = 0;
  riccati::RiccatiSolveStats translation;  ///< the translation solves, one per step
  riccati::RiccatiSolveStats orientation;
  [[nodiscard]] long longest_failure_streak() const {
    return std::max(translation.longest_failure_streak, orientation.longest_failure_streak);
  }
};

class SddreController final : public Controller {
 public:
  /// name is the registered name ("sddre" or "sdre"); plant is the
  /// controller's model (the SDC factorisations and the cascade). Throws
  /// UnknownNameError for an unknown solver name and std::invalid_argument for
  /// unusable options.
  SddreController(std::string name, const quadrotor::QuadrotorParameters& plant, const SddreOptions& options,
                  const PitchOverride& pitch_override = {});

  [[nodiscard]] std::string_view name() const override { return name_; }
  [[nodiscard]] PlantKind plant_kind() const override { return PlantKind::Quaternion; }
  [[nodiscard]] std::vector<std::string> diagnostic_names() const override;
  void reset() override;
  [[nodiscard]] std::string_view solver_failure_limit_message() const override { return failure_limit_message_; }
  /// {{"translation", ...}, {"orientation", ...}} and the last failure message.
  [[nodiscard]] ControllerStats stats() const override;

  [[nodiscard]] SddreCounters counters() const { return {steps_, translation_.stats, orientation_.stats}; }
  [[nodiscard]] const std::string& last_failure_message() const { return last_failure_; }
  [[nodiscard]] const riccati::SubsystemRiccatiSolver& translation_solver() const { return *translation_.solver; }
  [[nodiscard]] const riccati::SubsystemRiccatiSolver& orientation_solver() const { return *orientation_.solver; }

 protected:
  ControlCommand do_compute(double t_s, const Eigen::Ref<const Eigen::VectorXd>& state, const Reference& reference,
                            Eigen::Ref<Eigen::VectorXd> diagnostics) override;

 private:
  /// One 6 x 3 subsystem of the cascade (translation, Eq. 25; orientation,
  /// Eq. 28): its solver, its problem (Q, R, F fixed; A, B set every step),
  /// R^-1, the last good K (F before the first success) and its solve record.
  struct Subsystem {
    Subsystem(const char* name, const std::string& solver_name, const SubsystemWeights& weights,
              const riccati::RiccatiSolverOptions& solver_options);
    void reset();
    /// K at (A, B) and the horizon; a failed solve keeps the last good K
    /// (SolverFailurePolicy::KeepLastGain) and is written to last_failure.
    riccati::SubsystemRiccatiSolver::Result solve(const Matrix6d& A, const Eigen::Matrix<double, 6, 3>& B,
                                                  double horizon_s, double t_s, std::string& last_failure);
    /// u = -R^-1 B^T K x with the last good K (Eqs. 25, 28).
    [[nodiscard]] Eigen::Vector3d input(const Vector6d& x) const;

    const char* name;
    std::unique_ptr<riccati::SubsystemRiccatiSolver> solver;
    riccati::SubsystemProblem problem;
    Eigen::Matrix3d input_weight_inverse;
    Matrix6d gain_matrix;  ///< last good K
    riccati::RiccatiSolveStats stats;
  };

  std::string name_;
  quadrotor::QuadrotorParameters plant_;
  SddreOptions options_;
  PitchOverride pitch_override_;
  Subsystem translation_;
  Subsystem orientation_;
  long steps_ = 0;
  std::string last_failure_;
  std::string failure_limit_message_;  ///< set once, when a streak passes the limit
};

}  // namespace qsddre::control
