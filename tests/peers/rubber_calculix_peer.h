// Support for the three CalculiX rubber peer programs (tests/fe/rubber_*_calculix_peer_test.cpp),
// split so that ctest runs their ccx models in parallel.
//
// Independent peer for the rubber contact curves (paper Figs. 7-9 and 13-14):
// the reference installation's hold-down insert and guide-ring cushion written
// as CalculiX 2.20 models on the same mesh (peers/calculix_rubber_model.h: CPE6,
// *HYPERELASTIC with D1 = 2/K, the indenter a fully driven ring sector,
// surface-to-surface penalty contact), run with `ccx` in a temporary
// directory, and compared with RunIndentation depth by depth up to 30 % of
// the rubber thickness: frictionless for both, with the reference friction
// 0.5 for the insert (ccx does not converge on the frictional cushion).
//
// Tolerance 5 % on the force (the acceptance figure). The models
// differ by construction in three ways that stay below it (docs/rubber-model.md,
// "CalculiX peer"): ccx's CPE6 is fully integrated (no mean-dilatation), so it
// is slightly stiffer in near-incompressible bending of the elements; its
// penalty is pure (no augmentation), i.e. a penetration of ~p/K; and its
// master surface is the quadratic-element arc, not the analytic circle.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "core/installation.h"
#include "core/log.h"
#include "peers/calculix_rubber_model.h"
#include "stages/rubber_stage.h"

namespace simchair::rubber_peer {

inline bool CcxOnPath() { return std::system("command -v ccx >/dev/null 2>&1") == 0; }

inline std::filesystem::path TemporaryDirectory(const std::string& name) {
  std::string pattern =
      (std::filesystem::temp_directory_path() / ("simchair_rubber_peer_" + name + "_XXXXXX")).string();
  if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
  return pattern;
}

inline Installation Reference() {
  return LoadInstallation(SIMCHAIR_SOURCE_DIR "/data/reference/saloberkopf-like.toml");
}

// The comparison range: 30 % of the thickness in 10 increments (ccx takes
// its own steps of at most half of these, 1.5 %: with 3 % it fails near 25 %),
// on meshes coarser than the reference so that ccx runs in well under a
// minute each: the insert with contact size thickness/6 (elsewhere /3), the
// cushion /6 (elsewhere /2; its +-100 deg sector is long). Both programs get
// the same mesh, so the comparison is of the formulations, not of the meshes.
constexpr int kIncrements = 10;
constexpr double kMaxDepthFraction = 0.30;
inline void PeerControls(RubberModelControls* c, double thickness_m, double contact_divisor, double element_divisor) {
  c->max_depth_fraction = kMaxDepthFraction;
  c->depth_increments = kIncrements;
  c->contact_element_size_m = thickness_m / contact_divisor;
  c->element_size_m = thickness_m / element_divisor;
}

struct Comparison {
  double worst_relative = 0.0;   // max over depths of |F_ours / F_ccx - 1| (force along the approach)
  double worst_angle_deg = 0.0;  // max over depths of the difference of the force directions
  std::vector<double> relative;  // F_ours / F_ccx - 1 per depth
};

// Both curves; prints the table for docs/rubber-model.md.
inline Comparison Compare(const IndentationSetup& setup, bool friction, const std::string& label) {
  IndentationSetup s = setup;
  if (!friction) s.problem.indenter->contact.friction = 0.0;
  s.stepping.adaptive = false;  // rows at i/n, where ccx's curve is resampled
  const int n = kIncrements;
  const IndentationCurve ours = RunIndentation(s, n, Log(Log::Level::kQuiet));
  for (size_t i = 1; i < ours.depth_m.size(); ++i)
    std::printf("%s simchair depth %5.2f mm: force along the approach %10.2f N\n", label.c_str(), ours.depth_m[i] * 1e3,
                -ours.force_N[i].head<2>().dot(s.approach));
  std::printf("%s: %zu CPE6 elements\n", label.c_str(), s.problem.mesh.triangles.size());
  std::fflush(stdout);
  CalculixRubberOptions o;
  o.increments = n;
  o.friction = friction;
  const auto dir = TemporaryDirectory(label);
  const CalculixIndentationCurve ccx = RunCalculixIndentation(s, o, dir.string());
  std::filesystem::remove_all(dir);
  EXPECT_EQ(ccx.time.size(), static_cast<size_t>(n));
  EXPECT_EQ(ours.depth_m.size(), static_cast<size_t>(n + 1));
  Comparison result;
  for (size_t i = 0; i < ccx.time.size() && i + 1 < ours.depth_m.size(); ++i) {
    EXPECT_NEAR(ccx.time[i], static_cast<double>(i + 1) / n, 1e-6);
    EXPECT_NEAR(ccx.depth_m[i], ours.depth_m[i + 1], 1e-9);
    const Eigen::Vector2d a = ours.force_N[i + 1].head<2>(), b = ccx.force_N[i];
    const double fa = -a.dot(s.approach), fb = -b.dot(s.approach);
    const double rel = fa / fb - 1.0;
    const double angle = std::abs(std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b))) * 180.0 / M_PI;
    std::printf("%s depth %5.2f mm (%4.1f %%): simchair %10.2f N, ccx %10.2f N, %+6.2f %%; |F| %10.2f vs %10.2f, "
                "direction %5.2f deg apart\n",
                label.c_str(), ours.depth_m[i + 1] * 1e3, 100.0 * (i + 1) / n * kMaxDepthFraction, fa, fb, 100.0 * rel, a.norm(),
                b.norm(), angle);
    result.worst_relative = std::max(result.worst_relative, std::abs(rel));
    result.relative.push_back(rel);
    result.worst_angle_deg = std::max(result.worst_angle_deg, angle);
    EXPECT_GT(fb, 0.0) << label << ": ccx pushes back at depth " << ccx.depth_m[i];
  }
  std::fflush(stdout);
  return result;
}

}  // namespace simchair::rubber_peer
