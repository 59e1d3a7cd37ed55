// One interval multiply-add inside one RoundingScope versus plain double, in the same run.
// The reported ratio is the cost of soundness per arithmetic step.
#include <benchmark/benchmark.h>

#include <cstdio>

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

// Runs both benchmarks and prints the ratio interval / double from this same run, so the
// figure does not depend on the machine.
int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  class RatioReporter : public benchmark::ConsoleReporter {
   public:
    void ReportRuns(const std::vector<Run>& runs) override {
      for (const Run& r : runs) (r.benchmark_name().find("Interval") != std::string::npos ? interval_ : double_) = r.GetAdjustedCPUTime();
      ConsoleReporter::ReportRuns(runs);
    }
    double ratio() const { return interval_ / double_; }

   private:
    double interval_ = 0, double_ = 1;
  } reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  std::printf("interval multiply-add / double multiply-add (same run): %.2f\n", reporter.ratio());
  return 0;
}
