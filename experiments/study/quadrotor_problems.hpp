#pragma once
// Frozen translation and orientation subsystem problems (paper Section 6) of
// the quadrotor at states sampled along flown trajectories — the quadrotor
// part of the Riccati accuracy study's problem set (states sampled along the
// regulation and Cobra trajectories).
//
// A scenario is flown once with the SDDRE cascade (lyapunov-negative on both
// subsystems, the paper's setup: 1 kHz control, RK4), logged at every control
// step, and the logged states nearest to the requested times are taken; the
// Cobra's peak pitch (largest pitch in the heading plane, metrics.hpp) can be
// requested as well. The flight stops after the last requested time (the
// controller's tf is kept, so the states are those of the full flight).

#include <string>
#include <vector>

#include "experiments/core/scenario.hpp"
#include "experiments/core/time_series.hpp"
#include "experiments/study/problem_set.hpp"
#include "models/quadrotor/state_layout.hpp"

namespace qsddre::experiments {

/// A plant state taken from a flight, e.g. {"cobra", "t1.42_peak_pitch", 1.42, x}.
struct SampledState {
  std::string scenario;
  std::string label;  ///< "t<time>" plus "_peak_pitch" for the Cobra's peak
  double time_s = 0.0;
  quadrotor::QuaternionState state;
};

/// The quaternion-plant state logged in row `row` of a flight's series.
[[nodiscard]] quadrotor::QuaternionState logged_quaternion_state(const TimeSeries& series, std::size_t row);

/// Where to sample a flight.
struct FlightSampling {
  std::vector<double> times_s;
  bool peak_pitch = false;                 ///< also the state of largest heading-plane pitch
  double peak_pitch_search_until_s = 3.0;  ///< the peak is searched on [0, this] (the Cobra's is near 1.4 s)
};

/// Flies `scenario` (controller "sddre", lyapunov-negative) and returns the
/// logged states nearest to the requested times (and the peak pitch).
/// Throws std::runtime_error if the flight does not reach the last time.
[[nodiscard]] std::vector<SampledState> states_along_flight(const Scenario& scenario, const FlightSampling& sampling);

/// The frozen problems the SDDRE cascade solves at state x: the SDC matrices
/// of Section 6 with the scenario's weights. The attitude is taken in the
/// hemisphere q0 >= 0 (the controller picks the hemisphere closest to q_des,
/// which is the same one away from large attitude errors).
struct SubsystemProblems {
  riccati::DynamicProblem translation, orientation;
};
[[nodiscard]] SubsystemProblems subsystem_problems_at(const Scenario& scenario, const quadrotor::QuaternionState& x);

/// Both subsystem problems at every sampled state, named
/// "<scenario>_<translation|orientation>_<label>".
[[nodiscard]] std::vector<StudyProblem> sampled_subsystem_problems(const Scenario& scenario,
                                                                   const std::vector<SampledState>& states);

/// The study's quadrotor problems: regulation (Section 7.1) at t = 0.5, 2,
/// 5, 9 s and Cobra (Section 7.2) at t = 0.5, 2, 5 s and its peak pitch;
/// quick: regulation at 1 s and the Cobra's peak pitch.
[[nodiscard]] std::vector<StudyProblem> flown_quadrotor_problems(bool quick);

/// The Cobra's translation and orientation problems at its peak pitch (the
/// most aggressive sampled state), named as above.
[[nodiscard]] std::vector<StudyProblem> cobra_peak_pitch_problems();

}  // namespace qsddre::experiments
