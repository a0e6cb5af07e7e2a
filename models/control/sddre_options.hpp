#pragma once
// Options of the SDDRE cascade (sddre_controller.hpp): the horizon, the
// weights of both subsystems, the Riccati solvers by name and their options,
// the SDC factorisation choices, the failure policy and the quaternion error
// convention. The weights always come from the scenario file.

#include <Eigen/Core>
#include <limits>
#include <string>

#include "models/quadrotor/sdc_factorisation.hpp"
#include "solvers/riccati/finite_horizon/riccati_solver_options.hpp"

namespace qsddre::control {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

/// Weights of one SDDRE subsystem (cost Eq. 13): state Q, input R, terminal F.
/// (Named state_weight/input_weight to avoid the paper's clash of Q and R with
/// the quaternion matrix and the rotation matrix.)
struct SubsystemWeights {
  Matrix6d state_weight = Matrix6d::Identity();
  Eigen::Matrix3d input_weight = Eigen::Matrix3d::Identity();
  Matrix6d terminal_weight = Matrix6d::Identity();
};

/// What the SDDRE cascade does when a Riccati solver returns a failure status.
enum class SolverFailurePolicy {
  KeepLastGain,  ///< reuse the last good K of that subsystem (steady-state K if none yet); counted and logged
};

/// Sign of the quaternion error used in Eq. (28) (see papers/nekoo2022).
/// Every convention first picks the hemisphere of q closest to q_des (the
/// scalar part of q_des (x) q* made >= 0), so q and -q give the same command.
enum class QuaternionErrorConvention {
  PaperNegated,  ///< e_q = -q_des (x) q* (the paper, after Eq. 28): world-frame error, ~ (theta - theta_des)/2
  BodyFrame,     ///< e_q = q_des* (x) q: the same rotation error expressed in body axes
  Unnegated,     ///< e_q = +q_des (x) q*: the sign flipped (kept to measure that it destabilises)
};

struct SddreOptions {
  double final_time_s = 10.0;  ///< tf of the finite horizon (horizon = tf - t, clamped at 0)
  SubsystemWeights translation;
  SubsystemWeights orientation;
  std::string translation_solver = "lyapunov-negative";
  std::string orientation_solver = "lyapunov-negative";
  riccati::RiccatiSolverOptions solver_options;
  quadrotor::SdcOptions sdc;  ///< the Section 6 factorisation variants (papers/nekoo2022/choices.md)
  SolverFailurePolicy failure_policy = SolverFailurePolicy::KeepLastGain;
  /// A subsystem whose solver fails more consecutive control steps than this
  /// ends the run (RunStatus::SolverFailureLimit); the default never does.
  long max_consecutive_solver_failures = std::numeric_limits<long>::max();
  QuaternionErrorConvention quaternion_error = QuaternionErrorConvention::PaperNegated;
};

}  // namespace qsddre::control
