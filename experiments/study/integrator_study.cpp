#include "experiments/study/integrator_study.hpp"

#include <chrono>
#include <cmath>

#include "solvers/riccati/finite_horizon/reference_solution.hpp"
#include "solvers/riccati/solver_registry.hpp"

namespace qsddre::experiments {

namespace {

// Errors below this are dominated by round-off (about 1e5 eps): an order
// computed from them would be noise.
constexpr double kRoundOffFloor = 1e-11;

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

IntegratorSetting rk4_setting(double control_interval_s, int substeps) {
  IntegratorSetting s;
  s.integrator = "rk4";
  s.options.max_step_s = control_interval_s / substeps;
  s.accuracy_knob = s.options.max_step_s;
  s.rk4_substeps = substeps;
  s.label = "rk4 h=" + Table::number(s.options.max_step_s, 3);
  return s;
}

IntegratorSetting cvode_setting(ode::CvodeMethod method, double rtol) {
  IntegratorSetting s;
  s.integrator = "cvode";
  s.options.cvode_method = method;
  s.options.relative_tolerance = rtol;
  s.options.absolute_tolerance = rtol * 1e-2;
  s.options.max_step_s = 0.0;  // no hmax: CVODE chooses
  s.accuracy_knob = rtol;
  s.label =
      std::string(method == ode::CvodeMethod::Bdf ? "cvode-bdf" : "cvode-adams") + " rtol=" + Table::number(rtol, 2);
  return s;
}

struct Flown {
  RunResult result;
  double wall_time_s = 0.0;
};

Flown fly(const FlightCase& c, const IntegratorSetting& setting, QuaternionRenormalisation renormalisation) {
  auto plant = c.make_plant();
  auto controller = c.make_controller();
  ClosedLoopOptions options = c.options;
  options.integrator = setting.integrator;
  options.integrator_options = setting.options;
  options.renormalisation = renormalisation;
  ClosedLoopRunner runner(*plant, *controller, options);
  const auto start = std::chrono::steady_clock::now();
  Flown flown{runner.run(c.initial_state, c.reference), 0.0};
  flown.wall_time_s = seconds_since(start);
  return flown;
}

double max_position_error_m(const TimeSeries& a, const TimeSeries& b) {
  const auto n = std::min(a.row_count(), b.row_count());
  double worst = 0.0;
  const std::size_t x = a.column_index("x_m"), y = a.column_index("y_m"), z = a.column_index("z_m");
  for (std::size_t r = 0; r < n; ++r) {
    const Eigen::Vector3d d(a.value(r, x) - b.value(r, x), a.value(r, y) - b.value(r, y),
                            a.value(r, z) - b.value(r, z));
    worst = std::max(worst, d.norm());
  }
  return worst;
}

double max_quaternion_drift(const TimeSeries& s) {
  double worst = 0.0;
  const std::size_t q0 = s.column_index("q0");
  for (std::size_t r = 0; r < s.row_count(); ++r) {
    double norm2 = 0.0;
    for (int i = 0; i < 4; ++i) norm2 += s.value(r, q0 + i) * s.value(r, q0 + i);
    worst = std::max(worst, std::abs(std::sqrt(norm2) - 1.0));
  }
  return worst;
}

}  // namespace

std::vector<IntegratorSetting> plant_integrator_settings(bool quick) {
  std::vector<IntegratorSetting> out;
  for (int substeps : quick ? std::vector<int>{1, 2, 4} : std::vector<int>{1, 2, 4, 8}) {
    IntegratorSetting s;
    s.integrator = "rk4";
    s.rk4_substeps = substeps;
    out.push_back(s);  // step and label are set per flight (its control interval)
  }
  for (auto method : {ode::CvodeMethod::Bdf, ode::CvodeMethod::Adams})
    for (double rtol : quick ? std::vector<double>{1e-6} : std::vector<double>{1e-4, 1e-6, 1e-8, 1e-10})
      out.push_back(cvode_setting(method, rtol));
  return out;
}

std::vector<PlantStudyRow> run_plant_integrator_study(const std::vector<FlightCase>& cases,
                                                      const std::vector<IntegratorSetting>& settings,
                                                      std::vector<std::string>& notes) {
  std::vector<PlantStudyRow> rows;
  for (const auto& c : cases) {
    const double interval_s = 1.0 / c.options.control_rate_hz;
    const Flown reference = fly(c, rk4_setting(interval_s, 64), QuaternionRenormalisation::None);
    const Flown finer = fly(c, rk4_setting(interval_s, 128), QuaternionRenormalisation::None);
    const Flown check = fly(c, cvode_setting(ode::CvodeMethod::Bdf, 1e-12), QuaternionRenormalisation::None);
    if (!reference.result.completed()) notes.push_back(c.name + ": reference run stopped: " + reference.result.message);
    const double reference_floor = (reference.result.final_state - finer.result.final_state).norm();
    const double reference_accuracy = (reference.result.final_state - check.result.final_state).norm();
    notes.push_back(c.name + " (control interval " + Table::number(interval_s, 3) +
                    " s): reference (rk4, 64 sub-steps per control interval) vs 128 sub-steps: " +
                    Table::number(reference_floor, 3) + " (the floor for observed orders), vs cvode-bdf rtol=1e-12: " +
                    Table::number(reference_accuracy, 3) + " in the final state");
    const double simulated_s = reference.result.final_time_s;
    const double order_floor = kOrderFloorFactor * reference_floor;
    // The previous (twice as long) rk4 step's error, per renormalisation policy.
    double previous_rk4_error[2] = {std::nan(""), std::nan("")};
    for (const auto& listed : settings) {
      const IntegratorSetting setting = listed.rk4_substeps > 0 ? rk4_setting(interval_s, listed.rk4_substeps) : listed;
      for (auto policy : {QuaternionRenormalisation::None, QuaternionRenormalisation::EveryControlStep}) {
        const Flown flown = fly(c, setting, policy);
        PlantStudyRow row;
        row.flight = c.name;
        row.setting = setting.label;
        row.integrator = setting.integrator;
        row.accuracy_knob = setting.accuracy_knob;
        row.renormalisation = std::string(to_string(policy));
        row.status = std::string(to_string(flown.result.status));
        row.final_state_error = flown.result.final_state.size() == reference.result.final_state.size()
                                    ? (flown.result.final_state - reference.result.final_state).norm()
                                    : std::nan("");
        row.max_position_error_m = max_position_error_m(flown.result.series, reference.result.series);
        row.observed_order = std::nan("");
        if (setting.integrator != "rk4") {
          row.order_note = "adaptive step (no step to halve)";
        } else {
          double& previous = previous_rk4_error[policy == QuaternionRenormalisation::None ? 0 : 1];
          if (!(row.final_state_error > order_floor) || previous <= order_floor)
            row.order_note = "error below " + Table::number(kOrderFloorFactor, 3) + " x reference floor " +
                             Table::number(reference_floor, 2);
          else if (std::isnan(previous))
            row.order_note = "coarsest step (no 2h run)";
          else
            row.observed_order = std::log2(previous / row.final_state_error);  // settings halve h in order
          previous = row.final_state_error;
        }
        row.rhs_evaluations_per_s =
            static_cast<double>(flown.result.counters.integrator_totals.rhs_evaluations) / simulated_s;
        row.wall_time_per_simulated_s = flown.wall_time_s / simulated_s;
        row.max_quaternion_norm_drift = max_quaternion_drift(flown.result.series);
        rows.push_back(std::move(row));
      }
    }
  }
  return rows;
}

std::vector<RiccatiIntegrationRow> run_riccati_integration_study(const std::vector<StudyProblem>& problems,
                                                                 const std::vector<double>& horizons_s, bool quick) {
  auto& registry = riccati::riccati_solver_registry();
  const std::vector<double> steps =
      quick ? std::vector<double>{4e-3, 2e-3} : std::vector<double>{8e-3, 4e-3, 2e-3, 1e-3, 5e-4};
  const std::vector<double> rtols =
      quick ? std::vector<double>{1e-6} : std::vector<double>{1e-4, 1e-6, 1e-8, 1e-10, 1e-12};
  std::vector<RiccatiIntegrationRow> rows;
  for (const auto& problem : problems) {
    for (double tau : horizons_s) {
      const auto reference = riccati::reference_riccati_solution(problem.problem, tau);
      auto run = [&](const std::string& solver_name, double knob, const riccati::RiccatiSolverOptions& options) {
        auto solver = registry.create<riccati::DynamicRiccatiSolver>(solver_name, options);
        const auto start = std::chrono::steady_clock::now();
        const auto result = solver->solve(problem.problem, tau);
        RiccatiIntegrationRow row{solver_name,
                                  problem.name,
                                  tau,
                                  knob,
                                  std::nan(""),
                                  std::nan(""),
                                  result.diagnostics.rhs_evaluations,
                                  seconds_since(start),
                                  std::string(riccati::to_string(result.status))};
        if (result.K.allFinite() && reference.ok)
          row.relative_error = (result.K - reference.K).norm() / reference.K.norm();
        return row;
      };
      double previous = std::nan("");
      for (double h : steps) {
        riccati::RiccatiSolverOptions options;
        options.backward.max_step_s = h;
        auto row = run("backward-rk4", h, options);
        if (previous > kRoundOffFloor && row.relative_error > kRoundOffFloor)
          row.observed_order = std::log2(previous / row.relative_error);
        previous = row.relative_error;
        rows.push_back(std::move(row));
      }
      for (double rtol : rtols) {
        riccati::RiccatiSolverOptions options;
        options.backward.relative_tolerance = rtol;
        options.backward.absolute_tolerance = rtol * 1e-2;
        rows.push_back(run("backward-cvode", rtol, options));
      }
    }
  }
  return rows;
}

Table plant_study_table(const std::vector<PlantStudyRow>& rows) {
  Table t({"flight", "setting", "integrator", "accuracy_knob", "renormalisation", "final_state_error",
           "max_position_error_m", "observed_order", "order_note", "rhs_evaluations_per_s", "wall_time_per_simulated_s",
           "max_quaternion_norm_drift", "status"});
  for (const auto& r : rows)
    t.add_row({r.flight, r.setting, r.integrator, Table::number(r.accuracy_knob, 3), r.renormalisation,
               Table::number(r.final_state_error, 3), Table::number(r.max_position_error_m, 3),
               Table::number(r.observed_order, 3), r.order_note, Table::number(r.rhs_evaluations_per_s, 4),
               Table::number(r.wall_time_per_simulated_s, 3), Table::number(r.max_quaternion_norm_drift, 3), r.status});
  return t;
}

Table riccati_integration_table(const std::vector<RiccatiIntegrationRow>& rows) {
  Table t({"solver", "problem", "horizon_s", "accuracy_knob", "relative_error", "observed_order", "rhs_evaluations",
           "wall_time_s", "status"});
  for (const auto& r : rows)
    t.add_row({r.solver, r.problem, Table::number(r.horizon_s, 4), Table::number(r.accuracy_knob, 3),
               Table::number(r.relative_error, 3), Table::number(r.observed_order, 3),
               std::to_string(r.rhs_evaluations), Table::number(r.wall_time_s, 3), r.status});
  return t;
}

}  // namespace qsddre::experiments
