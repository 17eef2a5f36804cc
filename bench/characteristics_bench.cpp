// Benchmarks of the characteristics layer: the robust liner fit of the bundled
// pull test (both forms, cross-validation, covariance) and the series-spring
// Newton solve. Whole-process timings of `simchair fit-liner` and `simchair
// combine` are in docs/performance-characteristics.md.
#include <benchmark/benchmark.h>

#include "bench/bench_main.h"

#include <cmath>

#include "characteristics/liner_moment_equation.h"
#include "characteristics/liner_moment_fit.h"
#include "characteristics/pulltest_data.h"
#include "characteristics/series_spring.h"

namespace simchair {
namespace {

std::vector<LinerMomentSample> BundledSamples() {
  const std::string dir = std::string(SIMCHAIR_SOURCE_DIR) + "/data/reference/pulltest/";
  const PullTest test = ReadPullTest(dir + "liner-pulltest.csv");
  const PullTestGeometry g = ReadPullTestGeometry(dir + "pulltest-geometry.toml");
  std::vector<LinerMomentSample> samples;
  for (const PullTestPoint& p : test.points) {
    samples.push_back({p.phi_rad, p.rope_tension_N, LinerMomentFromPullTest(g, p), p.series, p.line});
  }
  return samples;
}

void BM_LinerFitBundledPullTest(benchmark::State& state) {
  const std::vector<LinerMomentSample> samples = BundledSamples();
  for (auto _ : state) {
    const LinerMomentFit fit = LinerMomentFit::Fit(samples, DefaultLinerModels(samples));
    benchmark::DoNotOptimize(fit.residual_rms_Nm());
  }
}
BENCHMARK(BM_LinerFitBundledPullTest)->Unit(benchmark::kMillisecond);

CushionCharacteristic StiffeningCushion() {
  const int rows = 61;
  Eigen::VectorXd d(rows), F(rows), a(rows);
  for (int i = 0; i < rows; ++i) {
    d(i) = 0.02 * i / (rows - 1);
    F(i) = 2.0e5 * d(i) + 4.0e9 * std::pow(d(i), 3);
    a(i) = (90.0 - 25.0 * d(i) / 0.02) * M_PI / 180.0;
  }
  return CushionCharacteristic(d, F, a, "bench cushion");
}

void BM_SeriesSpringCurve41Depths(benchmark::State& state) {
  Eigen::Matrix2d K;
  K << 2.0e6, -6.0e5, -6.0e5, 1.5e6;
  const SeriesSpring spring(K, StiffeningCushion());
  const double D_max = spring.max_arm_depth_m();
  for (auto _ : state) {
    Eigen::Vector2d u = Eigen::Vector2d::Zero();
    for (int i = 0; i <= 40; ++i) {
      const SeriesSpring::Solution s = spring.Solve(D_max * i / 40.0, u);
      u = s.u_ring_m;
      benchmark::DoNotOptimize(s.F_arm_N);
    }
  }
}
BENCHMARK(BM_SeriesSpringCurve41Depths)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace simchair

int main(int argc, char** argv) { return simchair::RunBenchmarks(argc, argv); }
