// The quadrotor subsystems from the product's model and scenario (quadrotor_problems.hpp).
#include "tests/support/quadrotor_problems.hpp"

#include "models/quadrotor/sdc_factorisation.hpp"
#include "models/quadrotor/state_layout.hpp"

namespace qsddre::testing {
namespace {

namespace qs = quadrotor::quaternion_state;

riccati::SubsystemProblem problem(const quadrotor::SubsystemSdc& sdc, const control::SubsystemWeights& weights) {
  riccati::SubsystemProblem p;
  p.A = sdc.state_matrix;
  p.B = sdc.input_matrix;
  p.Q = weights.state_weight;
  p.R = weights.input_weight;
  p.F = weights.terminal_weight;
  return p;
}

quadrotor::QuaternionState state_at(const Eigen::Vector4d& q, const Eigen::Vector3d& rate_rad_s) {
  quadrotor::QuaternionState x = quadrotor::QuaternionState::Zero();
  x.segment<4>(qs::kQuaternion) = q;
  x.segment<3>(qs::kBodyRate) = rate_rad_s;
  return x;
}

}  // namespace

const experiments::Scenario& regulation_scenario() {
  static const experiments::Scenario scenario =
      experiments::load_scenario(experiments::builtin_scenario_directory() / "regulation.json");
  return scenario;
}

riccati::SubsystemProblem translation_problem() {
  const control::ControllerOptions& c = regulation_scenario().controller;
  const auto x = state_at(Eigen::Vector4d(1, 0, 0, 0), Eigen::Vector3d::Zero());
  return problem(quadrotor::translation_sdc(c.plant, x, c.sddre.sdc), c.sddre.translation);
}

riccati::SubsystemProblem orientation_problem(const Eigen::Vector4d& q, const Eigen::Vector3d& rate_rad_s) {
  const control::ControllerOptions& c = regulation_scenario().controller;
  return problem(quadrotor::orientation_sdc(c.plant, state_at(q, rate_rad_s), c.sddre.sdc), c.sddre.orientation);
}

}  // namespace qsddre::testing
