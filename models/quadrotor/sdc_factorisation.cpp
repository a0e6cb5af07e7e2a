#include "models/quadrotor/sdc_factorisation.hpp"

#include "models/quadrotor/quaternion.hpp"

namespace qsddre::quadrotor {

namespace qs = quaternion_state;

// Section 6, A_t and B_t
SubsystemSdc translation_sdc(const QuadrotorParameters& p, const QuaternionState& x, const SdcOptions& options) {
  SubsystemSdc sdc;
  sdc.state_matrix.setZero();
  sdc.input_matrix.setZero();
  if (options.translation_kinematics == TranslationKinematics::HoverIdentity)
    sdc.state_matrix.topRightCorner<3, 3>().setIdentity();  // R(q) -> I (hover)
  else
    sdc.state_matrix.topRightCorner<3, 3>() = rotation_matrix(x.segment<4>(qs::kQuaternion));
  sdc.state_matrix.bottomRightCorner<3, 3>() = (-p.drag_kg_per_s / p.mass_kg).asDiagonal();
  const double input_scale =
      options.translation_input == TranslationInput::Acceleration ? 1.0 : 1.0 / p.mass_kg;  // I/m
  sdc.input_matrix.bottomRows<3>() = input_scale * Eigen::Matrix3d::Identity();
  return sdc;
}

// Section 6, A_o and B_o
SubsystemSdc orientation_sdc(const QuadrotorParameters& p, const QuaternionState& x, const SdcOptions& options) {
  const Quaternion q = x.segment<4>(qs::kQuaternion);
  const Eigen::Vector3d rate = x.segment<3>(qs::kBodyRate);
  const double factor = options.quaternion_rate_factor == QuaternionRateFactor::Paper ? 1.0 : 0.5;
  const Eigen::Vector3d inverse_inertia = p.inertia_kg_m2.cwiseInverse();
  SubsystemSdc sdc;
  sdc.state_matrix.setZero();
  sdc.input_matrix.setZero();
  // Q(2:4,2:4) = q0 I + [q_v x]
  sdc.state_matrix.topRightCorner<3, 3>() = factor * quaternion_product_matrix(q).bottomRightCorner<3, 3>();
  if (options.orientation_rate_block == OrientationRateBlock::Gyroscopic)
    sdc.state_matrix.bottomRightCorner<3, 3>() =
        -(inverse_inertia.asDiagonal() * cross_product_matrix(rate) * p.inertia_kg_m2.asDiagonal());
  else
    sdc.state_matrix.bottomRightCorner<3, 3>() = -(inverse_inertia.asDiagonal() * cross_product_matrix(rate));
  sdc.input_matrix.bottomRows<3>() = inverse_inertia.asDiagonal();
  return sdc;
}

SubsystemVector translation_subsystem_state(const QuaternionState& x) {
  SubsystemVector xt;
  xt << x.segment<3>(qs::kPosition), x.segment<3>(qs::kVelocity);
  return xt;
}

SubsystemVector orientation_subsystem_state(const QuaternionState& x) {
  SubsystemVector xo;
  xo << x.segment<3>(qs::kQuaternion + 1), x.segment<3>(qs::kBodyRate);
  return xo;
}

Eigen::Vector3d translation_subsystem_input(const QuadrotorParameters& p, const QuaternionState& x, double thrust_n,
                                            const SdcOptions& options) {
  Eigen::Vector3d force_n = thrust_axis(x.segment<4>(qs::kQuaternion)) * thrust_n;
  force_n(2) -= p.mass_kg * p.gravity_m_per_s2;
  return options.translation_input == TranslationInput::Force ? force_n : Eigen::Vector3d(force_n / p.mass_kg);
}

}  // namespace qsddre::quadrotor
