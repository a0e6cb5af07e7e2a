// The readings of the paper's SDDRE and SMC laws (sddre_options.hpp, smc_gains.hpp):
// each against the default, through a relation derived by hand from the law
// (never the code's own output alone). At level attitude with zero rates the
// cascade's thrust is T_B = m (u_t,z + g), so u_t,z = T_B / m - g.
#include <gtest/gtest.h>

#include "models/control/controller_registry.hpp"
#include "models/quadrotor/state_layout.hpp"
#include "tests/support/quadrotor_problems.hpp"

namespace qc = qsddre::control;
namespace qq = qsddre::quadrotor;

namespace {

/// A state at level attitude, zero body rate: position p, velocity v.
Eigen::VectorXd level_state(const qc::Controller& c, const Eigen::Vector3d& p, const Eigen::Vector3d& v) {
  if (c.plant_kind() == qc::PlantKind::Euler) {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(qq::euler_state::kSize);
    x.segment<3>(qq::euler_state::kPosition) = p;
    x.segment<3>(qq::euler_state::kVelocity) = v;
    return x;
  }
  Eigen::VectorXd x = Eigen::VectorXd::Zero(qq::quaternion_state::kSize);
  x.segment<3>(qq::quaternion_state::kPosition) = p;
  x.segment<3>(qq::quaternion_state::kVelocity) = v;
  x(qq::quaternion_state::kQuaternion) = 1.0;
  return x;
}

qc::ControlCommand command(const std::string& name, const qc::ControllerOptions& o, const Eigen::Vector3d& p,
                           const Eigen::Vector3d& v, double target_yaw_rad = 0.0) {
  auto c = qc::controller_registry().create(name, o);
  Eigen::VectorXd diagnostics(static_cast<Eigen::Index>(c->diagnostic_names().size()));
  qc::Reference target;
  target.yaw_rad = target_yaw_rad;
  return c->compute(2.0, level_state(*c, p, v), target, diagnostics);
}

double vertical_input(const qc::ControllerOptions& o, const qc::ControlCommand& c) {
  return c.thrust_n / o.plant.mass_kg - o.plant.gravity_m_per_s2;
}

const Eigen::Vector3d kBelow{0.0, 0.0, -0.3};  // 0.3 m below the target: only a vertical error

}  // namespace

// Force and literal readings share B_t = [0; I/m] and R_t, hence K_t; the
// force reading divides u_t = -R^-1 B^T K x by m, the literal one does not.
TEST(SddreReadings, LiteralInputIsMTimesTheForceReadingsAcceleration) {
  qc::ControllerOptions force = qsddre::testing::regulation_scenario().controller,
                        literal = qsddre::testing::regulation_scenario().controller;
  force.sddre.sdc.translation_input = qq::TranslationInput::Force;
  literal.sddre.sdc.translation_input = qq::TranslationInput::PrintedMassScaled;
  const double u_force = vertical_input(force, command("sddre", force, kBelow, Eigen::Vector3d::Zero()));
  const double u_literal = vertical_input(literal, command("sddre", literal, kBelow, Eigen::Vector3d::Zero()));
  ASSERT_GT(u_force, 0.0);  // below the target: push up
  // 1e-12: each u is T_B / m - g with T_B = m (u + g) rounded: ~1e-15 absolute on u ~ 0.01 .. 1 m/s^2.
  EXPECT_NEAR(u_literal / u_force, literal.plant.mass_kg, 1e-12);
}

// u_t (N) = D v - m K tanh(s / sigma); divided by m (default) or fed as is.
TEST(SmcReadings, AsPrintedFeedsTheForceAsTheAcceleration) {
  qc::ControllerOptions def = qsddre::testing::regulation_scenario().controller,
                        printed = qsddre::testing::regulation_scenario().controller;
  printed.smc.translation_output = qc::SmcTranslationOutput::AsPrinted;
  const double u_default = vertical_input(def, command("smc", def, kBelow, Eigen::Vector3d::Zero()));
  const double u_printed = vertical_input(printed, command("smc", printed, kBelow, Eigen::Vector3d::Zero()));
  // Analytic: s_z = Lambda_z e_z = 1 * -0.3; u_default = -K_z tanh(s_z / sigma).
  const double expected = -def.smc.k_translation.z() * std::tanh(-0.3 * def.smc.lambda_translation.z() / 0.2);
  EXPECT_NEAR(u_default, expected, 1e-14);  // 1e-14: one rounding of T_B / m - g, |u| ~ 1
  EXPECT_NEAR(u_printed, def.plant.mass_kg * expected, 1e-14);
}

TEST(SmcReadings, PlusSignFlipsTheCorrection) {
  qc::ControllerOptions def = qsddre::testing::regulation_scenario().controller,
                        plus = qsddre::testing::regulation_scenario().controller;
  plus.smc.tanh_sign = qc::SmcTanhSign::Plus;
  const double u_default = vertical_input(def, command("smc", def, kBelow, Eigen::Vector3d::Zero()));
  const double u_plus = vertical_input(plus, command("smc", plus, kBelow, Eigen::Vector3d::Zero()));
  EXPECT_NEAR(u_plus, -u_default, 1e-14);  // zero velocity: no drag term; one rounding each
}

// s = e + Lambda e has no rate term: at the target position with a vertical
// velocity the surface is 0 and only the drag compensation D v / m remains.
TEST(SmcReadings, ErrorOnlySurfaceIgnoresTheVelocity) {
  qc::ControllerOptions def = qsddre::testing::regulation_scenario().controller,
                        error_only = qsddre::testing::regulation_scenario().controller;
  error_only.smc.surface = qc::SmcSurface::ErrorOnly;
  const Eigen::Vector3d v{0.0, 0.0, 0.4};
  const double u_error_only = vertical_input(error_only, command("smc", error_only, Eigen::Vector3d::Zero(), v));
  const double drag = def.plant.drag_kg_per_s.z() * 0.4 / def.plant.mass_kg;
  EXPECT_NEAR(u_error_only, drag, 1e-14);
  const double u_default = vertical_input(def, command("smc", def, Eigen::Vector3d::Zero(), v));
  EXPECT_NEAR(u_default, drag - def.smc.k_translation.z() * std::tanh(0.4 / 0.2), 1e-14);
}

// At eta = 0 with zero rates W = I and every rate term vanishes: the yaw
// torque is J_z alpha_z (acceleration reading) or the generalised torque itself.
TEST(SmcReadings, OrientationTorqueReadingDropsTheInertia) {
  qc::ControllerOptions def = qsddre::testing::regulation_scenario().controller,
                        torque = qsddre::testing::regulation_scenario().controller;
  torque.smc.orientation_units = qc::SmcOrientationUnits::Torque;
  const double yaw_error_rad = -0.1;  // target yaw 0.1 rad, at yaw 0
  const double correction =
      -def.smc.k_orientation.z() * std::tanh(def.smc.lambda_orientation.z() * yaw_error_rad / 0.2);
  const auto c_default = command("smc", def, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0.1);
  const auto c_torque = command("smc", torque, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0.1);
  EXPECT_NEAR(c_default.torque_nm.z(), def.plant.inertia_kg_m2.z() * correction, 1e-16);  // ~1e-2 N m, a few ulps
  EXPECT_NEAR(c_torque.torque_nm.z(), correction, 1e-14);                                 // ~2 N m, a few ulps
}
