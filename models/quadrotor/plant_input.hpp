#pragma once
// What a quadrotor plant takes as input and which state layout it has: the
// plant's vocabulary, which controllers (models/control/) produce and read.

#include <Eigen/Core>

namespace qsddre::quadrotor {

/// The attitude representation of a plant, and so its state layout
/// (state_layout.hpp): 13 states (quaternion, Eq. 9) or 12 (Euler angles).
enum class PlantKind { Quaternion, Euler };

/// The four physical inputs (paper Eqs. 7-8), held by the plant between
/// control updates.
struct ControlCommand {
  double thrust_n = 0.0;                                ///< T_B
  Eigen::Vector3d torque_nm = Eigen::Vector3d::Zero();  ///< tau_B = [tau_x, tau_y, tau_z]
};

}  // namespace qsddre::quadrotor
