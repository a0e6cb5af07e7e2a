#include "models/quadrotor/rigid_body_dynamics.hpp"

#include <Eigen/Geometry>

namespace qsddre::quadrotor {

// Eqs. (7) and (9)
Eigen::Vector3d translational_acceleration(const QuadrotorParameters& p, const Eigen::Vector3d& thrust_axis_world,
                                           double thrust_n, const Eigen::Vector3d& velocity_m_per_s) {
  Eigen::Vector3d force_n = thrust_axis_world * thrust_n - p.drag_kg_per_s.cwiseProduct(velocity_m_per_s);
  force_n(2) -= p.mass_kg * p.gravity_m_per_s2;
  return force_n / p.mass_kg;
}

// Eq. (8)
Eigen::Vector3d angular_acceleration(const QuadrotorParameters& p, const Eigen::Vector3d& body_rate_rad_per_s,
                                     const Eigen::Vector3d& torque_nm) {
  const Eigen::Vector3d momentum = p.inertia_kg_m2.cwiseProduct(body_rate_rad_per_s);
  return (torque_nm - body_rate_rad_per_s.cross(momentum)).cwiseQuotient(p.inertia_kg_m2);
}

}  // namespace qsddre::quadrotor
