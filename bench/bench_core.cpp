// Baseline costs of the shared experiment plumbing (table formatting).
#include <benchmark/benchmark.h>

#include "experiments/core/table.hpp"

static void BM_TableNumberFormat(benchmark::State& state) {
  double x = 46.3102;
  for (auto _ : state) {
    benchmark::DoNotOptimize(qsddre::experiments::Table::number(x, 6));
    x += 1e-9;
  }
}
BENCHMARK(BM_TableNumberFormat);
