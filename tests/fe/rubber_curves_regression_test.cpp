// Golden-file regression of the two rubber curves (stages/rubber_stage.h) on the
// reference installation's geometry, materials and friction (mu = 0.5), with
// coarse meshes and 6 increments so that it runs in seconds: the hold-down
// insert force and contact width, and the guide-ring cushion F_h, F_v at the
// offset +20 mm (the arm meeting the cushion above the tube centre, alpha off
// 90 deg). The golden numbers are this solver's own output, kept to catch any
// change; their correctness is shown by the closed-form, Hertz, Coulomb and
// CalculiX tests. A change of them is a reviewed commit saying why;
// SIMCHAIR_UPDATE_GOLDEN=1 rewrites the file.
//
// Tolerance: 1e-4 of the curve's largest force (and of its largest width).
// Newton stops at 1e-9 relative, but the augmented-Lagrangian loop stops on a
// penetration threshold, and round-off of another BLAS can move one
// augmentation across it: a change of ~1e-5 of the force; a model change is
// far larger.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/installation.h"
#include "stages/rubber_stage.h"
#include "tests/support/golden_file.h"

namespace simchair {
namespace {

struct Row {
  std::string curve;
  double depth_m, a, b;  // insert: force_N, contact_width_m; cushion: F_h_N, F_v_N
};

std::vector<Row> ComputeRows() {
  Installation inst = LoadInstallation(std::string(SIMCHAIR_SOURCE_DIR) + "/data/reference/saloberkopf-like.toml");
  auto coarse = [](RubberModelControls* c, double thickness) {
    c->element_size_m = thickness / 3.0;
    c->contact_element_size_m = thickness / 6.0;
    c->depth_increments = 6;
  };
  coarse(&inst.hold_down_ring.model, inst.hold_down_ring.insert_thickness_m);
  // The golden file's insert range: 40 % of the thickness (the reference now
  // presses its insert to 65 % for the passages, issue 14; this regression of
  // the solver keeps the range it was written with).
  inst.hold_down_ring.model.max_depth_fraction = 0.4;
  coarse(&inst.guide_ring.model, inst.guide_ring.cushion_thickness_m);
  const Log quiet(Log::Level::kQuiet);
  std::vector<Row> rows;
  const IndentationCurve insert =
      RunIndentation(HoldDownInsertSetup(inst.hold_down_ring), inst.hold_down_ring.model.depth_increments, quiet);
  for (size_t i = 0; i < insert.depth_m.size(); ++i)
    rows.push_back({"insert", insert.depth_m[i], insert.force_N[i].y(), insert.contact_width_m[i]});
  const IndentationCurve cushion =
      RunIndentation(GuideRingCushionSetup(inst.guide_ring, 0.02), inst.guide_ring.model.depth_increments, quiet);
  for (size_t i = 0; i < cushion.depth_m.size(); ++i)
    rows.push_back({"cushion_offset_+0.02", cushion.depth_m[i], cushion.force_N[i].x(), cushion.force_N[i].y()});
  return rows;
}

TEST(RubberCurvesRegression, CoarseReferenceCurvesMatchTheGoldenFile) {
  const std::vector<Row> rows = ComputeRows();
  const std::string file = std::string(SIMCHAIR_SOURCE_DIR) + "/tests/fe/golden/rubber_curves_coarse.csv";
  if (testing::UpdatingGoldenFiles()) {
    std::ostringstream out;
    out << "# rubber_curves_regression_test: reference installation, coarse meshes (t/3, contact t/6), 6 increments\n";
    out << "# insert: a = force_N (downward on the head), b = contact_width_m; cushion: a = F_h_N, b = F_v_N\n";
    out << "curve,depth_m,a,b\n";
    out.precision(17);
    for (const Row& r : rows) out << r.curve << ',' << r.depth_m << ',' << r.a << ',' << r.b << '\n';
    testing::WriteGoldenFile(file, out.str());
    GTEST_SKIP() << "golden file rewritten: " << file;
  }
  std::ifstream in(file);
  ASSERT_TRUE(in.good()) << "missing golden file " << file;
  std::vector<Row> golden;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("curve,", 0) == 0) continue;
    std::stringstream s(line);
    Row r;
    std::string field;
    std::getline(s, r.curve, ',');
    std::getline(s, field, ','), r.depth_m = std::stod(field);
    std::getline(s, field, ','), r.a = std::stod(field);
    std::getline(s, field, ','), r.b = std::stod(field);
    golden.push_back(r);
  }
  ASSERT_EQ(golden.size(), rows.size());
  // Scales per curve and column: the largest magnitude in the golden curve.
  auto scale = [&](const std::string& curve, double Row::*column) {
    double m = 0.0;
    for (const Row& g : golden)
      if (g.curve == curve) m = std::max(m, std::abs(g.*column));
    return m;
  };
  for (size_t i = 0; i < rows.size(); ++i) {
    const Row &r = rows[i], &g = golden[i];
    ASSERT_EQ(r.curve, g.curve);
    EXPECT_NEAR(r.depth_m, g.depth_m, 1e-12);
    EXPECT_NEAR(r.a, g.a, 1e-4 * scale(g.curve, &Row::a)) << g.curve << " at depth " << g.depth_m << " m";
    EXPECT_NEAR(r.b, g.b, 1e-4 * scale(g.curve, &Row::b)) << g.curve << " at depth " << g.depth_m << " m";
  }
}

}  // namespace
}  // namespace simchair
