// Controllers at their equilibrium, and the quaternion hemisphere.
#include <gtest/gtest.h>

#include <cmath>

#include "models/control/controller_registry.hpp"
#include "models/control/controller_stats.hpp"
#include "models/quadrotor/quaternion.hpp"
#include "models/quadrotor/state_layout.hpp"
#include "tests/support/quadrotor_problems.hpp"

namespace qc = qsddre::control;
namespace qq = qsddre::quadrotor;

namespace {

Eigen::VectorXd state_at(const qc::Controller& c, const Eigen::Vector3d& p, const Eigen::Vector3d& euler) {
  if (c.plant_kind() == qc::PlantKind::Euler) {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(qq::euler_state::kSize);
    x.segment<3>(qq::euler_state::kPosition) = p;
    x.segment<3>(qq::euler_state::kEuler) = euler;
    return x;
  }
  Eigen::VectorXd x = Eigen::VectorXd::Zero(qq::quaternion_state::kSize);
  x.segment<3>(qq::quaternion_state::kPosition) = p;
  x.segment<4>(qq::quaternion_state::kQuaternion) = qq::quaternion_from_euler(euler);
  return x;
}

}  // namespace

class EveryController : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryController, AtTheTargetCommandsHoverThrustAndZeroTorque) {
  const qc::ControllerOptions options = qsddre::testing::regulation_scenario().controller;
  auto controller = qc::controller_registry().create(GetParam(), options);
  qc::Reference target;
  target.position_m = {-2, 3, 1.5};
  Eigen::VectorXd diagnostics(static_cast<Eigen::Index>(controller->diagnostic_names().size()));
  for (double t_s : {0.0, 5.0, 10.0, 12.0}) {  // 12 s: after tf the horizon is clamped at 0
    const auto command = controller->compute(t_s, state_at(*controller, target.position_m, Eigen::Vector3d::Zero()),
                                             target, diagnostics);
    // Zero error: u_t = 0 exactly, R3 = e3 exactly, so T_B = m g to the last bit.
    EXPECT_DOUBLE_EQ(command.thrust_n, options.plant.mass_kg * options.plant.gravity_m_per_s2) << "t = " << t_s;
    EXPECT_EQ(command.torque_nm, Eigen::Vector3d::Zero()) << "t = " << t_s;
  }
}

TEST_P(EveryController, DiagnosticsAreFinite) {
  auto controller = qc::controller_registry().create(GetParam(), qsddre::testing::regulation_scenario().controller);
  qc::Reference target;
  target.position_m = {-2, 3, 1.5};
  Eigen::VectorXd diagnostics(static_cast<Eigen::Index>(controller->diagnostic_names().size()));
  diagnostics.setConstant(std::nan(""));
  const auto command =
      controller->compute(0.0, state_at(*controller, {0, 0, 0}, {0.1, -0.2, 0.3}), target, diagnostics);
  EXPECT_TRUE(std::isfinite(command.thrust_n));
  EXPECT_TRUE(command.torque_nm.allFinite());
  // Residuals are NaN where a solver has no residual to report (documented NaN = not applicable).
  const std::vector<std::string> names = controller->diagnostic_names();
  for (Eigen::Index i = 0; i < diagnostics.size(); ++i) {
    const std::string& name = names[static_cast<std::size_t>(i)];
    if (name.find("residual") == std::string::npos) {
      EXPECT_TRUE(std::isfinite(diagnostics(i))) << name;
    }
  }
}

// compute() (the base class) checks both sizes for every controller: a state
// of the other plant's layout and a diagnostics vector one entry too long are
// refused with the controller's name and both sizes, before do_compute().
TEST_P(EveryController, ComputeRefusesAStateOrDiagnosticsOfTheWrongSize) {
  auto controller = qc::controller_registry().create(GetParam(), qsddre::testing::regulation_scenario().controller);
  const Eigen::VectorXd x = state_at(*controller, {0, 0, 0}, {0, 0, 0});
  const bool euler = controller->plant_kind() == qc::PlantKind::Euler;
  const Eigen::VectorXd other_layout =
      Eigen::VectorXd::Zero(euler ? qq::quaternion_state::kSize : qq::euler_state::kSize);
  const auto count = static_cast<Eigen::Index>(controller->diagnostic_names().size());
  Eigen::VectorXd diagnostics(count), wrong_diagnostics(count + 1);
  try {
    (void)controller->compute(0.0, other_layout, {}, diagnostics);
    ADD_FAILURE() << GetParam() << ": a state of the wrong size was accepted";
  } catch (const std::invalid_argument& e) {
    const std::string expected = "controller " + GetParam() + ": state has " + std::to_string(other_layout.size()) +
                                 " entries, the " + (euler ? "Euler" : "quaternion") + " plant's state has " +
                                 std::to_string(x.size());
    EXPECT_EQ(std::string(e.what()), expected);
  }
  EXPECT_THROW((void)controller->compute(0.0, x, {}, wrong_diagnostics), std::invalid_argument) << GetParam();
  EXPECT_NO_THROW((void)controller->compute(0.0, x, {}, diagnostics)) << GetParam();
}

// stats() is the generic record of a controller's solves: one entry per
// solving subsystem, one solve per compute() each; none for the baselines.
TEST_P(EveryController, StatsCountOneSolvePerSubsystemAndStep) {
  auto controller = qc::controller_registry().create(GetParam(), qsddre::testing::regulation_scenario().controller);
  qc::Reference target;
  target.position_m = {-2, 3, 1.5};
  Eigen::VectorXd diagnostics(static_cast<Eigen::Index>(controller->diagnostic_names().size()));
  constexpr int kSteps = 3;
  for (int k = 0; k < kSteps; ++k)
    (void)controller->compute(0.1 * k, state_at(*controller, {0, 0, 0}, {0.1, -0.2, 0.3}), target, diagnostics);
  const qc::ControllerStats stats = controller->stats();
  if (controller->plant_kind() == qc::PlantKind::Euler) {
    EXPECT_TRUE(stats.solves.empty()) << GetParam();  // PD and SMC solve no Riccati equation
    return;
  }
  ASSERT_EQ(stats.solves.size(), 2u) << GetParam();
  for (const char* subsystem : {"translation", "orientation"}) {
    const auto* record = stats.find(subsystem);
    ASSERT_NE(record, nullptr) << GetParam() << " " << subsystem;
    EXPECT_EQ(record->statuses.total(), kSteps) << GetParam() << " " << subsystem;
  }
  EXPECT_EQ(stats.solver_failures(), 0) << GetParam();
  controller->reset();
  EXPECT_EQ(controller->stats().find("translation")->statuses.total(), 0) << GetParam();  // reset forgets the record
}

// Every registered controller, so that a new one is tested without editing this file.
INSTANTIATE_TEST_SUITE_P(Registered, EveryController, ::testing::ValuesIn(qc::controller_registry().names()));

TEST(ControllerRegistry, ListsTheBuiltinsSortedAndRoundTrips) {
  const auto names = qc::controller_registry().names();
  EXPECT_EQ(names, (std::vector<std::string>{"pd", "sddre", "sdre", "smc"}));
  for (const auto& n : names)
    EXPECT_EQ(qc::controller_registry().create(n, qsddre::testing::regulation_scenario().controller)->name(), n);
}

TEST(SddreController, QAndMinusQGiveTheSameCommand) {
  for (const char* name : {"sddre", "sdre"}) {
    auto controller = qc::controller_registry().create(name, qsddre::testing::regulation_scenario().controller);
    qc::Reference target;
    target.position_m = {-2, 3, 1.5};
    Eigen::VectorXd diagnostics(static_cast<Eigen::Index>(controller->diagnostic_names().size()));
    Eigen::VectorXd x = state_at(*controller, {0.3, -0.2, 0.5}, {0.4, -0.7, 2.5});
    x.segment<3>(qq::quaternion_state::kVelocity) << 0.5, -0.1, 0.2;
    x.segment<3>(qq::quaternion_state::kBodyRate) << 0.3, 0.2, -0.4;
    Eigen::VectorXd x_flipped = x;
    x_flipped.segment<4>(qq::quaternion_state::kQuaternion) *= -1.0;
    const auto a = controller->compute(1.0, x, target, diagnostics);
    controller->reset();
    const auto b = controller->compute(1.0, x_flipped, target, diagnostics);
    // The hemisphere step maps -q back to q exactly (a sign flip), so both
    // commands come from bit-identical inputs.
    EXPECT_EQ(a.thrust_n, b.thrust_n) << name;
    EXPECT_EQ(a.torque_nm, b.torque_nm) << name;
    EXPECT_GT(a.torque_nm.norm(), 1e-3) << name;  // a real command, not a trivial zero
  }
}

TEST(SddreController, UnknownSolverNameThrowsListingTheChoices) {
  qc::ControllerOptions o = qsddre::testing::regulation_scenario().controller;
  o.sddre.translation_solver = "no-such-solver";
  EXPECT_THROW((void)qc::controller_registry().create("sddre", o), qsddre::UnknownNameError);
}
