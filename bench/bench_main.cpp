// The main() of every benchmark binary: Google Benchmark's, with a console
// reporter that prints the user counters in plain scientific notation
// (error_estimate=1.466e-16) instead of SI prefixes (146.644a). The JSON
// written by --benchmark_out keeps the counters as numbers.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <string>
#include <vector>

namespace {

class ScientificCountersReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    std::vector<Run> shown = runs;
    for (auto& run : shown) {
      std::string counters;
      for (const auto& [name, counter] : run.counters) {
        char value[32];
        std::snprintf(value, sizeof value, "%.4g", counter.value);
        counters += (counters.empty() ? "" : " ") + name + "=" + value;
      }
      if (!counters.empty()) run.report_label = counters + (run.report_label.empty() ? "" : " " + run.report_label);
      run.counters.clear();
    }
    ConsoleReporter::ReportRuns(shown);
  }
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  ScientificCountersReporter console;
  benchmark::RunSpecifiedBenchmarks(&console);
  benchmark::Shutdown();
  return 0;
}
