// Performance of the dynamics stage (docs/performance-dynamics.md):
//   BM_PassageLC6/1        one passage, LC6 at 2.6 m/s, both rings, 1 ms output
//   BM_PassageLC6/10       the same with 10 ms output (the samples' share)
//                          (CPU time; counters: accepted steps, RHS evaluations)
//   BM_FormatTimeseries/D  timeseries.csv text of that passage at D digits (0: round trip)
//   BM_AllLoadCasesSpeeds  6 load cases x 5 speeds on 2 threads, pure simulation
//   BM_AllLoadCasesSpeedsWritten  the same through RunSimulateStage (CSV, JSON, plots)
//   BM_AllLoadCasesSpeedsWrittenNoPlot  ... without the gnuplot SVGs
// Tables: the ones the pipeline produces for the reference installation
// (tests/dynamics/reference_tables, SOURCE.md there).
#include <benchmark/benchmark.h>

#include "bench/bench_main.h"

#include <atomic>
#include <filesystem>
#include <thread>

#include "stages/simulate_stage.h"
#include "stages/table_contract.h"

namespace {

using namespace simchair;

const Installation& Reference() {
  static const Installation installation =
      LoadInstallation(std::filesystem::path(SIMCHAIR_SOURCE_DIR) / "data/reference/saloberkopf-like.toml");
  return installation;
}

// The reference run's tables, checked in under tests/dynamics/reference_tables
// (the files the table contracts name).
SimulateOptions WithReferenceTables(SimulateOptions options) {
  const std::filesystem::path dir = std::filesystem::path(SIMCHAIR_SOURCE_DIR) / "tests/dynamics/reference_tables";
  options.liner_table = dir / LinerMomentContract().file;
  options.hold_down_table = dir / HoldDownRingContract().file;
  options.guide_ring_table = dir / GuideRingEffectiveOffsetsContract().file;
  return options;
}

PassageTables ReferenceTables() { return ReadPassageTables(WithReferenceTables(SimulateOptions{})); }

void BM_PassageLC6(benchmark::State& state) {
  const PassageTables tables = ReferenceTables();
  SimulateOptions options;
  options.load_case_id = 6;
  options.speed_m_per_s = 2.6;
  options.output_interval_s = 1e-3 * static_cast<double>(state.range(0));  // Arg: output interval in ms
  long steps = 0, rhs = 0, samples = 0;
  for (auto _ : state) {
    const PassageSimulation s = SimulatePassage(Reference(), options, tables);
    steps = s.summary.statistics.accepted_steps;
    rhs = s.summary.statistics.rhs_evaluations;
    samples = s.summary.statistics.sample_evaluations;
    benchmark::DoNotOptimize(s.summary.peaks.data());
  }
  state.counters["steps"] = static_cast<double>(steps);
  state.counters["rhs_evaluations"] = static_cast<double>(rhs);
  state.counters["sample_evaluations"] = static_cast<double>(samples);
}
BENCHMARK(BM_PassageLC6)->Arg(1)->Arg(10)->Unit(benchmark::kMillisecond);

// timeseries.csv of one LC6 passage: the table, and its text at round-trip
// and at kTimeseriesSignificantDigits.
void BM_FormatTimeseries(benchmark::State& state) {
  const PassageTables tables = ReferenceTables();
  SimulateOptions options;
  options.load_case_id = 6;
  options.speed_m_per_s = 2.6;
  options.output_interval_s = 1e-3;
  const PassageSimulation s = SimulatePassage(Reference(), options, tables);
  const int digits = static_cast<int>(state.range(0));
  size_t bytes = 0;
  for (auto _ : state) {
    const std::string text = FormatSpringTable(TimeseriesTable(s.result, NewTableMetadata("bench", "0")), digits);
    bytes = text.size();
    benchmark::DoNotOptimize(text.data());
  }
  state.counters["bytes"] = static_cast<double>(bytes);
}
BENCHMARK(BM_FormatTimeseries)->Arg(kRoundTripDigits)->Arg(kTimeseriesSignificantDigits)->Unit(benchmark::kMillisecond);

template <typename Run>
void OnTwoThreads(const Run& run) {
  std::vector<std::pair<int, double>> jobs;
  for (int lc = 1; lc <= 6; ++lc)
    for (double v : Reference().rope.speeds_m_per_s) jobs.push_back({lc, v});
  std::atomic<size_t> next{0};
  auto worker = [&] {
    for (size_t i = next++; i < jobs.size(); i = next++) run(jobs[i].first, jobs[i].second);
  };
  std::thread a(worker), b(worker);
  a.join();
  b.join();
}

void BM_AllLoadCasesSpeeds(benchmark::State& state) {
  const PassageTables tables = ReferenceTables();
  for (auto _ : state) {
    OnTwoThreads([&](int lc, double v) {
      SimulateOptions options;
      options.load_case_id = lc;
      options.speed_m_per_s = v;
      options.output_interval_s = 1e-3;
      benchmark::DoNotOptimize(SimulatePassage(Reference(), options, tables).summary.peaks.data());
    });
  }
}
BENCHMARK(BM_AllLoadCasesSpeeds)->Unit(benchmark::kMillisecond)->UseRealTime();

void WrittenRuns(benchmark::State& state, bool plots) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "simchair_dynamics_bench";
  fs::create_directories(dir);
  const Log log(Log::Level::kQuiet);
  for (auto _ : state) {
    OnTwoThreads([&](int lc, double v) {
      SimulateOptions options = WithReferenceTables(SimulateOptions{});
      options.load_case_id = lc;
      options.speed_m_per_s = v;
      options.write_plots = plots;
      RunSimulateStage(Reference(), options, dir / ("lc" + std::to_string(lc) + "_" + std::to_string(v)), log);
    });
  }
  fs::remove_all(dir);
}
void BM_AllLoadCasesSpeedsWritten(benchmark::State& state) { WrittenRuns(state, true); }
void BM_AllLoadCasesSpeedsWrittenNoPlot(benchmark::State& state) { WrittenRuns(state, false); }
BENCHMARK(BM_AllLoadCasesSpeedsWritten)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);
BENCHMARK(BM_AllLoadCasesSpeedsWrittenNoPlot)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);

}  // namespace

int main(int argc, char** argv) { return simchair::RunBenchmarks(argc, argv); }
