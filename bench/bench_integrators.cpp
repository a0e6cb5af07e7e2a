// Integrators (one control interval) and the integrating / Davison–Maki
// Riccati solvers vs horizon on the quadrotor's 6 x 3 subsystems (fixed
// size). Accuracy counters beside the timings: error estimate, steps / RHS
// evaluations / sub-intervals. Commands and medians: bench/README.md.
#include <benchmark/benchmark.h>

#include <cmath>

#include "solvers/ode/integrator.hpp"
#include "solvers/riccati/finite_horizon/finite_horizon_riccati_solver.hpp"
#include "solvers/riccati/solver_registry.hpp"
#include "tests/support/quadrotor_problems.hpp"

namespace {

namespace ode = qsddre::ode;
namespace rc = qsddre::riccati;

/// A smooth 13-state system (the plant's state size): weakly coupled damped
/// oscillators with a sin nonlinearity, rates ~1-10 /s.
class SmoothThirteen final : public ode::OdeSystem {
 public:
  [[nodiscard]] int dimension() const override { return 13; }
  void rhs(double t, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> dxdt) const override {
    for (int i = 0; i < 13; ++i) {
      const int j = (i + 1) % 13;
      dxdt(i) = -0.3 * x(i) + (1.0 + 0.5 * i) * x(j) * (i % 2 == 0 ? 1.0 : -1.0) + 0.1 * std::sin(x(j) + t);
    }
  }
};

void one_interval(benchmark::State& state, const char* integrator_name) {
  ode::IntegratorOptions options;
  options.max_step_s = 1e-3;  // rk4: one step per 1 ms control interval; cvode: hmax
  options.relative_tolerance = 1e-8;
  options.absolute_tolerance = 1e-10;
  auto integrator = ode::integrator_registry().create(integrator_name, options);
  const SmoothThirteen system;
  Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(13, -0.5, 0.7);
  double t = 0.0;
  long rhs_evaluations = 0;
  for (auto _ : state) {
    const auto result = integrator->integrate(system, t, t + 1e-3, x);
    if (!result.ok()) state.SkipWithError(result.message.c_str());
    rhs_evaluations += result.stats.rhs_evaluations;
    t = t < 10.0 ? t + 1e-3 : 0.0;  // keep t small: intervals stay 1 ms to ~1e-13
    benchmark::DoNotOptimize(x.data());
  }
  state.counters["rhs_evals"] =
      benchmark::Counter(static_cast<double>(rhs_evaluations), benchmark::Counter::kAvgIterations);
}
void BM_Rk4OneControlInterval(benchmark::State& state) {
  one_interval(state, "rk4");
}
void BM_CvodeOneControlInterval(benchmark::State& state) {
  one_interval(state, "cvode");
}
BENCHMARK(BM_Rk4OneControlInterval);
BENCHMARK(BM_CvodeOneControlInterval);

/// range(0): horizon in ms; range(1): 0 translation, 1 orientation.
void solve_vs_horizon(benchmark::State& state, const char* solver_name) {
  const double horizon_s = static_cast<double>(state.range(0)) * 1e-3;
  const auto problem = state.range(1) == 0 ? qsddre::testing::translation_problem()
                                           : qsddre::testing::orientation_along_trajectory(0.37);
  auto solver = rc::riccati_solver_registry().create<rc::SubsystemRiccatiSolver>(solver_name);
  rc::RiccatiResult<6> result;
  for (auto _ : state) {
    result = solver->solve(problem, horizon_s);
    benchmark::DoNotOptimize(result.K.data());
  }
  if (!result.ok()) state.SkipWithError(result.message.c_str());
  state.counters["error_estimate"] = result.diagnostics.error_estimate;
  state.counters["iterations"] = result.diagnostics.iterations;
  state.counters["rhs_evals"] = static_cast<double>(result.diagnostics.rhs_evaluations);
  state.SetLabel(state.range(1) == 0 ? "translation" : "orientation");
}
void BM_BackwardRk4(benchmark::State& state) {
  solve_vs_horizon(state, "backward-rk4");
}
void BM_BackwardCvode(benchmark::State& state) {
  solve_vs_horizon(state, "backward-cvode");
}
void BM_StateTransitionStepped(benchmark::State& state) {
  solve_vs_horizon(state, "state-transition-stepped");
}

void horizons(benchmark::internal::Benchmark* b) {
  for (int subsystem : {0, 1})
    for (long horizon_ms : {100L, 1000L, 10000L, 100000L}) b->Args({horizon_ms, subsystem});
  b->Unit(benchmark::kMicrosecond);
}
BENCHMARK(BM_BackwardRk4)->Apply(horizons);
BENCHMARK(BM_BackwardCvode)->Apply(horizons);
BENCHMARK(BM_StateTransitionStepped)->Apply(horizons);

}  // namespace
