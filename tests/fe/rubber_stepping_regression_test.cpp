// The rubber curves hold for the designs an engineer tries (issue 26): the
// robustness grid of the insert and the cushion (offset 0) about the
// reference installation, each point pressed to its requested depth (insert
// 65 %, cushion 60 % of its thickness), or stopping where the rubber is
// stretched as far as rubber goes (StopIsPhysical), with automatic load stepping
// (fe/indentation.h IndentationStepping); the curves of 10, 20 and 40
// requested increments agree; the table as written, read linearly, is within
// 1 % of a run with 4x the rows at every depth from 2 % of the thickness up.
//
// CI runs a representative subset (the insert over the increments, its
// softest and stiffest rubber, friction 0.8, the thin insert, the small head;
// the cushion at the reference on a coarser mesh); SIMCHAIR_RUBBER_GRID=full
// runs every point (scripts/rubber-robustness-grid.sh; results in
// docs/rubber-model.md "Robustness grid").
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/installation.h"
#include "stages/rubber_stage.h"

namespace simchair {
namespace {

Installation Reference() {
  return LoadInstallation(std::string(SIMCHAIR_SOURCE_DIR) + "/data/reference/saloberkopf-like.toml");
}

bool FullGrid() {
  const char* v = std::getenv("SIMCHAIR_RUBBER_GRID");
  return v != nullptr && std::string(v) == "full";
}

// Force along the approach at depth x, linear between the rows.
double ReadLinearly(const IndentationCurve& c, const IndentationSetup& s, double x) {
  const auto it = std::lower_bound(c.depth_m.begin(), c.depth_m.end(), x);
  const size_t i = std::clamp<size_t>(static_cast<size_t>(it - c.depth_m.begin()), 1, c.depth_m.size() - 1);
  const double f0 = -c.force_N[i - 1].head<2>().dot(s.approach), f1 = -c.force_N[i].head<2>().dot(s.approach);
  return f0 + (f1 - f0) * (x - c.depth_m[i - 1]) / (c.depth_m[i] - c.depth_m[i - 1]);
}

// The largest |a(x) / b(x) - 1| over 200 depths from 2 % of the thickness to
// the deepest both reach, both read linearly.
double WorstDifference(const IndentationCurve& a, const IndentationCurve& b, const IndentationSetup& s,
                       double* at_m) {
  const double from = 0.02 * s.rubber_thickness_m, to = std::min(a.depth_m.back(), b.depth_m.back());
  double worst = 0.0;
  for (int k = 0; k < 200; ++k) {
    const double x = from + (to - from) * k / 199.0;
    const double e = std::abs(ReadLinearly(a, s, x) / ReadLinearly(b, s, x) - 1.0);
    if (e > worst) worst = e, *at_m = x;
  }
  return worst;
}

// A stop is physical when the most distorted element is stretched beyond
// 9:1 (in plane strain lambda_max / lambda_min = lambda^2: 200 % strain, the
// order of the elongation at break of rubbers, 300-600 %); the message says
// "is stretched R:1".
bool StopIsPhysical(const std::string& message) {
  const auto at = message.find("is stretched ");
  return at != std::string::npos && std::atof(message.c_str() + at + 13) >= 9.0;
}

IndentationCurve RunToDepth(const std::string& label, const IndentationSetup& s, int increments,
                            bool physical_stop_allowed = false) {
  const auto t0 = std::chrono::steady_clock::now();
  IndentationCurve c;
  try {
    c = RunIndentation(s, increments, Log(Log::Level::kQuiet));
  } catch (const SolverError& e) {
    std::printf("%-40s stopped: %s\n", label.c_str(), e.what());
    if (!physical_stop_allowed || !StopIsPhysical(e.what())) ADD_FAILURE() << label << ": " << e.what();
    return c;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("%-40s %4zu rows %5d Newton %3d cutbacks %6.1f s, %.2f mm (%.0f %% of t), force %.1f N\n",
              label.c_str(), c.depth_m.size(), c.newton_iterations, c.cutbacks, seconds, c.depth_m.back() * 1e3,
              100.0 * c.depth_m.back() / s.rubber_thickness_m, -c.force_N.back().head<2>().dot(s.approach));
  std::fflush(stdout);
  EXPECT_NEAR(c.depth_m.back(), s.max_depth_m, 1e-12) << label;
  return c;
}

// One design change of the grid, applied to a rubber part's parameters.
struct Variation {
  std::string name;
  std::function<void(RubberMaterial*, double* friction, double* thickness, double* radius)> apply;
  bool in_ci;
};

std::vector<Variation> Variations() {
  std::vector<Variation> v;
  for (double g : {0.5, 0.8, 1.2, 2.0}) {
    v.push_back({"shear x" + std::to_string(g).substr(0, 3) + ", bulk kept",
                 [g](RubberMaterial* m, double*, double*, double*) { m->c10_Pa *= g, m->c01_Pa *= g; },
                 g == 0.5 || g == 2.0});
    v.push_back({"shear x" + std::to_string(g).substr(0, 3) + ", bulk/shear kept",
                 [g](RubberMaterial* m, double*, double*, double*) {
                   m->c10_Pa *= g, m->c01_Pa *= g, m->bulk_modulus_Pa *= g;
                 },
                 false});
  }
  for (double mu : {0.0, 0.3, 0.5, 0.8})
    v.push_back({"friction " + std::to_string(mu).substr(0, 3),
                 [mu](RubberMaterial*, double* f, double*, double*) { *f = mu; }, mu == 0.8});
  for (double k : {0.6, 1.6})
    v.push_back({"thickness x" + std::to_string(k).substr(0, 3),
                 [k](RubberMaterial*, double*, double* t, double*) { *t *= k; }, k == 0.6});
  for (double k : {0.5, 2.0})
    v.push_back({"radius x" + std::to_string(k).substr(0, 3),
                 [k](RubberMaterial*, double*, double*, double* r) { *r *= k; }, k == 0.5});
  return v;
}

// The insert's meshes follow its thickness (the defaults t/4, t/10).
IndentationSetup InsertWith(const Variation& v) {
  HoldDownRingParameters hd = Reference().hold_down_ring;
  v.apply(&hd.rubber, &hd.friction, &hd.insert_thickness_m, &hd.head_radius_m);
  hd.model.element_size_m = hd.insert_thickness_m / 4.0;
  hd.model.contact_element_size_m = hd.insert_thickness_m / 10.0;
  return HoldDownInsertSetup(hd);
}

IndentationSetup CushionWith(const Variation& v, double mesh_divisor) {
  GuideRingParameters gr = Reference().guide_ring;
  v.apply(&gr.rubber, &gr.friction, &gr.cushion_thickness_m, &gr.arm_radius_m);
  gr.model.max_depth_fraction = 0.6;
  gr.model.element_size_m = gr.cushion_thickness_m / (4.0 / mesh_divisor);
  gr.model.contact_element_size_m = gr.cushion_thickness_m / (10.0 / mesh_divisor);
  return GuideRingCushionSetup(gr, 0.0);
}

TEST(RubberStepping, InsertCurvesOf10_20_40IncrementsAgreeWithinHalfAPercent) {
  const IndentationSetup s = InsertWith({"reference", [](RubberMaterial*, double*, double*, double*) {}, true});
  const IndentationCurve c10 = RunToDepth("insert, 10 increments", s, 10);
  const IndentationCurve c20 = RunToDepth("insert, 20 increments (issue 26)", s, 20);
  const IndentationCurve c40 = RunToDepth("insert, 40 increments", s, 40);
  if (HasFailure()) return;
  double at = 0.0;
  EXPECT_LT(WorstDifference(c10, c40, s, &at), 5e-3) << "at " << at;
  EXPECT_LT(WorstDifference(c20, c40, s, &at), 5e-3) << "at " << at;
}

TEST(RubberStepping, InsertTableReadsWithinOnePercentOfARunWithFourTimesTheRows) {
  const IndentationSetup s = InsertWith({"reference", [](RubberMaterial*, double*, double*, double*) {}, true});
  IndentationSetup fine = s;
  fine.stepping.interpolation_tolerance /= 16.0;  // h ~ sqrt(tolerance): 4x the rows
  fine.stepping.max_growth /= 4.0;
  const IndentationCurve table = RunToDepth("insert, as written", s, 10);
  const IndentationCurve reference = RunToDepth("insert, 4x the rows", fine, 40);
  if (HasFailure()) return;
  EXPECT_GE(reference.depth_m.size(), 3 * table.depth_m.size());
  double at = 0.0;
  const double worst = WorstDifference(table, reference, s, &at);
  std::printf("table (%zu rows) read linearly vs %zu rows: worst %.3f %% at %.2f mm\n", table.depth_m.size(),
              reference.depth_m.size(), 100.0 * worst, at * 1e3);
  EXPECT_LT(worst, 1e-2) << "at " << at;
}

TEST(RubberStepping, InsertGrid) {
  for (const Variation& v : Variations())
    if (v.in_ci || FullGrid()) RunToDepth("insert, " + v.name, InsertWith(v), 10, true);
}

TEST(RubberStepping, CushionGrid) {
  if (!FullGrid()) {  // CI: the reference cushion to 60 % on a mesh 1.5x coarser
    RunToDepth("cushion, reference (coarser mesh)",
               CushionWith({"reference", [](RubberMaterial*, double*, double*, double*) {}, true}, 1.5), 10);
    return;
  }
  for (const Variation& v : Variations()) RunToDepth("cushion, " + v.name, CushionWith(v, 1.0), 10, true);
  const Variation reference{"reference", [](RubberMaterial*, double*, double*, double*) {}, true};
  for (int n : {20, 40}) RunToDepth("cushion, " + std::to_string(n) + " increments", CushionWith(reference, 1.0), n);
}

}  // namespace
}  // namespace simchair
