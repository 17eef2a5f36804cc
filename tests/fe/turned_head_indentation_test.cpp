// The hold-down insert on its whole section and with the head turned about A
// (fe/indentation.h OnWholeSection, TurnedAboutPivot; the paper's loading of
// its 3-D model): the whole section pressed along the normal gives the half
// model's curve; the turned head's centre follows its arc and advances the
// curve's depth along the normal; pivots either side give mirror images; with
// friction the turn drags the rubber the way the head's surface moves.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "fe/indentation.h"
#include "stages/rubber_stage.h"
#include "tests/fe/reference_hold_down_insert.h"

namespace simchair::turned_head_indentation_test {
namespace {

const Log kQuiet(Log::Level::kQuiet);
constexpr double kLever = 0.18;   // m, A to the head (the reference's hold_down_ring.lever)

IndentationSetup Half(double friction) {
  HoldDownRingParameters hd = testing::CoarseReferenceInsert();
  hd.friction = friction;
  IndentationSetup s = HoldDownInsertSetup(hd);
  s.stepping.adaptive = false;
  return s;
}

// A level with the head's centre, `side` (-1, +1) of it across the section.
Eigen::Vector2d Pivot(const IndentationSetup& s, double side) {
  return s.problem.indenter->start_centre_m + Eigen::Vector2d(side * kLever, 0.0);
}

TEST(WholeSection, PressedAlongTheNormalGivesTheHalfModelsCurve) {
  const IndentationSetup half = Half(0.5);
  const IndentationSetup whole = OnWholeSection(half);
  EXPECT_FALSE(whole.half_model);
  EXPECT_EQ(whole.problem.mesh.triangles.size(), 2 * half.problem.mesh.triangles.size());
  const IndentationCurve a = RunIndentation(half, 4, kQuiet), b = RunIndentation(whole, 4, kQuiet);
  ASSERT_EQ(a.depth_m.size(), b.depth_m.size());
  for (size_t i = 1; i < a.depth_m.size(); ++i) {
    EXPECT_NEAR(b.force_N[i].y(), a.force_N[i].y(), 1e-7 * a.force_N[i].y()) << i;
    EXPECT_NEAR(b.force_N[i].x(), 0.0, 1e-7 * a.force_N[i].y()) << i;   // the mirror mesh: symmetric to round-off
    EXPECT_NEAR(b.contact_width_m[i], a.contact_width_m[i], 1e-9) << i;
  }
  EXPECT_THROW(OnWholeSection(whole), InputError);
}

TEST(TurnedAboutPivot, TheCentreFollowsTheArcAndAdvancesTheDepthAlongTheNormal) {
  const IndentationSetup whole = OnWholeSection(Half(0.0));
  const IndentationSetup turned = TurnedAboutPivot(whole, Pivot(whole, -1.0));
  const Eigen::Vector2d c0 = whole.problem.indenter->start_centre_m, A = Pivot(whole, -1.0);
  // Clockwise about a pivot on the -x side moves the centre along -y, the approach.
  EXPECT_LT(turned.problem.indenter->rotation_rad, 0.0);
  EXPECT_NEAR(std::sin(-turned.problem.indenter->rotation_rad), whole.max_depth_m / kLever, 1e-15);
  PlanarRubberContactModel model(turned.problem);
  for (double s : {0.25, 0.5, 1.0}) {
    model.AdvanceTo(s, kQuiet);
    const Eigen::Vector2d c = model.IndenterCentre();
    EXPECT_NEAR((c - A).norm(), kLever, 1e-15);
    EXPECT_NEAR((c - c0).dot(whole.approach), s * whole.max_depth_m, 1e-15);
    EXPECT_LT((c - c0).x(), 0.0);   // drifted towards A
  }
  EXPECT_NEAR((model.IndenterCentre() - c0).x(), -kLever * (1.0 - std::cos(turned.problem.indenter->rotation_rad)),
              1e-15);
}

TEST(TurnedAboutPivot, PivotsEitherSideGiveMirrorImagesAndFrictionDragsWithTheTurn) {
  const IndentationSetup whole = OnWholeSection(Half(0.5));
  const IndentationCurve straight = RunIndentation(whole, 4, kQuiet);
  const IndentationCurve left = RunIndentation(TurnedAboutPivot(whole, Pivot(whole, -1.0)), 4, kQuiet);
  const IndentationCurve right = RunIndentation(TurnedAboutPivot(whole, Pivot(whole, +1.0)), 4, kQuiet);
  const IndentationCurve frictionless =
      RunIndentation(TurnedAboutPivot(OnWholeSection(Half(0.0)), Pivot(whole, -1.0)), 4, kQuiet);
  for (size_t i = 1; i < straight.depth_m.size(); ++i) {
    const Eigen::Vector3d fl = left.force_N[i], fr = right.force_N[i];
    std::printf("    depth %.2f mm: straight F_y %.2f N/m; turned F_y %.2f N/m (%+.2f %%), F_x %+.2f N/m "
                "(frictionless %+.2f N/m)\n",
                straight.depth_m[i] * 1e3, straight.force_N[i].y(), fl.y(),
                100.0 * (fl.y() / straight.force_N[i].y() - 1.0), fl.x(), frictionless.force_N[i].x());
    EXPECT_NEAR(fr.y(), fl.y(), 1e-7 * fl.y()) << i;
    EXPECT_NEAR(fr.x(), -fl.x(), 1e-7 * fl.y()) << i;
    // The head's surface moves towards A (-x) under the rubber, as its centre
    // does; the rubber's friction pushes the head back (+x).
    EXPECT_GT(fl.x(), 0.0) << i;
    EXPECT_GT(fl.x(), frictionless.force_N[i].x()) << i;
    // The turn is 4.8 deg at 20 % depth: the normal force within a few % of the straight press.
    EXPECT_NEAR(fl.y(), straight.force_N[i].y(), 0.05 * straight.force_N[i].y()) << i;
  }
}

TEST(TurnedAboutPivot, BadPivotsAndHalfModelsAreInputErrors) {
  const IndentationSetup half = Half(0.5), whole = OnWholeSection(half);
  EXPECT_THROW(TurnedAboutPivot(half, Pivot(half, -1.0)), InputError);
  // On the approach's line, not across it; and closer than the depth.
  EXPECT_THROW(TurnedAboutPivot(whole, whole.problem.indenter->start_centre_m + Eigen::Vector2d(0.0, 0.18)),
               InputError);
  EXPECT_THROW(TurnedAboutPivot(whole, whole.problem.indenter->start_centre_m + Eigen::Vector2d(0.5 * whole.max_depth_m, 0.0)),
               InputError);
  // A turning punch would change its shape: the model refuses it.
  IndentationSetup punch = TurnedAboutPivot(whole, Pivot(whole, -1.0));
  punch.problem.indenter->indenter.shape = RigidIndenter::Shape::kRoundedPunch;
  punch.problem.indenter->indenter.half_width_m = punch.problem.indenter->indenter.radius_m;
  punch.problem.indenter->indenter.half_height_m = punch.problem.indenter->indenter.radius_m;
  EXPECT_THROW(PlanarRubberContactModel(punch.problem), InputError);
}

}  // namespace
}  // namespace simchair::turned_head_indentation_test
