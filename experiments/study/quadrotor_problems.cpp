#include "experiments/study/quadrotor_problems.hpp"

#include <cmath>
#include <numbers>

#include "models/quadrotor/quaternion.hpp"
#include "models/quadrotor/sdc_factorisation.hpp"

namespace qsddre::experiments {

namespace {
SubsystemWeights weights(double q_first, double q_second, double factor) {
  SubsystemWeights w;
  w.state_weight_diagonal << q_first, q_first, q_first, q_second, q_second, q_second;
  w.terminal_weight_factor = factor;
  return w;
}

riccati::DynamicProblem to_problem(const quadrotor::SubsystemSdc& sdc, const SubsystemWeights& w) {
  const Eigen::MatrixXd Q = w.state_weight_diagonal.asDiagonal();
  return {sdc.state_matrix, sdc.input_matrix, Q, Eigen::MatrixXd(w.input_weight_diagonal.asDiagonal()),
          w.terminal_weight_factor * Q};
}
}  // namespace

SubsystemWeights regulation_translation_weights() { return weights(0.1, 0.2, 100.0); }
SubsystemWeights regulation_orientation_weights() { return weights(2.0, 0.0, 10.0); }
SubsystemWeights cobra_translation_weights() { return weights(1.0, 0.5, 10.0); }

std::vector<SampledState> envelope_states() {
  using quadrotor::QuaternionState;
  namespace qs = quadrotor::quaternion_state;
  auto make = [](const std::string& label, const Eigen::Vector3d& rpy_rad, const Eigen::Vector3d& rate_rad_per_s) {
    QuaternionState x = QuaternionState::Zero();
    x.segment<4>(qs::kQuaternion) = quadrotor::quaternion_from_euler(rpy_rad);
    x.segment<3>(qs::kBodyRate) = rate_rad_per_s;
    return SampledState{label, x};
  };
  constexpr double deg = std::numbers::pi / 180.0;
  return {make("level", {0, 0, 0}, {0, 0, 0}),
          make("tilted", {20 * deg, -15 * deg, 30 * deg}, {0.5, -0.3, 0.2}),
          make("cobra_pitch80", {0, 80 * deg, 0}, {0, 4.0, 0}),
          make("spinning", {5 * deg, 5 * deg, 0}, {2.0, -1.5, 6.0})};
}

std::vector<StudyProblem> quadrotor_subsystem_problems(const quadrotor::QuadrotorParameters& plant,
                                                       const std::vector<SampledState>& states,
                                                       const SubsystemWeights& translation,
                                                       const SubsystemWeights& orientation,
                                                       const std::string& prefix) {
  std::vector<StudyProblem> out;
  for (const auto& s : states) {
    out.push_back({prefix + "translation_" + s.label, "Section 6 translation subsystem at state " + s.label,
                   to_problem(quadrotor::translation_sdc(plant, s.state), translation)});
    out.push_back({prefix + "orientation_" + s.label, "Section 6 orientation subsystem at state " + s.label,
                   to_problem(quadrotor::orientation_sdc(plant, s.state), orientation)});
  }
  return out;
}

}  // namespace qsddre::experiments
