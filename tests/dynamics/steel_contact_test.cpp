// The contact force law a passage uses past the rubber (issue 26): the
// hold-down ring's table as combine writes it (the insert's curve continued on
// the steel, characteristics/steel_takeover.h), read as simulate reads it
// (HoldDownInsertCurve, monotone cubic, the steel's line past the last row).
// Pressed into the steel, the force continues with the steel's stiffness: a
// rubber layer between two rigid bodies, springs in series -- past the locked
// rubber the incremental stiffness is the steel's (closed form), and the
// slope the integrator's Jacobian uses matches central differences. The
// metadata that marks the steel is read back, bad values refused.
#include <gtest/gtest.h>

#include <cmath>

#include "characteristics/hold_down_ring_moment.h"
#include "characteristics/steel_takeover.h"
#include "core/error.h"
#include "dynamics/cushion_force_table.h"
#include "dynamics/hold_down_ring_contact.h"

namespace simchair::steel_contact_test {
namespace {

constexpr double kSteel = 4.0e7, kLever = 0.18, kContactAngle = -0.113;

SpringTable HoldDownTableOnSteel() {
  const int rows = 33;
  Eigen::VectorXd d(rows), F(rows);
  for (int i = 0; i < rows; ++i) {
    d(i) = 0.01625 * i / (rows - 1);
    F(i) = 6.0e5 * d(i) + 5.0e9 * std::pow(d(i), 3);
  }
  const RubberCurveOnSteel c = ContinueOnSteel(d, F, kSteel, 0.01625, 8, "insert");
  const HoldDownRingMoment m = HoldDownRingMomentFromInsert(c.depth_m, c.force_N, kLever, kContactAngle, "insert");
  SpringTable t;
  t.columns = {"phi_rad", "M_Nm", "depth_m", "force_N"};
  t.values.resize(m.phi_rad.size(), 4);
  t.values << m.phi_rad, m.M_Nm, m.depth_m, m.force_N;
  t.metadata.entries = {{"out_of_range", "linear_extension"}, {"steel_from_depth_m", "0.01625"}};
  return t;
}

TEST(SteelContact, InsertPressedIntoTheSteelRisesWithTheSteelStiffness) {
  const SpringTable table = HoldDownTableOnSteel();
  const SpringCharacteristic curve = HoldDownInsertCurve(table, "hold_down_ring.csv", kLever);
  EXPECT_DOUBLE_EQ(HoldDownSteelFromDepth_m(table, "hold_down_ring.csv"), 0.01625);
  const double d_e = 0.01625, F_e = curve.Value(d_e);
  // Past the graded first steel rows (the cubic rounds the kink within
  // 0.4 % of d_e) and beyond the table's last row (32.5 mm): the steel's line.
  for (const double d : {0.0172, 0.020, 0.030, 0.040, 0.060}) {
    EXPECT_NEAR(curve.Value(d), F_e + kSteel * (d - d_e), 1e-9 * curve.Value(d)) << d;
    const double h = 1e-7;
    const double incremental = (curve.Value(d + h) - curve.Value(d - h)) / (2.0 * h);
    EXPECT_NEAR(incremental, kSteel, 1e-6 * kSteel) << d;
    EXPECT_NEAR(curve.Slope(d), incremental, 1e-6 * kSteel) << d;  // the Jacobian's slope
  }
  // Springs in series: 1 mm past the rubber costs 40 kN more, whatever the rubber did.
  EXPECT_NEAR(curve.Value(d_e + 1e-3) - F_e, 4.0e4, 1.0);
  // Up to d_e the curve is the rubber's (the rows kept).
  EXPECT_NEAR(curve.Value(0.008), 6.0e5 * 0.008 + 5.0e9 * std::pow(0.008, 3), 2e-3 * curve.Value(0.008));
}

TEST(SteelContact, TablesWithoutSteelOrWithBadMetadata) {
  SpringTable table = HoldDownTableOnSteel();
  table.metadata.entries = {{"out_of_range", "linear_extension"}};
  EXPECT_TRUE(std::isinf(HoldDownSteelFromDepth_m(table, "old.csv")));
  for (const char* bad : {"deep", "-0.01", "0.01x", "nan"}) {
    table.metadata.entries = {{"steel_from_depth_m", bad}};
    EXPECT_THROW(HoldDownSteelFromDepth_m(table, "bad.csv"), InputError) << bad;
  }
  // The guide ring's: one depth per offset block, linear in the offset.
  SpringTable cushion;
  cushion.columns = {"offset_m", "depth_m", "F_h_N", "F_v_N"};
  cushion.values.resize(4, 4);
  cushion.values << -0.02, 0.0, 0.0, 0.0, -0.02, 0.02, 1e4, 0.0, 0.02, 0.0, 0.0, 0.0, 0.02, 0.02, 1e4, 0.0;
  cushion.metadata.entries = {{"out_of_range", "linear_extension"}, {"steel_from_depth_m", "0.010,0.014"}};
  const CushionForceTable grid(cushion, "effective.csv");
  EXPECT_DOUBLE_EQ(grid.SteelFromDepth_m(0.0), 0.012);
  EXPECT_DOUBLE_EQ(grid.SteelFromDepth_m(-0.05), 0.010);
  cushion.metadata.entries = {{"steel_from_depth_m", "0.010"}};
  EXPECT_THROW(CushionForceTable(cushion, "effective.csv"), InputError);  // one depth for two blocks
}

}  // namespace
}  // namespace simchair::steel_contact_test
