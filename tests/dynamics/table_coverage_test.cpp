// Where a passage leaves a spring table's computed range (issue 14): the
// excursion is found, measured in the table's argument (for the hold-down
// ring the insert depth), and timed on the output grid.
#include "dynamics/table_coverage.h"

#include <gtest/gtest.h>

#include "dynamics_test_support.h"

namespace simchair::table_coverage_test {
namespace {

using testing::Deg;

// The loaded asymmetric chair swinging out into the hold-down ring from
// phi0 = -12 deg: the synthetic insert table covers `span` below -11 deg.
struct OutswingPassage {
  CarrierModel model = testing::AsymmetricModel();
  PassageResult result;
  explicit OutswingPassage(double span_rad) {
    CarrierForceModel& f = model.forces;
    f.restraints = {2.4e4, 300.0, 6.0e3, 100.0, 150.0};
    f.liner = SpringCharacteristic(testing::SyntheticLinerTable(), "phi_rad", "M_Nm", "liner_moment.csv");
    testing::PlaceRingsWithSyntheticTables(&model, Deg(-11.0), Deg(20.0), 2.4, 0.0);  // no lift on this path
    f.guide_ring.reset();
    // Declared as the combine stage declares its tables: the end slope continues.
    SpringTable insert = testing::SyntheticHoldDownTable(Deg(-11.0), span_rad);
    insert.metadata.entries.push_back({"out_of_range", "linear"});
    f.hold_down = HoldDownInsertCurve(insert, "hold_down_ring.csv", 0.18);
    BullWheelPathParameters p;
    p.speed_m_per_s = 2.6;
    p.rope_radius_m = 2.4;
    p.wrap_angle_rad = M_PI;
    p.straight_before_m = 0.0;
    p.straight_after_m = 1.0;
    IntegratorSettings settings;
    settings.output_interval_s = 0.001;
    result = IntegratePassage(model, BullWheelPath(p), Eigen::Vector3d(Deg(-13.0), 0.0, 0.0), Eigen::Vector3d::Zero(),
                              settings);
  }
};

TEST(TableCoverage, AnExcursionPastTheInsertTableIsFoundMeasuredAndTimed) {
  const OutswingPassage run(Deg(0.5));
  const std::vector<TableExcursion> e = TableExcursions(run.model, run.result, 0.001);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].table, "hold_down_ring");
  EXPECT_EQ(e[0].argument, "depth_m");
  // The insert table's depth: lever x the synthetic table's span.
  EXPECT_NEAR(e[0].x_max, 0.18 * Deg(0.5), 1e-12);
  // The deepest insert depth in contact, from every sample.
  double depth_max = 0.0, beyond_samples = 0.0;
  for (const PassageSample& s : run.result.samples) {
    if (s.phase != PassagePhase::kBullWheel || !s.contact[kHoldDownRingElement]) continue;
    depth_max = std::max(depth_max, s.loads.hold_down_depth_m);
    if (s.loads.hold_down_depth_m > 0.18 * Deg(0.5) + 1e-12) ++beyond_samples;
  }
  for (const PassageSample& s : run.result.boundary_samples)
    if (s.phase == PassagePhase::kBullWheel && s.contact[kHoldDownRingElement])
      depth_max = std::max(depth_max, s.loads.hold_down_depth_m);
  EXPECT_EQ(e[0].reached, depth_max);
  EXPECT_NEAR(e[0].beyond_by, depth_max - 0.18 * Deg(0.5), 1e-15);
  EXPECT_NEAR(e[0].duration_s, 0.001 * beyond_samples, 1e-12);
  EXPECT_GT(e[0].duration_s, 0.0);
  // The insert depth fields are the argument itself now.
  EXPECT_EQ(e[0].depth_computed_m, e[0].x_max);
  EXPECT_EQ(e[0].depth_reached_m, depth_max);
}

TEST(TableCoverage, ATableThatCoversTheMotionIsNotReported) {
  const OutswingPassage run(Deg(20.0));
  EXPECT_TRUE(TableExcursions(run.model, run.result, 0.001).empty());
}

}  // namespace
}  // namespace simchair::table_coverage_test
