// SDDRE controller cost: one control step of `sddre` (both
// subsystems) with each registered Riccati solver, cold (solver state reset
// before every step) and warm (consecutive states of a regulation flight);
// and a whole 10 s Cobra at 1 kHz with lyapunov-negative and RK4.
// Counters: Riccati calls per step, warm starts and fallbacks.
#include <benchmark/benchmark.h>

#include "experiments/core/flight.hpp"
#include "models/control/controller_registry.hpp"
#include "models/control/sddre_controller.hpp"
#include "solvers/riccati/finite_horizon/finite_horizon_riccati_solver.hpp"
#include "solvers/riccati/solver_registry.hpp"

namespace qe = qsddre::experiments;
namespace qc = qsddre::control;

namespace {

/// 200 consecutive quaternion-plant states (1 kHz) of the paper's regulation, from t = 1 s.
const std::vector<Eigen::VectorXd>& trajectory_states() {
  static const std::vector<Eigen::VectorXd> states = [] {
    qe::Scenario s = qe::load_scenario(qe::builtin_scenario_directory() / "regulation.json");
    s.final_time_s = s.controller.sddre.final_time_s = 1.2;
    s.log_rate_hz = 1000.0;
    const qe::FlightOutcome f = qe::fly(s, "sddre");
    std::vector<Eigen::VectorXd> out;
    for (std::size_t i = 1000; i < f.series.row_count(); ++i) out.push_back(f.series.row(i).segment(1, 13));
    return out;
  }();
  return states;
}

void sddre_step(benchmark::State& state, const std::string& solver, bool warm) {
  qe::Scenario s = qe::load_scenario(qe::builtin_scenario_directory() / "regulation.json");
  s.controller.sddre.translation_solver = s.controller.sddre.orientation_solver = solver;
  auto controller = qc::controller_registry().create("sddre", s.controller);
  const auto& states = trajectory_states();
  Eigen::VectorXd diagnostics(static_cast<Eigen::Index>(controller->diagnostic_names().size()));
  std::size_t i = 0;
  for (auto _ : state) {
    if (!warm) controller->reset();
    const double t_s = 1.0 + 1e-3 * static_cast<double>(i);
    benchmark::DoNotOptimize(controller->compute(t_s, states[i], s.target, diagnostics));
    i = (i + 1) % states.size();
  }
  const qc::SddreCounters c = static_cast<qc::SddreController&>(*controller).counters();
  state.counters["warm_starts_per_step"] =
      benchmark::Counter(static_cast<double>(c.translation.warm_starts + c.orientation.warm_starts) / 2.0 /
                         static_cast<double>(std::max(1L, c.steps)));
  state.counters["failures"] = static_cast<double>(c.translation.failures() + c.orientation.failures());
}

void cobra_10s(benchmark::State& state) {
  qe::Scenario s = qe::load_scenario(qe::builtin_scenario_directory() / "cobra.json");
  s.controller.sddre.translation_solver = s.controller.sddre.orientation_solver = "lyapunov-negative";
  s.integrator = "rk4";
  double wall = 0.0;
  long failures = 0;
  for (auto _ : state) {
    const qe::FlightOutcome f = qe::fly(s, "sddre");
    wall = f.wall_time_s;
    failures = f.solver_failures;
    benchmark::DoNotOptimize(f.metrics.position_error_mm);
  }
  state.counters["closed_loop_wall_s"] = wall;
  state.counters["solver_failures"] = static_cast<double>(failures);
  state.counters["riccati_solves"] = 2.0 * 10000.0;
}

const bool registered = [] {
  for (const auto& solver : qsddre::riccati::riccati_solver_registry().names()) {
    for (bool warm : {false, true}) {
      benchmark::RegisterBenchmark(("sddre_step/" + solver + (warm ? "/warm" : "/cold")).c_str(),
                                   [solver, warm](benchmark::State& st) { sddre_step(st, solver, warm); })
          ->Unit(benchmark::kMicrosecond);
    }
  }
  benchmark::RegisterBenchmark("cobra_10s_1khz/lyapunov-negative/rk4", cobra_10s)
      ->Unit(benchmark::kMillisecond)
      ->Iterations(3);
  return true;
}();

}  // namespace
