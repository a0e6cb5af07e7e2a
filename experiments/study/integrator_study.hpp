#pragma once
// The integrator study (papers/solver-study/): RK4 at several steps and CVODE (BDF and
// Adams) at several tolerances, on the plant in open and closed loop and on
// the backward-integration Riccati solvers: error against a tight reference,
// observed order, cost per simulated second, quaternion norm drift with and
// without renormalisation.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "experiments/core/closed_loop_runner.hpp"
#include "experiments/core/table.hpp"
#include "experiments/study/problem_set.hpp"

namespace qsddre::experiments {

/// One integrator configuration of the study.
struct IntegratorSetting {
  std::string label;       ///< e.g. "rk4 h=2.5e-04", "cvode-bdf rtol=1e-08"
  std::string integrator;  ///< registered name
  ode::IntegratorOptions options;
  double accuracy_knob = 0.0;  ///< the step (s) for rk4, rtol for cvode
  /// rk4: sub-steps per control interval (the step is the flight's control
  /// interval / this, set per flight); 0 for cvode.
  int rk4_substeps = 0;
};

/// RK4 with 1, 2, 4, 8 sub-steps per control interval (quick: 1, 2, 4), so
/// consecutive settings halve the step; CVODE BDF and Adams at rtol 1e-4 ..
/// 1e-10 (atol = rtol / 100; quick: 1e-6).
[[nodiscard]] std::vector<IntegratorSetting> plant_integrator_settings(bool quick);

/// A flight case of the plant study: plant, controller and run options
/// (the integrator fields of the options are overwritten per setting).
struct FlightCase {
  std::string name;
  std::function<std::unique_ptr<quadrotor::QuadrotorPlant>()> make_plant;
  std::function<std::unique_ptr<control::Controller>()> make_controller;
  ClosedLoopOptions options;
  Eigen::VectorXd initial_state;
  control::Reference reference;
};

/// Both errors of an order measurement must exceed the reference floor by
/// this factor: the floor then moves each error by <= 1 %, the order by
/// <= log2(1.01 / 0.99) = 0.03.
inline constexpr double kOrderFloorFactor = 100.0;

struct PlantStudyRow {
  std::string flight;
  std::string setting;
  std::string integrator;
  double accuracy_knob = 0.0;
  std::string renormalisation;
  double final_state_error = 0.0;     ///< ||x(tf) - x_ref(tf)||_2 (mixed units: m, 1, m/s, rad/s)
  double max_position_error_m = 0.0;  ///< over the logged samples
  /// rk4: log2(error(2h) / error(h)) against the previous (twice as long)
  /// step with the same renormalisation; NaN where order_note says why.
  double observed_order = 0.0;
  std::string order_note;              ///< empty when observed_order was measured
  double rhs_evaluations_per_s = 0.0;  ///< per simulated second
  double wall_time_per_simulated_s = 0.0;
  double max_quaternion_norm_drift = 0.0;  ///< max | |q| - 1 | over the logged samples
  std::string status;
};

/// Flies every case with every setting and both renormalisation policies;
/// errors against the case flown with RK4 at 1/64 of the control interval,
/// itself checked against CVODE BDF at rtol 1e-12. The reference's floor is
/// ||x_64(tf) - x_128(tf)|| (RK4 at 64 vs 128 sub-steps: the reference's
/// truncation error plus the round-off both runs carry); an order is
/// reported only where both errors exceed kOrderFloorFactor times it.
[[nodiscard]] std::vector<PlantStudyRow> run_plant_integrator_study(const std::vector<FlightCase>& cases,
                                                                    const std::vector<IntegratorSetting>& settings,
                                                                    std::vector<std::string>& notes);

struct RiccatiIntegrationRow {
  std::string solver;
  std::string problem;
  double horizon_s = 0.0;
  double accuracy_knob = 0.0;  ///< max_step_s (backward-rk4) or rtol (backward-cvode)
  double relative_error = 0.0;
  double observed_order = 0.0;
  long rhs_evaluations = 0;
  double wall_time_s = 0.0;
  std::string status;
};

/// backward-rk4 at several maximum steps and backward-cvode at several
/// tolerances on the given problems and horizons, against the reference.
[[nodiscard]] std::vector<RiccatiIntegrationRow> run_riccati_integration_study(
    const std::vector<StudyProblem>& problems, const std::vector<double>& horizons_s, bool quick);

[[nodiscard]] Table plant_study_table(const std::vector<PlantStudyRow>& rows);
[[nodiscard]] Table riccati_integration_table(const std::vector<RiccatiIntegrationRow>& rows);

}  // namespace qsddre::experiments
