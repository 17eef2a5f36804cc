// The cushion offsets +e and -e are mirror images (fe/indentation_mirror.h):
// the stage solves -e and writes +e as its mirror. Checked here: the mirror
// of a curve and of a deformed grid (orientation kept); a cushion solved
// independently at +e, on its own mesh, agrees with the mirror of -e within
// the meshes' discretisation difference, with friction; the stage's table
// has the +e block equal to the -e block with F_v and the angle mirrored; a
// user's profile (not symmetric in general) is solved at every offset.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>

#include "core/installation.h"
#include "core/spring_table.h"
#include "fe/indentation.h"
#include "fe/indentation_mirror.h"
#include "stages/rubber_stage.h"
#include "stages/table_contract.h"
#include "tests/support/vtk_grids.h"

namespace simchair::rubber_stage_mirror_test {
namespace {

const std::filesystem::path kReference =
    std::filesystem::path(SIMCHAIR_SOURCE_DIR) / "data/reference/saloberkopf-like.toml";

Installation Reference() { return LoadInstallation(kReference); }

// The reference cushion, friction 0.5, on a mesh coarse enough for a test.
GuideRingParameters CoarseCushion() {
  GuideRingParameters gr = Reference().guide_ring;
  gr.model.element_size_m = gr.cushion_thickness_m / 2.0;
  gr.model.contact_element_size_m = gr.cushion_thickness_m / 5.0;
  gr.model.max_depth_fraction = 0.3;
  gr.model.depth_increments = 6;
  return gr;
}

// Linear interpolation of a curve's force at depth d.
Eigen::Vector3d ForceAt(const IndentationCurve& c, double d) {
  for (size_t i = 1; i < c.depth_m.size(); ++i)
    if (c.depth_m[i] >= d) {
      const double w = (d - c.depth_m[i - 1]) / (c.depth_m[i] - c.depth_m[i - 1]);
      return (1.0 - w) * c.force_N[i - 1] + w * c.force_N[i];
    }
  return c.force_N.back();
}

TEST(IndentationMirror, CurveNegatesTheForcesYComponentOnly) {
  IndentationCurve c;
  c.depth_m = {0.0, 1e-3};
  c.force_N = {Eigen::Vector3d::Zero(), Eigen::Vector3d(120.0, -7.5, 0.0)};
  c.contact_width_m = {0.0, 4e-3};
  c.newton_iterations = 9;
  const IndentationCurve m = MirroredAcrossXAxis(c);
  EXPECT_EQ(m.depth_m, c.depth_m);
  EXPECT_EQ(m.contact_width_m, c.contact_width_m);
  EXPECT_EQ(m.newton_iterations, 9);
  EXPECT_EQ(m.force_N[1], Eigen::Vector3d(120.0, 7.5, 0.0));
}

TEST(IndentationMirror, GridKeepsItsCellsCounterClockwiseAndMirrorsVectors) {
  VtkUnstructuredGrid g = testing::OneQuadraticTriangle(3.0);
  g.point_data.push_back({"displacement_m", Eigen::MatrixXd::Constant(6, 3, 0.25)});
  const VtkUnstructuredGrid m = MirroredAcrossXAxis(g);
  const auto& c = m.cells[0];
  auto p = [&](int i) { return Eigen::Vector2d(m.points(c[i], 0), m.points(c[i], 1)); };
  const Eigen::Vector2d e1 = p(1) - p(0), e2 = p(2) - p(0);
  EXPECT_GT(e1.x() * e2.y() - e1.y() * e2.x(), 0.0) << "counter-clockwise after the reflection";
  // Each mid-side node still between the corners it belongs to (VTK order 01, 12, 20).
  EXPECT_TRUE(p(3).isApprox(0.5 * (p(0) + p(1))));
  EXPECT_TRUE(p(4).isApprox(0.5 * (p(1) + p(2))));
  EXPECT_TRUE(p(5).isApprox(0.5 * (p(2) + p(0))));
  EXPECT_EQ(m.point_data[0].values(0, 1), -0.25);
  EXPECT_EQ(m.point_data[0].values(0, 0), 0.25);
  EXPECT_EQ(m.cell_data[0].values(0, 0), 3.0);
}

// The symmetry the stage relies on, shown by solving both sides: two
// independent meshes (CGAL meshes the sector about each first-contact
// direction) differ by their discretisation only.
TEST(IndentationMirror, CushionAtPlusOffsetIsTheMirrorOfMinusOffsetWithFriction) {
  const GuideRingParameters gr = CoarseCushion();
  const Log quiet(Log::Level::kQuiet);
  const double e = 0.02;
  const IndentationCurve minus = RunIndentation(GuideRingCushionSetup(gr, -e), gr.model.depth_increments, quiet);
  const IndentationCurve plus = RunIndentation(GuideRingCushionSetup(gr, e), gr.model.depth_increments, quiet);
  const IndentationCurve mirror = MirroredAcrossXAxis(minus);
  ASSERT_GE(plus.depth_m.size(), 4u);
  double worst = 0.0;
  for (size_t i = 1; i < plus.depth_m.size(); ++i) {
    if (plus.depth_m[i] < 0.1 * plus.depth_m.back()) continue;  // first contact edges: discretisation
    const Eigen::Vector3d f = ForceAt(mirror, plus.depth_m[i]);
    worst = std::max(worst, (f - plus.force_N[i]).norm() / plus.force_N[i].norm());
    // The sign of the vertical force is what the reflection changes.
    EXPECT_GT(f.y() * plus.force_N[i].y(), 0.0) << "depth " << plus.depth_m[i];
    EXPECT_LT(f.y() * ForceAt(minus, plus.depth_m[i]).y(), 0.0) << "depth " << plus.depth_m[i];
  }
  // Measured 1.08 % on this coarse mesh (0.26 % on the reference's, whose
  // contact elements are half as long); a broken symmetry (a sector not
  // centred on the contact, friction's sign) is tens of %.
  EXPECT_LT(worst, 0.02);
}

TEST(IndentationMirror, RotationKeepsTheCellsOrderAndTurnsVectors) {
  VtkUnstructuredGrid g;
  g.points.resize(3, 3);
  g.points << 0, 0, 0, 1, 0, 0, 0, 1, 0;
  g.cells = {{0, 1, 2}};
  g.cell_types = {VtkCellType::kTriangle};
  g.point_data.push_back({"displacement_m", Eigen::MatrixXd::Zero(3, 3)});
  g.point_data[0].values.row(1) << 0.5, 0.0, 0.25;
  const Eigen::Matrix2d R = (Eigen::Matrix2d() << 0.0, -1.0, 1.0, 0.0).finished();  // +90 deg
  const VtkUnstructuredGrid m = TransformedInPlane(g, R);
  EXPECT_EQ(m.cells[0], g.cells[0]);
  EXPECT_TRUE(m.points.row(1).isApprox(Eigen::RowVector3d(0.0, 1.0, 0.0)));
  EXPECT_TRUE(m.point_data[0].values.row(1).isApprox(Eigen::RowVector3d(0.0, 0.5, 0.25)));
}

// Offset 0 of the generated section is symmetric about the tube's horizontal
// axis: the stage solves its half (turned so that the symmetry line is
// x = 0). Against the whole section solved on its own mesh, with friction.
TEST(IndentationMirror, CushionSymmetricHalfAtOffsetZeroIsTheWholeSection) {
  GuideRingParameters gr = CoarseCushion();
  gr.model.contact_element_size_m = Reference().guide_ring.model.contact_element_size_m;  // the reference's contact zone
  const GuideRingCushionInputs in = GuideRingCushionInputs::From(gr);
  const Log quiet(Log::Level::kQuiet);
  const IndentationSetup half_setup = GuideRingCushionSetup(in, 0.0, true);
  const IndentationSetup whole_setup = GuideRingCushionSetup(in, 0.0, false);
  EXPECT_TRUE(half_setup.half_model);
  EXPECT_LT(half_setup.problem.mesh.triangles.size(), 0.6 * whole_setup.problem.mesh.triangles.size());
  const IndentationCurve half = RunIndentation(half_setup, gr.model.depth_increments, quiet);
  const IndentationCurve whole = RunIndentation(whole_setup, gr.model.depth_increments, quiet);
  ASSERT_GE(half.depth_m.size(), 4u);
  double worst = 0.0;
  for (size_t i = 1; i < half.depth_m.size(); ++i) {
    EXPECT_EQ(half.force_N[i].y(), 0.0);                  // the halves' vertical forces cancel
    EXPECT_GT(half.force_N[i].x(), 0.0) << "pushes the arm away from the tube, in the section's axes";
    if (half.depth_m[i] < 0.1 * half.depth_m.back()) continue;
    const Eigen::Vector3d f = ForceAt(whole, half.depth_m[i]);
    EXPECT_LT(std::abs(f.y()), 0.01 * f.x()) << "the whole section's vertical force is its mesh's asymmetry";
    worst = std::max(worst, std::abs(half.force_N[i].x() / f.x() - 1.0));
  }
  std::printf("symmetric half against the whole section: worst %.3f %% past 10 %% of the depth\n", 100.0 * worst);
  // Measured 0.29 % with the reference's contact elements (1.7 % with the
  // coarse ones: the two meshes' discretisations); 0.25 % on the reference's
  // whole mesh past its first row. A wrong symmetry condition or a force not
  // turned back is tens of %.
  EXPECT_LT(worst, 0.01);
}

SpringTable RunCushionTable(const GuideRingParameters& gr, const std::filesystem::path& dir) {
  Installation inst = Reference();
  inst.hold_down_ring.model.element_size_m = inst.hold_down_ring.insert_thickness_m / 2.0;
  inst.hold_down_ring.model.contact_element_size_m = inst.hold_down_ring.insert_thickness_m / 4.0;
  inst.hold_down_ring.model.max_depth_fraction = 0.1;
  inst.hold_down_ring.model.depth_increments = 2;
  inst.guide_ring = gr;
  std::filesystem::remove_all(dir);
  RunRubberStage(inst, dir, Log(Log::Level::kQuiet), 2);
  return ReadSpringTable(dir / GuideRingCushionContract().file, GuideRingCushionContract().ReadOptions());
}

TEST(RubberStage, PlusOffsetBlockIsTheMirrorOfTheMinusOffsetBlock) {
  GuideRingParameters gr = CoarseCushion();
  gr.model.max_depth_fraction = 0.15;
  gr.approach_offsets_m = {0.02, -0.02, 0.0};  // any order: the table's is sorted
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "rubber_stage_mirror";
  const SpringTable t = RunCushionTable(gr, dir);
  const Eigen::Index rows = t.values.rows() / 3;
  ASSERT_GE(rows, 3);
  for (Eigen::Index i = 0; i < rows; ++i) {
    const auto minus = t.values.row(i), plus = t.values.row(2 * rows + i);
    EXPECT_EQ(minus(0), -0.02);
    EXPECT_EQ(plus(0), 0.02);
    EXPECT_EQ(plus(1), minus(1));   // depth
    EXPECT_EQ(plus(2), minus(2));   // F_h
    EXPECT_EQ(plus(3), -minus(3));  // F_v
    EXPECT_EQ(plus(4), minus(4));   // F_res
    if (i > 0) {
      EXPECT_NEAR(plus(5), 180.0 - minus(5), 1e-9);  // alpha, from the vertical
    }
    EXPECT_EQ(plus(6), minus(6));   // contact width
  }
  EXPECT_TRUE(std::filesystem::exists(dir / "guide_ring_cushion_offset_2.pvd"));
  EXPECT_TRUE(std::filesystem::exists(dir / "guide_ring_cushion_offset_2_001.vtu"));
  std::filesystem::remove_all(dir);
}

TEST(RubberStage, UserProfileIsSolvedAtEveryOffset) {
  GuideRingParameters gr = CoarseCushion();
  gr.model.max_depth_fraction = 0.1;
  gr.approach_offsets_m = {-0.02, 0.02};
  // The reference tube's outer half annulus as a polygon, but cut lower at
  // the bottom than at the top: no longer symmetric about the horizontal.
  const double ri = TubeOuterRadius_m(gr.steel.ring_section), ro = ri + gr.cushion_thickness_m;
  std::vector<Eigen::Vector2d> profile;
  const double pi = std::numbers::pi;
  for (int k = 0; k <= 16; ++k) profile.push_back(ri * Eigen::Vector2d(std::cos(-0.7 * pi / 2 + k * 0.85 * pi / 16),
                                                                        std::sin(-0.7 * pi / 2 + k * 0.85 * pi / 16)));
  for (int k = 16; k >= 0; --k) profile.push_back(ro * Eigen::Vector2d(std::cos(-0.7 * pi / 2 + k * 0.85 * pi / 16),
                                                                        std::sin(-0.7 * pi / 2 + k * 0.85 * pi / 16)));
  gr.model.profile_m = profile;
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "rubber_stage_user_profile";
  const SpringTable t = RunCushionTable(gr, dir);
  const Eigen::Index rows = t.values.rows() / 2;
  // Both solved: the two blocks' forces are not exact mirrors (the meshes and
  // the section differ), though close.
  const auto minus = t.values.row(rows - 1), plus = t.values.row(2 * rows - 1);
  EXPECT_NE(plus(3), -minus(3));
  EXPECT_NEAR(plus(4), minus(4), 0.2 * minus(4));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace simchair::rubber_stage_mirror_test
