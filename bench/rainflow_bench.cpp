// Rainflow counting (characteristics/rainflow_count.h) of a 10^6-sample
// history, issue 18's requirement: under 0.1 s. The history is an AR(1)
// random sequence (a reversal every ~2.5 samples: the counter's worst case
// for its stack) and, for comparison, a passage-like sampled sine with
// noise. Figures: docs/performance.md.
#include <benchmark/benchmark.h>

#include "bench/bench_main.h"

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "characteristics/rainflow_count.h"

namespace {

std::vector<double> RandomHistory(std::size_t n) {
  std::mt19937_64 random(18);
  std::normal_distribution<double> normal(0.0, 30.0);
  std::vector<double> history(n);
  double x = 0.0;
  for (double& h : history) h = (x = 0.5 * x + normal(random));
  return history;
}

std::vector<double> SineHistory(std::size_t n) {
  std::mt19937_64 random(18);
  std::normal_distribution<double> normal(0.0, 0.5);
  std::vector<double> history(n);
  for (std::size_t i = 0; i < n; ++i)
    history[i] = 100.0 * std::sin(2.0 * std::numbers::pi * static_cast<double>(i) / 500.0) + normal(random);
  return history;
}

void BM_Rainflow(benchmark::State& state, std::vector<double> (*make)(std::size_t)) {
  const std::vector<double> history = make(static_cast<std::size_t>(state.range(0)));
  std::size_t cycles = 0;
  for (auto _ : state) {
    const std::vector<simchair::RainflowCycle> counted = simchair::RainflowCount(history);
    cycles = counted.size();
    benchmark::DoNotOptimize(counted.data());
  }
  state.counters["cycles"] = static_cast<double>(cycles);
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

BENCHMARK_CAPTURE(BM_Rainflow, random, RandomHistory)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Rainflow, noisy_sine, SineHistory)->Arg(1000000)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) { return simchair::RunBenchmarks(argc, argv); }
