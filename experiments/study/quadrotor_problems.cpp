#include "experiments/study/quadrotor_problems.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "experiments/core/flight.hpp"
#include "experiments/core/table.hpp"
#include "models/quadrotor/sdc_factorisation.hpp"

namespace qsddre::experiments {

namespace qs = quadrotor::quaternion_state;

namespace {

std::size_t nearest_row(const std::vector<double>& t, double time_s) {
  const auto it = std::min_element(t.begin(), t.end(),
                                   [&](double a, double b) { return std::abs(a - time_s) < std::abs(b - time_s); });
  return static_cast<std::size_t>(it - t.begin());
}

Scenario builtin(const char* name) {
  return load_scenario(builtin_scenario_directory() / (std::string(name) + ".json"));
}

}  // namespace

quadrotor::QuaternionState logged_quaternion_state(const TimeSeries& series, std::size_t row) {
  const std::size_t first = series.column_index("x_m");
  quadrotor::QuaternionState x;
  for (int i = 0; i < qs::kSize; ++i) x(i) = series.value(row, first + static_cast<std::size_t>(i));
  return x;
}

std::vector<SampledState> states_along_flight(const Scenario& scenario, const FlightSampling& sampling) {
  Scenario s = scenario;
  s.controller.sddre.translation_solver = s.controller.sddre.orientation_solver = "lyapunov-negative";
  s.log_rate_hz = s.control_rate_hz;  // every control step: the sample is the state at the requested time
  double last_s = sampling.peak_pitch ? sampling.peak_pitch_search_until_s : 0.0;
  for (double t : sampling.times_s) last_s = std::max(last_s, t);
  // Stop the run after the last sample; the controller keeps its tf, so the
  // horizon tf - t and hence the trajectory are those of the full flight.
  s.final_time_s = std::min(scenario.final_time_s, last_s + 1.0 / s.control_rate_hz);
  const FlightOutcome flown = fly(s, "sddre");
  const std::vector<double> t = flown.series.column("t_s");
  if (t.empty() || t.back() + 0.5 / s.control_rate_hz < std::min(last_s, scenario.final_time_s))
    throw std::runtime_error("states_along_flight: " + scenario.name + " stopped at " +
                             Table::number(flown.stop_time_s, 4) + " s before the last sample time " +
                             Table::number(last_s, 4) + " s: " + flown.message);

  std::vector<SampledState> out;
  for (double time_s : sampling.times_s) {
    const std::size_t r = nearest_row(t, time_s);
    out.push_back({scenario.name, "t" + Table::number(t[r], 4), t[r], logged_quaternion_state(flown.series, r)});
  }
  if (sampling.peak_pitch) {
    const std::vector<double> pitch = flown.series.column("pitch_heading_deg");
    std::size_t peak = 0;
    for (std::size_t r = 0; r < pitch.size() && t[r] <= sampling.peak_pitch_search_until_s; ++r)
      if (pitch[r] > pitch[peak]) peak = r;
    out.push_back({scenario.name, "t" + Table::number(t[peak], 4) + "_peak_pitch", t[peak],
                   logged_quaternion_state(flown.series, peak)});
  }
  std::sort(out.begin(), out.end(), [](const SampledState& a, const SampledState& b) { return a.time_s < b.time_s; });
  return out;
}

SubsystemProblems subsystem_problems_at(const Scenario& s, const quadrotor::QuaternionState& x_logged) {
  quadrotor::QuaternionState x = x_logged;
  if (x(qs::kQuaternion) < 0.0) x.segment<4>(qs::kQuaternion) *= -1.0;
  const auto& plant = s.controller.plant;
  const auto& c = s.controller.sddre;
  const auto t = quadrotor::translation_sdc(plant, x, c.sdc);
  const auto o = quadrotor::orientation_sdc(plant, x, c.sdc);
  return {{t.state_matrix, t.input_matrix, c.translation.state_weight, c.translation.input_weight,
           c.translation.terminal_weight},
          {o.state_matrix, o.input_matrix, c.orientation.state_weight, c.orientation.input_weight,
           c.orientation.terminal_weight}};
}

std::vector<StudyProblem> sampled_subsystem_problems(const Scenario& scenario,
                                                     const std::vector<SampledState>& states) {
  std::vector<StudyProblem> out;
  for (const auto& s : states) {
    SubsystemProblems p = subsystem_problems_at(scenario, s.state);
    const std::string where = " at t = " + Table::number(s.time_s, 4) + " s of the flown " + scenario.name +
                              (s.label.find("peak_pitch") != std::string::npos ? " (peak pitch)" : "");
    out.push_back({scenario.name + "_translation_" + s.label, "Section 6 translation subsystem" + where,
                   std::move(p.translation)});
    out.push_back({scenario.name + "_orientation_" + s.label, "Section 6 orientation subsystem" + where,
                   std::move(p.orientation)});
  }
  return out;
}

std::vector<StudyProblem> flown_quadrotor_problems(bool quick) {
  const Scenario regulation = builtin("regulation"), cobra = builtin("cobra");
  FlightSampling regulation_times, cobra_times;
  regulation_times.times_s = quick ? std::vector<double>{1.0} : std::vector<double>{0.5, 2.0, 5.0, 9.0};
  cobra_times.times_s = quick ? std::vector<double>{} : std::vector<double>{0.5, 2.0, 5.0};
  cobra_times.peak_pitch = true;
  std::vector<StudyProblem> out =
      sampled_subsystem_problems(regulation, states_along_flight(regulation, regulation_times));
  for (auto& p : sampled_subsystem_problems(cobra, states_along_flight(cobra, cobra_times)))
    out.push_back(std::move(p));
  return out;
}

std::vector<StudyProblem> cobra_peak_pitch_problems() {
  const Scenario cobra = builtin("cobra");
  FlightSampling peak;
  peak.peak_pitch = true;
  return sampled_subsystem_problems(cobra, states_along_flight(cobra, peak));
}

}  // namespace qsddre::experiments
