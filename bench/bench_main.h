// The benchmarks' main body: the allocator settings of the CLI and the tests
// (core/process_tuning.h), then Google Benchmark over the registered cases.
#pragma once

#include <benchmark/benchmark.h>

#include "core/process_tuning.h"

namespace simchair {

inline int RunBenchmarks(int argc, char** argv) {
  TuneAllocatorForLargeSolves();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

}  // namespace simchair
