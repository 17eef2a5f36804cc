// Fig8SegmentFigure (pipeline/segment_figure.h): with a 3-D insert, the
// stage's picture nearest to the depth phi = -7.4 deg presses the insert in
// the nominal state (lever x (contact angle - phi)) is drawn and named; a 2-D
// insert, a phi short of contact and a folder without pictures say why not.
#include "pipeline/segment_figure.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "core/vtk_writer.h"
#include "tests/core/reference_installation.h"
#include "tests/support/vtk_grids.h"

namespace simchair::segment_figure_test {
namespace {

namespace fs = std::filesystem;

TEST(SegmentFigure, DrawsTheStagesPictureNearestToTheDepthOfMinus7Point4Degrees) {
  const fs::path dir = fs::path(::testing::TempDir()) / "segment_figure";
  fs::remove_all(dir);
  fs::create_directories(dir);
  Installation inst = LoadInstallation(testing::kReferenceInstallation);
  inst.hold_down_ring.model.dimension = RubberModelControls::kSolidDimension;
  const double depth = inst.hold_down_ring.lever_m * (inst.hold_down_ring.contact_angle_rad + 7.4 * std::numbers::pi / 180);
  ASSERT_GT(depth, 0.0);
  // Pictures at 0, depth - 0.4 mm and depth + 1 mm: the second is nearest.
  std::vector<PvdEntry> entries = {{0.0, "i_000.vtu"}, {depth - 4e-4, "i_001.vtu"}, {depth + 1e-3, "i_002.vtu"}};
  for (size_t k = 0; k < entries.size(); ++k) WriteVtu(dir / entries[k].vtu_file, testing::QuadraticWedgeStack({1e5 * (k + 1)}));
  WritePvd(dir / "hold_down_insert.pvd", entries);
  const SegmentFigure fig = Fig8SegmentFigure(inst, dir);
  EXPECT_NEAR(fig.depth_m, depth, 1e-15);
  EXPECT_EQ(fig.picture_file, "i_001.vtu");
  EXPECT_NEAR(fig.picture_depth_m, depth - 4e-4, 1e-12);
  ASSERT_FALSE(fig.svg.empty()) << fig.note;
  EXPECT_NE(fig.svg.find("phi = -7.4 deg"), std::string::npos);
  EXPECT_NE(fig.svg.find(">0.2<"), std::string::npos);   // i_001's 0.2 MPa on the colour bar

  // A phi where the insert is not yet touched, a 2-D insert, no pictures.
  const double contact_deg = inst.hold_down_ring.contact_angle_rad * 180 / std::numbers::pi;
  const SegmentFigure free = Fig8SegmentFigure(inst, dir, contact_deg + 0.5);
  EXPECT_TRUE(free.svg.empty());
  EXPECT_NE(free.note.find("not in contact"), std::string::npos) << free.note;
  EXPECT_TRUE(Fig8SegmentFigure(inst, dir / "nothing").svg.empty());
  inst.hold_down_ring.model.dimension = RubberModelControls::kPlanarDimension;
  const SegmentFigure planar = Fig8SegmentFigure(inst, dir);
  EXPECT_TRUE(planar.svg.empty());
  EXPECT_NE(planar.note.find("2-D"), std::string::npos) << planar.note;
}

}  // namespace
}  // namespace simchair::segment_figure_test
