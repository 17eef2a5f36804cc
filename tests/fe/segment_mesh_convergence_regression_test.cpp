// Mesh convergence of the 3-D insert segment's curve (issue 30, "Mesh
// convergence of the 3-D curve (h, h/2)"; docs/rubber-model.md): the
// reference insert (data/reference/saloberkopf-like.toml, friction 0.5), the
// head a sphere, on the CalculiX peer's segment (1.2 deg;
// tests/peers/rubber_segment_calculix_peer.h) and its coarse section
// (element size t/2, contact size t/4, t = 25 mm) against the halved mesh
// (t/4, t/8, in the section and along the sweep), pressed to 20 % of the
// thickness in 4 fixed increments. Prints both curves for the doc and
// asserts the coarse curve within the difference measured plus a margin.
//
// Measured (2026-12-25): 435 wedges (3.2 s) against 3177 (59.9 s; 321 s
// before session 15's METIS ordering and OpenBLAS), at 5 / 10 / 15 / 20 %
// depth h 70.07 / 229.80 / 479.03 / 816.57 N, h/2 72.88 / 237.66 / 489.26 /
// 832.81 N: h - h/2 = -3.9 / -3.3 / -2.1 / -2.0 % (the coarse mesh softer,
// converging with depth as the contact zone spans more faces). Asserted:
// 4.5 % at every depth (the measured 3.9 % and a margin), the fine mesh stiffer.
//
// Slow (about a minute on one core; an opt-in run before session 15, when h/2
// alone took 321 s). h/4 (t/8, t/16, ~25 000 wedges) was tried in session 15:
// its first increment did not converge (cut back 12 times, after 10 min;
// docs/rubber-model.md).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "core/installation.h"
#include "core/log.h"
#include "stages/rubber_stage.h"

namespace simchair {
namespace {

constexpr int kIncrements = 4;

IndentationCurve SegmentCurve(double refine, int* wedges) {
  Installation inst = LoadInstallation(SIMCHAIR_SOURCE_DIR "/data/reference/saloberkopf-like.toml");
  HoldDownRingParameters& hd = inst.hold_down_ring;
  const double t = hd.insert_thickness_m;
  hd.model.element_size_m = t / (2.0 * refine);
  hd.model.contact_element_size_m = t / (4.0 * refine);
  hd.model.max_depth_fraction = 0.2;
  hd.model.depth_increments = kIncrements;
  hd.model.dimension = RubberModelControls::kSolidDimension;
  hd.model.segment_deg = 1.2;
  hd.model.sweep = RubberModelControls::kStraightSweep;   // the peer's model
  hd.head_length_m = 0.0;
  IndentationSetup setup = HoldDownInsertSetup(hd);
  setup.stepping.adaptive = false;
  const Log quiet(Log::Level::kQuiet);
  const auto start = std::chrono::steady_clock::now();
  const auto model = MakeIndentationModel(setup, kSolidIndentationDimension, quiet);
  IndentationCurve curve = SolveIndentation(setup, *model, kIncrements, quiet);
  *wedges = model->elements();
  std::printf("    refine %g: %d wedges, %.1f s\n", refine, *wedges,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  std::fflush(stdout);
  return curve;
}

TEST(SegmentMeshConvergence, CoarsePeerMeshAgainstItsHalving) {
  int coarse_wedges = 0, fine_wedges = 0;
  const IndentationCurve h = SegmentCurve(1.0, &coarse_wedges);
  const IndentationCurve h2 = SegmentCurve(2.0, &fine_wedges);
  ASSERT_EQ(h.force_N.size(), static_cast<size_t>(kIncrements + 1));
  ASSERT_EQ(h2.force_N.size(), h.force_N.size());
  EXPECT_GT(fine_wedges, 6 * coarse_wedges);
  for (int i = 1; i <= kIncrements; ++i) {
    // Force along the insert's normal (the approach is -y).
    const double a = h.force_N[static_cast<size_t>(i)].y(), b = h2.force_N[static_cast<size_t>(i)].y();
    std::printf("    depth %.2f mm: h %.2f N, h/2 %.2f N, h - h/2 %+.2f %%\n", h.depth_m[static_cast<size_t>(i)] * 1e3, a,
                b, 100.0 * (a / b - 1.0));
    EXPECT_GT(b, a) << "depth point " << i;
    EXPECT_LT(std::abs(a / b - 1.0), 0.045) << "depth point " << i;
  }
}

}  // namespace
}  // namespace simchair
