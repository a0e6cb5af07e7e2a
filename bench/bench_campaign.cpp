// Monte Carlo campaign throughput: runs per second of the standard
// campaign (experiments/campaigns/standard.json: 10 s regulation at 1 kHz,
// rk4) flown through the campaign executor (journal included), for the
// issue's target configuration (sddre with lyapunov-negative on both
// subsystems) on 1 and 2 threads, and for the campaign's whole controller
// list on 2 threads. Target: 10 000 runs in < 10 min, i.e. >= 16.7 runs/s.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <ctime>
#include <filesystem>

#include "experiments/monte_carlo/campaign.hpp"
#include "experiments/monte_carlo/campaign_executor.hpp"
#include "experiments/monte_carlo/campaign_journal.hpp"

namespace qe = qsddre::experiments;

namespace {

void campaign_runs(benchmark::State& state, bool target_only, unsigned threads) {
  qe::Campaign c = qe::load_campaign(qe::builtin_campaign_directory() / "standard.json", {1000, false, 0.0, {}, {}});
  if (target_only) c.controllers = {{"sddre/lyapunov-negative", "sddre", "lyapunov-negative"}};
  // 64 cases: with 8 the last runs left one of two threads idle (runs differ
  // in cost), which understated the 2-thread rate by ~20%.
  const long cases = target_only ? 64 : 2;
  const std::filesystem::path journal_path =
      std::filesystem::temp_directory_path() / ("qsddre_bench_campaign_" + std::to_string(::getpid()) + ".csv");
  std::vector<qe::WorkItem> items;
  for (long i = 0; i < cases; ++i)
    for (std::size_t k = 0; k < c.controllers.size(); ++k) items.push_back({i, k});
  long runs = 0, successes = 0, failures = 0;
  const std::clock_t cpu_start = std::clock();  // process CPU time, all threads (Linux)
  for (auto _ : state) {
    qe::CampaignJournal journal(journal_path, false);
    const auto records = qe::execute_campaign(c, items, threads, journal, {});
    runs += static_cast<long>(records.size());
    for (const auto& r : records) successes += r.success, failures += r.solver_failures;
  }
  std::filesystem::remove(journal_path);
  state.counters["runs_per_s"] = benchmark::Counter(static_cast<double>(runs), benchmark::Counter::kIsRate);
  // CPU seconds of all threads per run: on a shared, loaded machine the
  // wall-clock rate understates what the cores give when free; 2 / cpu_s_per_run
  // is the rate two free cores would reach if the runs scale (they share nothing).
  const double cpu_s = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  state.counters["cpu_s_per_run"] = cpu_s / static_cast<double>(std::max(1L, runs));
  state.counters["runs_per_s_2_free_cores"] = 2.0 * static_cast<double>(runs) / cpu_s;
  state.counters["success_rate"] = static_cast<double>(successes) / static_cast<double>(std::max(1L, runs));
  state.counters["solver_failures"] = static_cast<double>(failures);
}

const bool registered = [] {
  for (unsigned threads : {1u, 2u})
    benchmark::RegisterBenchmark(
        ("standard_campaign/sddre-lyapunov-negative-rk4/threads:" + std::to_string(threads)).c_str(),
        [threads](benchmark::State& st) { campaign_runs(st, true, threads); })
        ->Unit(benchmark::kSecond)
        ->UseRealTime()
        ->Iterations(1);
  benchmark::RegisterBenchmark("standard_campaign/all-controllers/threads:2",
                               [](benchmark::State& st) { campaign_runs(st, false, 2); })
      ->Unit(benchmark::kSecond)
      ->UseRealTime()
      ->Iterations(1);
  return true;
}();

}  // namespace
