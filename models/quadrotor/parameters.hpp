#pragma once
// Physical parameters of the quadrotor (paper Section 7.1 defaults). Immutable
// during a run; every field carries its SI unit in its name.

#include <Eigen/Core>
#include <string>

namespace qsddre::quadrotor {

struct QuadrotorParameters {
  double mass_kg = 0.468;
  double gravity_m_per_s2 = 9.81;
  /// Translational drag D (paper Eq. 9), kg/s, diagonal.
  Eigen::Vector3d drag_kg_per_s{0.25, 0.25, 0.25};
  /// Principal inertia J = diag(Ixx, Iyy, Izz), kg m^2.
  Eigen::Vector3d inertia_kg_m2{4.856e-3, 4.856e-3, 8.801e-3};

  /// Thrust T_B that balances gravity at level attitude, N.
  [[nodiscard]] double hover_thrust_n() const { return mass_kg * gravity_m_per_s2; }
};

/// Empty string when usable; otherwise names the field and its value.
[[nodiscard]] std::string validation_error(const QuadrotorParameters& parameters);

}  // namespace qsddre::quadrotor
