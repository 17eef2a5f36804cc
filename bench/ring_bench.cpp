// Benchmarks of the guide ring's k1 (fe/guide_ring_stiffness.h) on the
// reference installation: the whole computation (mesh, assembly, CHOLMOD
// factorisation, 3 unit loads at each of the 31 load points) with the ring
// mesh refined 1x .. 64x, for the log-log scaling in docs/performance-ring.md.
//
//   ring_bench [benchmark flags]
//   ring_bench --write-calculix-inputs DIR   writes DIR/ring_u1.inp and
//       DIR/ring_b32r.inp: the same reference model for ccx, one *STEP per
//       unit load (r, z, t at every load point), for scripts/bench-ring.sh.
#include <benchmark/benchmark.h>

#include "bench/bench_main.h"

#include <cstring>
#include <filesystem>
#include <iostream>

#include "core/atomic_file.h"
#include "core/installation.h"
#include "peers/calculix_beam_model.h"
#include "fe/guide_ring_stiffness.h"

namespace simchair {
namespace {

GuideRingSteelParameters ReferenceSteel() {
  return LoadInstallation(SIMCHAIR_SOURCE_DIR "/data/reference/saloberkopf-like.toml").guide_ring.steel;
}

// Refinement m: every element of the default mesh split into m.
GuideRingSteelParameters Refined(int m) {
  GuideRingSteelParameters steel = ReferenceSteel();
  const int actual = MakeGuideRingBeamMesh(steel).ring_elements_per_segment;
  steel.elements_per_segment = actual * m;
  steel.elements_per_foot *= m;
  return steel;
}

void BM_GuideRingK1(benchmark::State& state) {
  const GuideRingSteelParameters steel = Refined(static_cast<int>(state.range(0)));
  int elements = 0;
  for (auto _ : state) {
    const GuideRingStiffness k = ComputeGuideRingStiffness(steel);
    elements = static_cast<int>(k.mesh.elements.size());
    benchmark::DoNotOptimize(k.points.back().k1_N_per_m(0, 0));
  }
  state.counters["elements"] = elements;
  state.counters["dofs"] = 6.0 * (elements);  // one node per element (closed ring + feet)
}
BENCHMARK(BM_GuideRingK1)->RangeMultiplier(2)->Range(1, 64)->Unit(benchmark::kMillisecond);

int WriteCalculixInputs(const std::filesystem::path& dir) {
  const GuideRingSteelParameters steel = ReferenceSteel();
  const GuideRingBeamMesh mesh = MakeGuideRingBeamMesh(steel);
  std::vector<CalculixUnitLoad> loads;
  for (size_t i = 0; i < mesh.load_nodes.size(); ++i) {
    const double theta = mesh.load_theta_rad[i];
    for (const Eigen::Vector3d& d : {RingRadialUnit(theta), Eigen::Vector3d(Eigen::Vector3d::UnitZ()),
                                     RingTangentialUnit(theta)}) {
      loads.push_back({static_cast<int>(i), d});
    }
  }
  WriteFileAtomically(dir / "ring_u1.inp", CalculixGuideRingInput(mesh, steel, CalculixBeamElement::kU1General, loads));
  WriteFileAtomically(dir / "ring_b32r.inp", CalculixGuideRingInput(mesh, steel, CalculixBeamElement::kB32RPipe, loads));
  std::cout << "wrote " << (dir / "ring_u1.inp").string() << " and ring_b32r.inp: " << mesh.elements.size()
            << " elements, " << loads.size() << " unit-load steps\n";
  return 0;
}

}  // namespace
}  // namespace simchair

int main(int argc, char** argv) {
  if (argc == 3 && std::strcmp(argv[1], "--write-calculix-inputs") == 0) {
    return simchair::WriteCalculixInputs(argv[2]);
  }
  return simchair::RunBenchmarks(argc, argv);
}
