// Plant right-hand side, one control interval with each integrator (memory
// reused), and a whole 10 s closed-loop hover run at 1 kHz. Set-up outside
// the timed region; counters report integrator work beside the timings.
#include <benchmark/benchmark.h>

#include "experiments/core/closed_loop_runner.hpp"
#include "models/control/hover_controller.hpp"
#include "models/quadrotor/euler_plant.hpp"
#include "models/quadrotor/quaternion_plant.hpp"

namespace {

using namespace qsddre;
namespace qs = quadrotor::quaternion_state;

Eigen::VectorXd tumbling_state(const quadrotor::QuadrotorPlant& plant) {
  Eigen::VectorXd x = plant.rest_state(Eigen::Vector3d(0.1, 0.2, 1.0), Eigen::Vector3d(0.1, -0.2, 0.3));
  x.tail<3>() << 1.0, -0.5, 0.3;  // body rates: the gyroscopic term works
  return x;
}

void BM_QuaternionPlantRhs(benchmark::State& state) {
  quadrotor::QuaternionPlant plant;
  plant.hold_input({plant.parameters().hover_thrust_n(), Eigen::Vector3d(1e-3, 0, 0)});
  const Eigen::VectorXd x = tumbling_state(plant);
  Eigen::VectorXd dxdt(plant.dimension());
  for (auto _ : state) {
    plant.rhs(0.0, x, dxdt);
    benchmark::DoNotOptimize(dxdt.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_QuaternionPlantRhs);

void BM_EulerPlantRhs(benchmark::State& state) {
  quadrotor::EulerPlant plant;
  plant.hold_input({plant.parameters().hover_thrust_n(), Eigen::Vector3d(1e-3, 0, 0)});
  const Eigen::VectorXd x = tumbling_state(plant);
  Eigen::VectorXd dxdt(plant.dimension());
  for (auto _ : state) {
    plant.rhs(0.0, x, dxdt);
    benchmark::DoNotOptimize(dxdt.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_EulerPlantRhs);

/// One 1 ms zero-order-hold interval of the quaternion plant.
void BM_ControlInterval(benchmark::State& state, const char* integrator_name) {
  quadrotor::QuaternionPlant plant;
  plant.hold_input({plant.parameters().hover_thrust_n(), Eigen::Vector3d(1e-3, 0, 0)});
  auto integrator = ode::integrator_registry().create(integrator_name);  // default options
  const Eigen::VectorXd x0 = tumbling_state(plant);
  Eigen::VectorXd x = x0;
  (void)integrator->integrate(plant, 0.0, 1e-3, x);  // first call sizes the workspace
  long rhs = 0, steps = 0, calls = 0;
  for (auto _ : state) {
    x = x0;
    const ode::IntegrationResult r = integrator->integrate(plant, 0.0, 1e-3, x);
    benchmark::DoNotOptimize(x.data());
    rhs += r.stats.rhs_evaluations;
    steps += r.stats.steps;
    ++calls;
  }
  state.counters["rhs_per_interval"] = static_cast<double>(rhs) / static_cast<double>(calls);
  state.counters["steps_per_interval"] = static_cast<double>(steps) / static_cast<double>(calls);
}
BENCHMARK_CAPTURE(BM_ControlInterval, rk4, "rk4");
BENCHMARK_CAPTURE(BM_ControlInterval, cvode, "cvode");

/// 10 s hover at 1 kHz control, log at 100 Hz: 10000 intervals.
/// max_step_scale multiplies rk4's default max_step_s = 1 ms: 1 + 1e-9 keeps
/// it at one step per interval when (k+1)/f - k/f rounds a few ulps above 1/f.
void BM_ClosedLoopHover10s(benchmark::State& state, const char* integrator_name, double max_step_scale) {
  quadrotor::QuaternionPlant plant;
  control::HoverController hover(plant.parameters(), control::PlantKind::Quaternion);
  experiments::ClosedLoopOptions options;
  options.integrator = integrator_name;
  options.integrator_options.max_step_s *= max_step_scale;
  experiments::ClosedLoopRunner runner(plant, hover, options);
  const Eigen::VectorXd x0 = plant.rest_state(Eigen::Vector3d(0, 0, 1), Eigen::Vector3d::Zero());
  long rhs = 0;
  for (auto _ : state) {
    const experiments::RunResult result = runner.run(x0, {});
    benchmark::DoNotOptimize(result.final_state.data());
    rhs = result.counters.integrator_totals.rhs_evaluations;
  }
  state.counters["rhs_per_run"] = static_cast<double>(rhs);
}
BENCHMARK_CAPTURE(BM_ClosedLoopHover10s, rk4, "rk4", 1.0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ClosedLoopHover10s, rk4_one_step_per_interval, "rk4", 1.0 + 1e-9)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ClosedLoopHover10s, cvode, "cvode", 1.0)->Unit(benchmark::kMillisecond);

}  // namespace
