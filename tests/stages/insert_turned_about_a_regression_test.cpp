// The reference insert with the hanger head turned about A through `lever`,
// as the paper loads its 3-D model ("connected to a very stiff beam mounted
// at the theoretical point of rotation A so that the grip can be rotated
// incrementally (DOF phi)"), against the table's load, the head pressed along
// the insert's normal (docs/rubber-model.md, "The head turned about A").
//
// The 2-D section on the reference's own mesh (whole section: the turn breaks
// its symmetry), to the reference's 85 % depth at 5 % steps: A level with the
// head's centre, `lever` from it across the section, so that the arc starts
// along the normal (as the reference is placed: the normal along the head's
// path at first contact); at 21.25 mm depth the turn is 6.8 deg and the centre
// has drifted 1.3 mm towards A. Asserted: the normal force within 3 % of the
// straight press at every depth past 5 %; the friction's lateral force on the
// head positive (the head's surface moves towards A under the rubber).
// With SIMCHAIR_TURNED_3D=1 also the 3-D segment (coarse, as the
// calibration of data/reference/SOURCE.md, swept along the ring's arc, to
// 30 %; ~10 min), turned against pressed along the normal.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "core/installation.h"
#include "fe/indentation.h"
#include "stages/rubber_stage.h"

namespace simchair::insert_turned_about_a_regression_test {
namespace {

const std::filesystem::path kReference =
    std::filesystem::path(SIMCHAIR_SOURCE_DIR) / "data/reference/saloberkopf-like.toml";
const Log kQuiet(Log::Level::kQuiet);

struct Curves {
  IndentationCurve straight, turned;
};

Curves StraightAndTurned(const HoldDownRingParameters& hd, double lever_m, int increments, int dimension) {
  IndentationSetup straight = HoldDownInsertSetup(hd);   // the half section, or (3-D along the arc) the whole
  straight.stepping.adaptive = false;
  const IndentationSetup whole = straight.half_model ? OnWholeSection(straight) : straight;
  // A on the -x side of the head's centre (on the +x side: the same normal
  // force, the lateral one reversed; tests/fe/turned_head_indentation_test.cpp).
  const IndentationSetup turned =
      TurnedAboutPivot(whole, whole.problem.indenter->start_centre_m + Eigen::Vector2d(-lever_m, 0.0));
  Curves c;
  auto straight_model = MakeIndentationModel(straight, dimension, kQuiet);
  c.straight = SolveIndentation(straight, *straight_model, increments, kQuiet);
  auto turned_model = MakeIndentationModel(turned, dimension, kQuiet);
  c.turned = SolveIndentation(turned, *turned_model, increments, kQuiet);
  std::printf("    %s: %d elements (pressed along the normal), %d (turned); turned %.2f deg at %.2f mm\n", dimension == 3 ? "3-D" : "2-D",
              c.straight.elements, c.turned.elements,
              std::abs(turned.problem.indenter->rotation_rad) * 180.0 / M_PI, whole.max_depth_m * 1e3);
  return c;
}

void PrintAndCheck(const Curves& c, double thickness_m, const char* unit, double normal_tolerance) {
  ASSERT_EQ(c.straight.depth_m.size(), c.turned.depth_m.size());
  std::printf("    | depth | along the normal %s | turned about A %s | diff | lateral on the head %s |\n", unit, unit,
              unit);
  for (size_t i = 1; i < c.straight.depth_m.size(); ++i) {
    ASSERT_NEAR(c.straight.depth_m[i], c.turned.depth_m[i], 1e-15);
    const double fs = c.straight.force_N[i].y(), ft = c.turned.force_N[i].y(), fx = c.turned.force_N[i].x();
    std::printf("    | %.2f mm (%.0f %%) | %.1f | %.1f | %+.2f %% | %+.1f (%.1f %% of normal) |\n",
                c.straight.depth_m[i] * 1e3, 100.0 * c.straight.depth_m[i] / thickness_m, fs, ft,
                100.0 * (ft / fs - 1.0), fx, 100.0 * fx / ft);
    if (c.straight.depth_m[i] > 0.05 * thickness_m) {
      EXPECT_NEAR(ft, fs, normal_tolerance * fs) << "depth " << c.straight.depth_m[i];
      EXPECT_GT(fx, 0.0) << "depth " << c.straight.depth_m[i];
    }
  }
}

TEST(InsertTurnedAboutA, PlanarSectionOfTheReference) {
  const Installation inst = LoadInstallation(kReference);
  const HoldDownRingParameters& hd = inst.hold_down_ring;
  const Curves c = StraightAndTurned(hd, hd.lever_m, 17, kPlanarIndentationDimension);
  PrintAndCheck(c, hd.insert_thickness_m, "N/m", 0.03);
}

TEST(InsertTurnedAboutA, SolidSegmentCoarse) {
  if (!std::getenv("SIMCHAIR_TURNED_3D")) GTEST_SKIP() << "opt-in: SIMCHAIR_TURNED_3D=1 (about 10 min)";
  const Installation inst = LoadInstallation(kReference);
  HoldDownRingParameters hd = inst.hold_down_ring;
  hd.model.dimension = RubberModelControls::kSolidDimension;
  hd.model.element_size_m = 0.0125;
  hd.model.contact_element_size_m = 0.00625;
  hd.model.max_depth_fraction = 0.30;
  const Curves c = StraightAndTurned(hd, hd.lever_m, 6, kSolidIndentationDimension);
  PrintAndCheck(c, hd.insert_thickness_m, "N", 0.05);
}

}  // namespace
}  // namespace simchair::insert_turned_about_a_regression_test
