// Part of the bench_riccati_core binary: the peers' full finite-horizon step,
// C + SLICOT (tests/common/slicot_step.hpp: SB02MD for K_ss, SB03MD for E of
// Eq. 22, MB05OD for exp(-Acl tau), BLAS/LAPACK for S and Eq. 21), on the
// inputs of bench_riccati_core.cpp's closed-form rows, so that
//   slicot-step-negative/<subsystem>/<mode>/tau:<s>  is read beside  lyapunov-negative/<same>
//   slicot-step-positive/<subsystem>/<mode>/tau:<s>  is read beside  lyapunov-positive/<same>
// in one run. translation/cold and orientation/cold: the hover problem at
// every call; orientation/warm: the same 4000 samples of the attitude
// trajectory at 1 kHz (SLICOT has no warm start: cold and warm differ only
// in the data). Counter: failures (per call; the label names the routine).
// slicot-sb02md/orientation/warm: SB02MD alone on those samples.
#include <benchmark/benchmark.h>

#include <string>
#include <utility>
#include <vector>

#include "tests/common/slicot_step.hpp"
#include "tests/support/quadrotor_problems.hpp"

namespace {

namespace rc = qsddre::riccati;
namespace qt = qsddre::testing;

std::vector<rc::DynamicProblem> step_inputs(const std::string& which) {
  if (which == "translation") return {qt::to_dynamic(qt::translation_problem())};
  if (which == "orientation") return {qt::to_dynamic(qt::orientation_hover())};
  std::vector<rc::DynamicProblem> samples;  // "trajectory", as solver_warm_trajectory's
  for (int k = 0; k < 4000; ++k) samples.push_back(qt::to_dynamic(qt::orientation_along_trajectory(1e-3 * k)));
  return samples;
}

void slicot_step(benchmark::State& state, bool anti_stabilizing, std::string which, double tau) {
  const std::vector<rc::DynamicProblem> samples = step_inputs(which);
  const auto& first = samples.front();
  qt::SlicotFiniteHorizonStep step(static_cast<int>(first.A.rows()), static_cast<int>(first.B.cols()),
                                   anti_stabilizing);
  double failures = 0;
  std::size_t k = 0;
  for (auto _ : state) {
    const auto& p = samples[k];
    if (step.solve(p.A, p.B, p.Q, p.R, p.F, tau) != 0) failures += 1;
    k = k + 1 < samples.size() ? k + 1 : 0;
    benchmark::DoNotOptimize(step.K().data());
  }
  state.counters["failures"] = failures / static_cast<double>(state.iterations());
  if (step.failed_routine() != nullptr) state.SetLabel(step.failed_routine());
}

// SB02MD alone on the warm row's data (S = B R^-1 B^T precomputed, as for
// bench_riccati_core.cpp's slicot-sb02md/<subsystem> rows, which solve the
// hover problems): the CARE share of the step on the trajectory.
void slicot_sb02md_trajectory(benchmark::State& state) {
  const std::vector<rc::DynamicProblem> samples = step_inputs("trajectory");
  std::vector<Eigen::MatrixXd> input_weights;
  for (const auto& p : samples) input_weights.push_back(qt::input_weight_s(p.B, p.R));
  qt::SlicotCareWorkspace care(static_cast<int>(samples.front().A.rows()));
  double rcond = 0.0, failures = 0;
  std::size_t k = 0;
  for (auto _ : state) {
    if (care.solve(samples[k].A, input_weights[k], samples[k].Q, true, rcond) != 0) failures += 1;
    k = k + 1 < samples.size() ? k + 1 : 0;
    benchmark::DoNotOptimize(care.q.data());
  }
  state.counters["failures"] = failures / static_cast<double>(state.iterations());
}

const bool registered = [] {
  benchmark::RegisterBenchmark("slicot-sb02md/orientation/warm", slicot_sb02md_trajectory);
  for (const bool anti_stabilizing : {true, false}) {
    const std::string name = anti_stabilizing ? "slicot-step-negative" : "slicot-step-positive";
    const std::pair<const char*, double> horizons[] = {{"0.1", 0.1}, {"1", 1.0}, {"10", 10.0}};
    for (const auto& [label, tau] : horizons) {
      const std::string horizon = std::string("/tau:") + label;
      benchmark::RegisterBenchmark((name + "/translation/cold" + horizon).c_str(), slicot_step, anti_stabilizing,
                                   "translation", tau);
      benchmark::RegisterBenchmark((name + "/orientation/cold" + horizon).c_str(), slicot_step, anti_stabilizing,
                                   "orientation", tau);
      benchmark::RegisterBenchmark((name + "/orientation/warm" + horizon).c_str(), slicot_step, anti_stabilizing,
                                   "trajectory", tau);
    }
  }
  return true;
}();

}  // namespace
