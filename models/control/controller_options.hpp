#pragma once
// Parameters of every registered controller (immutable during a run). One
// struct for all of them so that a scenario file (experiments/scenarios/*.json)
// fills one object and the controller registry hands it to any factory; each
// controller reads the fields that apply to it. Defaults are the paper's
// Section 7.1 values (Nekoo et al. 2022) where the paper gives
// one; the SDDRE weights always come from the scenario file.

#include <Eigen/Core>
#include <limits>
#include <string>

#include "models/quadrotor/parameters.hpp"
#include "models/quadrotor/sdc_factorisation.hpp"
#include "solvers/riccati/finite_horizon/finite_horizon_riccati_solver.hpp"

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

/// PD baseline of Section 7.1 (Euler model): per-axis gains.
struct PdGains {
  Eigen::Vector3d kp_translation{1.0, 1.0, 1.0};
  Eigen::Vector3d kd_translation{2.0, 2.0, 2.0};
  Eigen::Vector3d kp_orientation{1.0, 1.0, 1.0};
  Eigen::Vector3d kd_orientation{0.5, 0.5, 0.5};
};

/// Readings of the printed SMC law of Section 7.1 (euler_baselines.hpp).
enum class SmcTranslationOutput {
  DividedByMass,  ///< u_t = B_t^-1 (...) is a force (N); the cascade takes u_t / m (default, units balance)
  AsPrinted,      ///< u_t (N) fed to Eq. (26) and the thrust formula as the acceleration, as printed
};
enum class SmcSurface {
  RatePlusError,  ///< s = e' + Lambda e (default: the printed tilde-X_i read as e' and e)
  ErrorOnly,      ///< s = e + Lambda e, the extracted text taken literally (no rate term)
};
enum class SmcTanhSign {
  Minus,  ///< u = B^-1 (xi''_des - f - K tanh(s / sigma)) (printed, default)
  Plus,   ///< + K tanh(s / sigma)
};
enum class SmcOrientationUnits {
  Acceleration,  ///< K_o tanh(s_o / sigma) inside B_o^-1 = J_c: an angular acceleration (rad/s^2, default)
  Torque,        ///< K_o tanh(s_o / sigma) outside B_o^-1: a generalised torque (N m), mapped by W^-T
};

/// SMC baseline of Section 7.1: s = e' + Lambda e, u = B^-1 (xi''_des - f - K tanh(s / sigma)).
struct SmcGains {
  Eigen::Vector3d lambda_translation{0.5, 0.5, 1.0};
  Eigen::Vector3d lambda_orientation{1.5, 1.5, 1.5};
  Eigen::Vector3d k_translation{5.0, 5.0, 1.0};
  Eigen::Vector3d k_orientation{2.5, 2.5, 2.5};
  double boundary_layer = 0.2;  ///< sigma of tanh(s / sigma)
  SmcTranslationOutput translation_output = SmcTranslationOutput::DividedByMass;
  SmcSurface surface = SmcSurface::RatePlusError;
  SmcTanhSign tanh_sign = SmcTanhSign::Minus;
  SmcOrientationUnits orientation_units = SmcOrientationUnits::Acceleration;
};

/// Cobra manoeuvre (Section 7.2): theta_des = pitch_rad replaces Eq. (26)
/// for start_s <= t <= end_s.
struct PitchOverride {
  bool enabled = false;
  double start_s = 1.0;
  double end_s = 1.35;
  double pitch_rad = 1.5707963267948966;
  [[nodiscard]] bool active(double t_s) const { return enabled && t_s >= start_s && t_s <= end_s; }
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

struct ControllerOptions {
  quadrotor::QuadrotorParameters plant;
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
  PdGains pd;
  SmcGains smc;
  PitchOverride pitch_override;
};

}  // namespace qsddre::control
