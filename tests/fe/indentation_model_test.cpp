// The indentation-model interface (fe/indentation_model.h, issue 28): the
// planar model through it gives the curve it gives as itself, bit for bit,
// with the force's z zero; the observer sees the model through it; the
// factory makes the 3-D segment for dimension 3 (issue 30), whose curve is
// the whole head's, and refuses a dimension it has no model for.
#include "fe/indentation.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "core/error.h"
#include "stages/rubber_stage.h"
#include "tests/fe/reference_hold_down_insert.h"

namespace simchair::indentation_model_test {
namespace {

TEST(IndentationModel, ThePlanarModelThroughTheInterfaceGivesItsOwnCurve) {
  const IndentationSetup setup = HoldDownInsertSetup(testing::CoarseReferenceInsert());
  const Log quiet(Log::Level::kQuiet);
  PlanarRubberContactModel concrete = PlanarIndentationModel(setup, quiet);
  const std::unique_ptr<IndentationModel> through = MakeIndentationModel(setup, 2, quiet);
  int observed = 0;
  double last_depth_m = -1.0;
  const IndentationCurve a = SolveIndentation(setup, concrete, 4, quiet);
  const IndentationCurve b = SolveIndentation(setup, *through, 4, quiet, [&](int i, double depth_m,
                                                                             const IndentationModel& m) {
    EXPECT_EQ(i, observed++);
    EXPECT_GT(depth_m, last_depth_m);
    last_depth_m = depth_m;
    EXPECT_EQ(m.elements(), static_cast<int>(setup.problem.mesh.triangles.size()));
  });
  EXPECT_EQ(observed, static_cast<int>(b.depth_m.size()));
  ASSERT_GE(a.depth_m.size(), 5u);
  ASSERT_EQ(a.depth_m.size(), b.depth_m.size());
  for (std::size_t i = 0; i < a.depth_m.size(); ++i) {
    EXPECT_EQ(a.depth_m[i], b.depth_m[i]);
    EXPECT_EQ(a.force_N[i], b.force_N[i]);
    EXPECT_EQ(a.contact_width_m[i], b.contact_width_m[i]);
    EXPECT_EQ(b.force_N[i].z(), 0.0);   // planar
  }
  EXPECT_EQ(a.newton_iterations, b.newton_iterations);
  EXPECT_EQ(b.elements, static_cast<int>(setup.problem.mesh.triangles.size()));
  // The insert is pressed down (approach -y): the rubber pushes the head up,
  // the half model's x force is zero, and the contact width grows.
  EXPECT_GT(b.force_N.back().y(), 0.0);
  EXPECT_EQ(b.force_N.back().x(), 0.0);
  EXPECT_GT(b.contact_width_m.back(), b.contact_width_m[1]);
}

TEST(IndentationModel, DimensionThreeIsTheSegmentWithTheWholeHeadsForce) {
  HoldDownRingParameters hd = testing::CoarseReferenceInsert();
  hd.model.max_depth_fraction = 0.08;   // 2 mm in two rows: a quick test
  IndentationSetup setup = HoldDownInsertSetup(hd);
  setup.stepping.adaptive = false;
  setup.segment.sweep.half_length_m = 0.012;
  setup.segment.sweep.layer_size_m = 0.012;
  setup.segment.sweep.contact_layer_size_m = 0.006;
  setup.segment.sweep.contact_length_m = 0.005;
  const std::unique_ptr<IndentationModel> model = MakeIndentationModel(setup, 3, Log(Log::Level::kQuiet));
  ASSERT_EQ(model->dimension(), 3);
  const auto& solid = dynamic_cast<const SegmentRubberContactModel&>(*model);
  const IndentationCurve c = SolveIndentation(setup, *model, 2, Log(Log::Level::kQuiet));
  ASSERT_EQ(c.depth_m.size(), 3u);
  // Both halves of the section and of the segment: 4 x the quarter's force.
  EXPECT_NEAR(c.force_N.back().y(), 4.0 * solid.IndenterForce_N().y(), 1e-12 * c.force_N.back().y());
  EXPECT_GT(c.force_N.back().y(), 0.0);
  EXPECT_EQ(c.force_N.back().x(), 0.0);
  EXPECT_EQ(c.force_N.back().z(), 0.0);
  EXPECT_EQ(c.elements, model->elements());
  // A sphere presses less than the plane strain section x contact_length (80 mm) would.
  const IndentationCurve planar = RunIndentation(setup, 2, Log(Log::Level::kQuiet));
  EXPECT_LT(c.force_N.back().y(), planar.force_N.back().y());
}

TEST(IndentationModel, TheFactoryRefusesADimensionWithoutAModel) {
  const IndentationSetup setup = HoldDownInsertSetup(testing::CoarseReferenceInsert());
  for (int dimension : {1, 4}) {
    try {
      MakeIndentationModel(setup, dimension, Log(Log::Level::kQuiet));
      FAIL() << "expected InputError for dimension " << dimension;
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("hold_down_insert: model dimension " + std::to_string(dimension)), std::string::npos) << m;
      EXPECT_NE(m.find("expected 2"), std::string::npos) << m;
      EXPECT_NE(m.find("or 3 (the 3-D segment)"), std::string::npos) << m;
    }
  }
}

}  // namespace
}  // namespace simchair::indentation_model_test
