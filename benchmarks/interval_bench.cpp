// One interval multiply-add inside one RoundingScope versus plain double, in the same run.
// The reported ratio is the cost of soundness per arithmetic step.
#include <benchmark/benchmark.h>

#include "fbv/core/interval.hpp"

namespace {

constexpr int kSteps = 1024;

void BM_DoubleMulAdd(benchmark::State& state) {
  double acc = 0.0, a = 1.0000001, b = 1e-9;
  for (auto _ : state) {
    for (int i = 0; i < kSteps; ++i) {
      acc = acc * a + b;
      benchmark::DoNotOptimize(acc);
    }
  }
  state.SetItemsProcessed(state.iterations() * kSteps);
}
BENCHMARK(BM_DoubleMulAdd);

void BM_IntervalMulAdd(benchmark::State& state) {
  fbv::RoundingScope scope;
  fbv::Interval acc(0.0), a(1.0, 1.0000001), b(1e-9, 2e-9);
  for (auto _ : state) {
    for (int i = 0; i < kSteps; ++i) {
      acc = acc * a + b;
      benchmark::DoNotOptimize(acc);
    }
  }
  state.SetItemsProcessed(state.iterations() * kSteps);
}
BENCHMARK(BM_IntervalMulAdd);

}  // namespace

BENCHMARK_MAIN();
