// The rubber stage with [hold_down_ring.model] dimension = 3 (issue 30): the
// insert's table is the 3-D segment's whole-head force, which no contact
// length scales (the FE is per metre only for the planar models,
// stages/rubber_stage_models.h); hold_down_insert_2d.csv carries the 2-D
// curve and L_eff = F_3D / F_2D per metre, consistent with both tables; the
// calibration picture is drawn. A small segment (1.2 deg, the 3-D peer's).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/installation.h"
#include "core/spring_table.h"
#include "stages/rubber_stage.h"
#include "stages/stage_inputs.h"
#include "stages/table_contract.h"

namespace simchair::rubber_stage_solid_test {
namespace {

namespace fs = std::filesystem;

RubberStageInputs SmallSegment() {
  Installation inst = LoadInstallation(fs::path(SIMCHAIR_SOURCE_DIR) / "data/reference/saloberkopf-like.toml");
  HoldDownRingParameters& hd = inst.hold_down_ring;
  hd.model.dimension = RubberModelControls::kSolidDimension;
  hd.model.segment_deg = 1.2;
  hd.model.element_size_m = hd.insert_thickness_m / 2.0;
  hd.model.contact_element_size_m = hd.insert_thickness_m / 4.0;
  hd.model.max_depth_fraction = 0.15;
  hd.model.depth_increments = 3;
  hd.head_length_m = 0.0;
  GuideRingParameters& gr = inst.guide_ring;
  gr.model.element_size_m = gr.cushion_thickness_m / 2.0;
  gr.model.contact_element_size_m = gr.cushion_thickness_m / 4.0;
  gr.model.max_depth_fraction = 0.1;
  gr.model.depth_increments = 2;
  return RubberStageInputs::From(inst);
}

std::string Body(const fs::path& f) {
  std::ifstream in(f);
  const std::string t{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  return t.substr(t.find("depth_m"));
}

TEST(RubberStageSolid, InsertTableIsTheWholeHeadsForceAndTheCalibrationIsConsistent) {
  const fs::path dir = fs::path(::testing::TempDir()) / "rubber_stage_solid";
  fs::remove_all(dir);
  const Log quiet(Log::Level::kQuiet);
  RubberStageInputs in = SmallSegment();
  RunRubberStage(in, dir / "a", quiet, 2);
  in.hold_down_ring.contact_length_m *= 2.0;  // the 2-D model's length: not the 3-D force's
  RunRubberStage(in, dir / "b", quiet, 2);
  EXPECT_EQ(Body(dir / "a" / "hold_down_insert.csv"), Body(dir / "b" / "hold_down_insert.csv"));

  const SpringTable insert = ReadSpringTable(dir / "a" / "hold_down_insert.csv", HoldDownInsertContract().ReadOptions());
  const SpringTable cal = ReadSpringTable(dir / "a" / "hold_down_insert_2d.csv",
                                          HoldDownInsertCalibrationContract().ReadOptions());
  const SpringTable cal_b = ReadSpringTable(dir / "b" / "hold_down_insert_2d.csv",
                                            HoldDownInsertCalibrationContract().ReadOptions());
  ASSERT_GE(cal.values.rows(), 3);
  const Eigen::VectorXd d = insert.Column("depth_m"), f = insert.Column("force_N");
  for (Eigen::Index i = 1; i < cal.values.rows(); ++i) {
    const double depth = cal.values(i, 0), per_m = cal.values(i, 1), f3 = cal.values(i, 2), l = cal.values(i, 3);
    EXPECT_GT(per_m, 0.0);
    EXPECT_NEAR(l, f3 / per_m, 1e-12 * l);
    // force_3d_N is the insert table read linearly at the 2-D row.
    Eigen::Index k = 1;
    while (k + 1 < d.size() && d(k) < depth) ++k;
    const double t = (depth - d(k - 1)) / (d(k) - d(k - 1));
    EXPECT_NEAR(f3, (1.0 - t) * f(k - 1) + t * f(k), 1e-9 * f3) << "row " << i;
    // A sphere's contact along the ring is finite: L_eff between 0 and the segment's arc.
    EXPECT_GT(l, 0.0);
    EXPECT_LT(l, in.hold_down_ring.segment_arc_m);
    // The 2-D force per metre is the same whatever the contact length.
    EXPECT_EQ(per_m, cal_b.values(i, 1));
  }
  if (std::system("command -v gnuplot > /dev/null 2>&1") == 0) {
    EXPECT_TRUE(fs::exists(dir / "a" / "hold_down_insert_calibration.svg"));
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace simchair::rubber_stage_solid_test
