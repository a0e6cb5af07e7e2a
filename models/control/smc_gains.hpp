#pragma once
// Options of the SMC baseline (euler_smc_controller.hpp): the gains of
// Section 7.1 and the readings of the printed law (measured by
// `ambiguities`). Defaults are the paper's values and the reading whose units
// balance.

#include <Eigen/Core>

namespace qsddre::control {

/// Readings of the printed SMC law of Section 7.1 (euler_smc_controller.hpp).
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

}  // namespace qsddre::control
