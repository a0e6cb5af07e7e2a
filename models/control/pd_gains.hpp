#pragma once
// Options of the PD baseline (euler_pd_controller.hpp): the per-axis gains of
// Section 7.1. Defaults are the paper's.

#include <Eigen/Core>

namespace qsddre::control {

/// PD baseline of Section 7.1 (Euler model): per-axis gains.
struct PdGains {
  Eigen::Vector3d kp_translation{1.0, 1.0, 1.0};
  Eigen::Vector3d kd_translation{2.0, 2.0, 2.0};
  Eigen::Vector3d kp_orientation{1.0, 1.0, 1.0};
  Eigen::Vector3d kd_orientation{0.5, 0.5, 0.5};
};

}  // namespace qsddre::control
