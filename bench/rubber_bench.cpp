// Time of the hold-down insert curve (stages/rubber_stage.h) against mesh size:
// the frictionless reference insert to 20 % depth in 4 increments with the
// contact element size thickness / N. Run by hand (scripts/bench-rubber.sh);
// results in docs/performance-rubber.md.
//
//   rubber_bench [benchmark flags]
//   rubber_bench --write-calculix-inputs DIR [INSTALLATION]   writes the same
//       models for ccx (peers/calculix_rubber_model.h), for scripts/bench-rubber.sh:
//       DIR/hold_down_insert.inp and DIR/guide_ring_cushion_offset_<i>.inp:
//         the installation's curves (default the reference), its meshes,
//         increments and friction (what `simchair rubber` computes);
//       DIR/hold_down_insert_frictionless.inp, DIR/guide_ring_cushion_offset_<i>_frictionless.inp;
//       DIR/insert_N<N>.inp: the benchmark below (N = 6, 12, 24), and
//       DIR/insert_sizes.txt: "N elements" per line.
#include <benchmark/benchmark.h>

#include "bench/bench_main.h"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>

#include "core/atomic_file.h"
#include "core/installation.h"
#include "peers/calculix_rubber_model.h"
#include "stages/rubber_stage.h"

namespace simchair {
namespace {

constexpr int kBenchIncrements = 4;

// The reference insert (as in data/reference/saloberkopf-like.toml) meshed
// with contact element size thickness / n, to 20 % depth.
IndentationSetup BenchInsertSetup(int n_per_thickness) {
  HoldDownRingParameters hd;
  hd.head_radius_m = 0.03;
  hd.insert_thickness_m = 0.025;
  hd.insert_width_m = 0.06;
  hd.contact_length_m = 0.08;
  hd.rubber = RubberMaterial{"hold_down_rubber", RubberMaterial::Model::kMooneyRivlin, 0.55e6, 0.14e6, 1.0e9};
  const double n = static_cast<double>(n_per_thickness);
  hd.model.element_size_m = 0.025 / std::max(3.0, n / 3.0);
  hd.model.contact_element_size_m = 0.025 / n;
  hd.model.max_depth_fraction = 0.2;
  hd.model.depth_increments = kBenchIncrements;
  return HoldDownInsertSetup(hd);
}

void BM_HoldDownInsertCurve(benchmark::State& state) {
  const IndentationSetup setup = BenchInsertSetup(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const IndentationCurve c = RunIndentation(setup, kBenchIncrements, Log(Log::Level::kQuiet));
    benchmark::DoNotOptimize(c.force_N.back());
  }
  state.counters["elements"] = static_cast<double>(setup.problem.mesh.triangles.size());
}
BENCHMARK(BM_HoldDownInsertCurve)->Arg(6)->Arg(12)->Arg(24)->Unit(benchmark::kMillisecond)->Iterations(1);

int WriteCalculixInputs(const std::filesystem::path& dir, const std::filesystem::path& installation) {
  std::filesystem::create_directories(dir);
  const Installation inst = LoadInstallation(installation);
  auto write = [&](const IndentationSetup& s, int increments, bool friction, const std::string& name) {
    CalculixRubberOptions o;
    o.increments = increments;
    o.friction = friction;
    WriteFileAtomically(dir / (name + ".inp"), CalculixIndentationInput(s, o));
    std::cout << name << ".inp: " << s.problem.mesh.triangles.size() << " CPE6, " << increments << " increments"
              << (friction ? ", friction " + std::to_string(s.problem.indenter->contact.friction) : "") << "\n";
  };
  const IndentationSetup insert = HoldDownInsertSetup(inst.hold_down_ring);
  write(insert, inst.hold_down_ring.model.depth_increments, true, "hold_down_insert");
  write(insert, inst.hold_down_ring.model.depth_increments, false, "hold_down_insert_frictionless");
  std::vector<double> offsets = inst.guide_ring.approach_offsets_m;
  std::sort(offsets.begin(), offsets.end());  // the stage's order
  for (size_t i = 0; i < offsets.size(); ++i) {
    const IndentationSetup c = GuideRingCushionSetup(inst.guide_ring, offsets[i]);
    const std::string name = "guide_ring_cushion_offset_" + std::to_string(i);
    write(c, inst.guide_ring.model.depth_increments, true, name);
    write(c, inst.guide_ring.model.depth_increments, false, name + "_frictionless");
  }
  std::string sizes;
  for (int n : {6, 12, 24}) {
    const IndentationSetup s = BenchInsertSetup(n);
    write(s, kBenchIncrements, false, "insert_N" + std::to_string(n));
    sizes += std::to_string(n) + " " + std::to_string(s.problem.mesh.triangles.size()) + "\n";
  }
  WriteFileAtomically(dir / "insert_sizes.txt", sizes);
  return 0;
}

}  // namespace
}  // namespace simchair

int main(int argc, char** argv) {
  if ((argc == 3 || argc == 4) && std::strcmp(argv[1], "--write-calculix-inputs") == 0) {
    return simchair::WriteCalculixInputs(
        argv[2], argc == 4 ? argv[3] : SIMCHAIR_SOURCE_DIR "/data/reference/saloberkopf-like.toml");
  }
  return simchair::RunBenchmarks(argc, argv);
}
