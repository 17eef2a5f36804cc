// The `simchair ring` stage: the guide ring's steel stiffness k1 over half a
// ring segment (paper Figs. 11-12) from `[guide_ring.steel]`, written as
//
//   guide_ring_k1.csv  theta_deg (0 = a foot .. 180/feet = mid-segment),
//                      k_rr, k_rz, k_zr, k_zz (2x2, N/m; r radial outward, z
//                      up), then the 3x3 with t tangential (increasing
//                      theta): k3_rr k3_rz k3_rt k3_zr k3_zz k3_zt k3_tr k3_tz k3_tt
//   ring_theta0.vtu    deformed ring under a 1 N outward radial load at a foot
//   ring_mid.vtu       the same at mid-segment
//   guide_ring_k1.svg  the matrix elements over theta (Fig. 12), if options.plot
//                      (the command draws it only with --plot: gnuplot's start
//                      doubles the run, docs/performance-ring.md)
#pragma once

#include <filesystem>
#include <string>

#include "core/gnuplot.h"
#include "core/installation.h"
#include "core/log.h"
#include "core/spring_table.h"
#include "fe/guide_ring_stiffness.h"
#include "stages/stage_descriptor.h"
#include "stages/stage_inputs.h"

namespace simchair {

// Reads [guide_ring.steel]; writes guide_ring_k1.csv.
const StageDescriptor& RingStage();
std::string RingStageInputHash(const RingStageInputs& inputs);
std::string RingStageInputHash(const Installation& installation);  // of RingStageInputs::From(installation)

// The k1 table (columns above) with its metadata.
SpringTable GuideRingK1Table(const GuideRingStiffness& stiffness, const std::string& input_hash);

struct RingStageOptions {
  bool plot = true;                   // guide_ring_k1.svg
  GnuplotSession* plotter = nullptr;  // draws it; nullptr: a gnuplot of the stage's own, started first
};

// Computes k1 and writes the files into out_dir (created if needed).
// Throws InputError for bad `[guide_ring.steel]` values, SolverError (and
// writes nothing) if the model cannot be solved.
void RunRingStage(const Installation& installation, const std::filesystem::path& out_dir, const Log& log);
void RunRingStage(const Installation& installation, const std::filesystem::path& out_dir, const Log& log,
                  const RingStageOptions& options);
// The stage itself: it sees only its inputs value.
void RunRingStage(const RingStageInputs& inputs, const std::filesystem::path& out_dir, const Log& log,
                  const RingStageOptions& options);

}  // namespace simchair
