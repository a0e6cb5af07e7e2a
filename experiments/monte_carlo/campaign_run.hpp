#pragma once
// One run of a campaign: case `index` (its sampled conditions, a pure
// function of the campaign seed and the index) flown by one of the
// campaign's controllers, and the one-line record the campaign keeps of it
// (runs.csv: one header row, one line per run, numbers in %.17g so that a
// line read back is the same run bit for bit).
//
// Record columns: case, controller, status, success, final_error_m (at the
// last logged sample: tf, or the stop), energy (metrics.hpp), peak_tilt_deg
// (largest angle between body z and world z), initial_tilt_deg,
// solver_failures, longest_failure_streak, saturated_steps, stop_time_s,
// mass_model_error (controller mass / plant mass - 1), gust_peak_force_n.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "experiments/core/flight.hpp"
#include "experiments/monte_carlo/campaign.hpp"
#include "experiments/monte_carlo/disturbances.hpp"

namespace qsddre::experiments {

struct CaseConditions {
  long index = 0;
  InitialState initial;
  quadrotor::Quaternion initial_attitude = quadrotor::Quaternion(1.0, 0.0, 0.0, 0.0);
  quadrotor::QuadrotorParameters controller_model;  ///< the plant is the scenario's
  WindGust gust;
  std::uint64_t noise_seed = 0;
};

/// Throws std::out_of_range for an index outside [0, campaign.runs).
[[nodiscard]] CaseConditions sample_case(const Campaign& campaign, long index);

struct RunRecord {
  long case_index = 0;
  std::string controller;  ///< CampaignController::label
  std::string status;      ///< to_string(RunStatus)
  bool success = false;
  double final_error_m = 0.0;
  double energy = 0.0;
  double peak_tilt_deg = 0.0;
  double initial_tilt_deg = 0.0;
  long solver_failures = 0;
  long longest_failure_streak = 0;
  long saturated_steps = 0;
  double stop_time_s = 0.0;
  double mass_model_error = 0.0;
  double gust_peak_force_n = 0.0;
};

[[nodiscard]] std::string run_csv_header();
/// One CSV line, without the newline.
[[nodiscard]] std::string format_run(const RunRecord& record);
/// The record of a line format_run() wrote; empty when malformed.
[[nodiscard]] std::optional<RunRecord> parse_run(std::string_view line);

/// Flies case `index` with campaign.controllers[controller]. The flight's
/// outcome (time series included) is copied to *outcome when given.
[[nodiscard]] RunRecord fly_case(const Campaign& campaign, long index, std::size_t controller,
                                 FlightOutcome* outcome = nullptr);

}  // namespace qsddre::experiments
