// The plane-strain limit of the 3-D segment model: the reference insert's
// section (coarse, tests/fe/reference_hold_down_insert.h, friction 0.5)
// swept straight over a half length L, its end face held in its plane as the
// symmetry plane is, pressed by a head as long as the segment (a capsule of
// straight length 2 L), must give the 2-D model's force per metre x L at
// every depth within 1 % (fe/segment_problem.h builds it from the 2-D
// problem the rubber stage makes); on the whole section with the head turned
// about A, as the paper loads its 3-D model, both components of the force.
#include <gtest/gtest.h>

#include <cmath>

#include "fe/indentation.h"
#include "fe/segment_problem.h"
#include "stages/rubber_stage.h"
#include "tests/fe/reference_hold_down_insert.h"

namespace simchair {
namespace {

TEST(SegmentPlaneStrainLimit, LongHeadGivesThePlanarForcePerMetreTimesLength) {
  HoldDownRingParameters hd = testing::CoarseReferenceInsert();
  hd.friction = 0.5;
  const IndentationSetup setup = HoldDownInsertSetup(hd);
  const double L = 0.01;
  SegmentOptions o;
  o.sweep.half_length_m = L;
  o.sweep.layer_size_m = o.sweep.contact_layer_size_m = L;   // one layer: the solution does not vary along Z
  o.head_length_m = 2.0 * L;
  o.end_face = EndFaceSupport::kSymmetry;
  SegmentRubberContactModel solid(SegmentProblemFromSection(setup.problem, o));
  PlanarRubberContactModel planar(setup.problem);
  const Log quiet(Log::Level::kQuiet);
  double worst = 0.0;
  for (int i = 1; i <= 4; ++i) {
    const double s = i / 4.0;
    solid.AdvanceTo(s, quiet);
    planar.AdvanceTo(s, quiet);
    const double f3 = solid.IndenterForce_N().y(), f2 = planar.IndenterForce_N().y() * L;
    std::printf("    depth %.2f mm: 3-D %.5g N, 2-D x L %.5g N (%+.2e %%); F_z %.2g N\n", s * setup.max_depth_m * 1e3,
                f3, f2, 100.0 * (f3 / f2 - 1.0), solid.IndenterForce_N().z());
    worst = std::max(worst, std::abs(f3 / f2 - 1.0));
    EXPECT_NEAR(f3, f2, 0.01 * f2);
    EXPECT_NEAR(solid.IndenterForce_N().z(), 0.0, 1e-9 * f3);
  }
  std::printf("    %d wedges, %d dofs; worst %.3f %%\n", solid.elements(), solid.dofs(), 100.0 * worst);
}

TEST(SegmentPlaneStrainLimit, LongHeadTurnedAboutAGivesThePlanarForcesTimesLength) {
  HoldDownRingParameters hd = testing::CoarseReferenceInsert();
  hd.friction = 0.5;
  const IndentationSetup whole = OnWholeSection(HoldDownInsertSetup(hd));
  const IndentationSetup turned =
      TurnedAboutPivot(whole, whole.problem.indenter->start_centre_m + Eigen::Vector2d(-0.18, 0.0));
  const double L = 0.01;
  SegmentOptions o;
  o.sweep.half_length_m = L;
  o.sweep.layer_size_m = o.sweep.contact_layer_size_m = L;
  o.head_length_m = 2.0 * L;
  o.end_face = EndFaceSupport::kSymmetry;
  SegmentRubberContactModel solid(SegmentProblemFromSection(turned.problem, o));
  PlanarRubberContactModel planar(turned.problem);
  const Log quiet(Log::Level::kQuiet);
  for (int i = 1; i <= 4; ++i) {
    const double s = i / 4.0;
    solid.AdvanceTo(s, quiet);
    planar.AdvanceTo(s, quiet);
    const Eigen::Vector3d f3 = solid.IndenterForce_N(), f2 = planar.IndenterForce_N() * L;
    std::printf("    depth %.2f mm: 3-D (%.5g, %.5g) N, 2-D x L (%.5g, %.5g) N\n", s * turned.max_depth_m * 1e3,
                f3.x(), f3.y(), f2.x(), f2.y());
    EXPECT_NEAR(f3.y(), f2.y(), 0.01 * f2.y());
    EXPECT_NEAR(f3.x(), f2.x(), 0.01 * std::abs(f2.x()));
    EXPECT_GT(std::abs(f2.x()), 1e-3 * f2.y());   // the turn's lateral force is there to compare
    EXPECT_NEAR((solid.HeadCentre().head<2>() - planar.IndenterCentre()).norm(), 0.0, 1e-15);
  }
}

}  // namespace
}  // namespace simchair
