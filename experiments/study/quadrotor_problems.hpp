#pragma once
// Frozen translation and orientation subsystem problems (paper Section 6) of
// the quadrotor at given plant states, with given weights — the quadrotor part
// of the Riccati accuracy study's problem set.

#include <string>
#include <vector>

#include "experiments/study/problem_set.hpp"
#include "models/quadrotor/parameters.hpp"
#include "models/quadrotor/state_layout.hpp"

namespace qsddre::experiments {

struct SubsystemWeights {
  Eigen::Matrix<double, 6, 1> state_weight_diagonal;  ///< Q
  double terminal_weight_factor = 1.0;                ///< F = factor * Q
  Eigen::Vector3d input_weight_diagonal = Eigen::Vector3d::Ones();  ///< R
};

/// Section 7.1 (regulation) weights: Q_t = diag(0.1 x3, 0.2 x3), F_t = 100 Q_t;
/// Q_o = diag(2 x3, 0 x3), F_o = 10 Q_o; R = I.
[[nodiscard]] SubsystemWeights regulation_translation_weights();
[[nodiscard]] SubsystemWeights regulation_orientation_weights();
/// Section 7.2 (Cobra) translation weights: Q_t = diag(1 x3, 0.5 x3), F_t = 10 Q_t.
[[nodiscard]] SubsystemWeights cobra_translation_weights();

/// A labelled plant state, e.g. {"cobra_t1.2", x}.
struct SampledState {
  std::string label;
  quadrotor::QuaternionState state;
};

/// Hand-picked attitudes that span the flight envelope (level, tilted,
/// spinning, near-vertical pitch as in the Cobra), used when no trajectory is
/// supplied.
[[nodiscard]] std::vector<SampledState> envelope_states();

/// The translation and orientation problems at each state.
[[nodiscard]] std::vector<StudyProblem> quadrotor_subsystem_problems(const quadrotor::QuadrotorParameters& plant,
                                                                     const std::vector<SampledState>& states,
                                                                     const SubsystemWeights& translation,
                                                                     const SubsystemWeights& orientation,
                                                                     const std::string& prefix);

}  // namespace qsddre::experiments
