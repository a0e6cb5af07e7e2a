#pragma once
// State-dependent coefficient (SDC) factorisations of Section 6 for the two
// subsystems of the SDDRE cascade, 6 states and 3 inputs each, evaluated on
// the 13-state quaternion plant (Eq. 9).
//
// Translation: x_t = [xi1; xi1_dot] (world position, world velocity), u_t an
// acceleration (m/s^2) in world axes, u_t = R3(q) T_B / m - g e3:
//   A_t(x) = [[0, R(q) -> I], [0, -D/m]],   B_t = [[0], [I]].
//   The paper writes R(q) in the top-right block and assumes hover
//   (R(q) ~ I) "to make the factorisation possible". With the world-frame
//   velocity as the state (quaternion_plant.hpp) the identity is exact; the
//   printed R(q) block (TranslationKinematics::RotationMatrix) makes the
//   position rate R(q) xi1_dot, in error by exactly (R(q) - I) xi1_dot.
//   B_t: the paper's B_t is printed as I/m, but its thrust formula
//   T_B = m R3 . (u_t + g e3) and Eq. (26) treat u_t as an acceleration, so the
//   default is B_t = [0; I] (TranslationInput::Acceleration); with
//   TranslationInput::Force, B_t = [0; I/m] and u_t = R3 T_B - m g e3 (N).
//   TranslationInput::PrintedMassScaled is the literal reading: B_t = [0; I/m]
//   with R_t = I in the Riccati, and u_t = -R_t^-1 B_t^T K_t x_t used as
//   printed, as the acceleration of Eq. (26) and the thrust formula (no
//   division by m): a 1/m-scaled gain whose units do not balance.
//   The drag block -D/m is exact.
// Orientation: x_o = [q_v; nu2] (vector part of q, body rate), u_o = tau_B (N m):
//   A_o(x) = [[0, c Q(2:4,2:4)], [0, -J^-1 [nu2 x] J]],   B_o = [[0], [J^-1]].
//   Q(2:4,2:4) = q0 I + [q_v x]. Dropping the first column of Q(q) is exact
//   (it multiplies the zero scalar part of [0; nu2] in Eq. 4); dropping the
//   first row drops q0' = -1/2 q_v . nu2, which is not a subsystem state (q0
//   enters A_o as a parameter). The paper drops the 1/2 of Eq. (4): c = 1
//   (QuaternionRateFactor::Paper, the default) makes A_o x_o's kinematic rows
//   2 q_v', an error of exactly +1/2 Q(2:4,2:4) nu2; c = 1/2
//   (QuaternionRateFactor::Exact) is the exact factorisation.
//   Rate block: the paper writes -J^-1 [nu2 x I]; reading I as the inertia
//   (as in J_c = W^T I W of Section 7) gives -J^-1 [nu2 x] J, exact for
//   Eq. (8) (OrientationRateBlock::Gyroscopic, default). Reading I as the
//   identity (OrientationRateBlock::CrossIdentity) gives -J^-1 [nu2 x] whose
//   product with nu2 vanishes: it drops the gyroscopic term -J^-1 nu2 x J nu2.
// Choices recorded in papers/nekoo2022/choices.md.

#include <Eigen/Core>

#include "models/quadrotor/parameters.hpp"
#include "models/quadrotor/state_layout.hpp"

namespace qsddre::quadrotor {

enum class TranslationKinematics {
  HoverIdentity,   ///< top-right block I (the paper's hover assumption; exact for world velocity)
  RotationMatrix,  ///< top-right block R(q) as printed
};
enum class TranslationInput {
  Acceleration,       ///< B_t = [0; I], u_t in m/s^2 (default)
  Force,              ///< B_t = [0; I/m], u_t in N
  PrintedMassScaled,  ///< B_t = [0; I/m] in the Riccati, u_t used as an acceleration as printed (literal)
};
enum class QuaternionRateFactor {
  Paper,  ///< A_o kinematic block Q(2:4,2:4), as printed (default)
  Exact,  ///< 1/2 Q(2:4,2:4), Eq. (4)
};
enum class OrientationRateBlock {
  Gyroscopic,     ///< -J^-1 [nu2 x] J, exact (default)
  CrossIdentity,  ///< -J^-1 [nu2 x], literal reading with I = identity
};

struct SdcOptions {
  TranslationKinematics translation_kinematics = TranslationKinematics::HoverIdentity;
  TranslationInput translation_input = TranslationInput::Acceleration;
  QuaternionRateFactor quaternion_rate_factor = QuaternionRateFactor::Paper;
  OrientationRateBlock orientation_rate_block = OrientationRateBlock::Gyroscopic;
};

using SubsystemVector = Eigen::Matrix<double, 6, 1>;

struct SubsystemSdc {
  Eigen::Matrix<double, 6, 6> state_matrix;  ///< A(x)
  Eigen::Matrix<double, 6, 3> input_matrix;  ///< B(x)
};

/// A_t(x), B_t of Section 6.
[[nodiscard]] SubsystemSdc translation_sdc(const QuadrotorParameters& parameters, const QuaternionState& x,
                                           const SdcOptions& options = {});
/// A_o(x), B_o of Section 6.
[[nodiscard]] SubsystemSdc orientation_sdc(const QuadrotorParameters& parameters, const QuaternionState& x,
                                           const SdcOptions& options = {});

/// x_t = [xi1; xi1_dot].
[[nodiscard]] SubsystemVector translation_subsystem_state(const QuaternionState& x);
/// x_o = [q1 q2 q3; p q r].
[[nodiscard]] SubsystemVector orientation_subsystem_state(const QuaternionState& x);
/// The u_t that thrust T_B realises at attitude q: R3(q) T_B / m - g e3
/// (Acceleration, PrintedMassScaled) or R3(q) T_B - m g e3 (Force).
[[nodiscard]] Eigen::Vector3d translation_subsystem_input(const QuadrotorParameters& parameters,
                                                          const QuaternionState& x, double thrust_n,
                                                          const SdcOptions& options = {});

}  // namespace qsddre::quadrotor
