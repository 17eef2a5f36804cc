// CGAL meshes of the rubber cross-sections (meshes/rubber_section_mesh.h):
// they cover the profile exactly, respect the angle bound and the graded size
// bound, tag the boundary by what it is attached to, and bad profiles are
// clear input errors.
#include "meshes/rubber_section_mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/error.h"

namespace simchair::rubber_section_mesh_test {
namespace {

MeshSizing InsertSizing() {
  MeshSizing s;
  s.element_size_m = 0.025 / 6.0;
  s.contact_element_size_m = 0.025 / 20.0;
  s.contact_centre_m = Eigen::Vector2d(0.0, 0.025);
  s.contact_radius_m = 0.012;
  return s;
}

TEST(RubberSectionMesh, HalfInsertCoversTheProfileWithGoodAngles) {
  const RubberProfile p = RectangularInsertHalfProfile(0.030, 0.025);
  const TriangleMesh6 mesh = MeshRubberSection(p, InsertSizing());
  EXPECT_NEAR(mesh.Area_m2(), 0.030 * 0.025, 1e-12);
  EXPECT_GE(mesh.MinimumAngle_deg(), 24.9);
  // Mid-side nodes halfway between the corners.
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k)
      EXPECT_LT((mesh.nodes_m[t[3 + k]] - 0.5 * (mesh.nodes_m[t[k]] + mesh.nodes_m[t[(k + 1) % 3]])).norm(), 1e-15);
  // Boundary tags: the base is bonded, x = 0 symmetry, the rest free; lengths add up.
  double bonded = 0.0, symmetry = 0.0, free = 0.0;
  for (const auto& e : mesh.boundary) {
    const Eigen::Vector2d a = mesh.nodes_m[e.nodes[0]], b = mesh.nodes_m[e.nodes[2]];
    const double len = (b - a).norm();
    switch (e.kind) {
      case ProfileEdgeKind::kBonded:
        EXPECT_NEAR(a.y(), 0.0, 1e-15);
        bonded += len;
        break;
      case ProfileEdgeKind::kSymmetry:
        EXPECT_NEAR(a.x(), 0.0, 1e-15);
        symmetry += len;
        break;
      case ProfileEdgeKind::kFree:
        free += len;
        break;
    }
  }
  EXPECT_NEAR(bonded, 0.030, 1e-12);
  EXPECT_NEAR(symmetry, 0.025, 1e-12);
  EXPECT_NEAR(free, 0.030 + 0.025, 1e-12);
}

TEST(RubberSectionMesh, GradedSizeIsFineAtTheContactAndCoarseAway) {
  const MeshSizing sizing = InsertSizing();
  const TriangleMesh6 mesh = MeshRubberSection(RectangularInsertHalfProfile(0.030, 0.025), sizing);
  double max_near = 0.0, max_far = 0.0;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector2d c = (mesh.nodes_m[t[0]] + mesh.nodes_m[t[1]] + mesh.nodes_m[t[2]]) / 3.0;
    double longest = 0.0;
    for (int k = 0; k < 3; ++k) longest = std::max(longest, (mesh.nodes_m[t[k]] - mesh.nodes_m[t[(k + 1) % 3]]).norm());
    EXPECT_LE(longest, sizing.SizeAt(c) * (1.0 + 1e-9));
    if ((c - sizing.contact_centre_m).norm() < sizing.contact_radius_m) max_near = std::max(max_near, longest);
    else max_far = std::max(max_far, longest);
  }
  EXPECT_LE(max_near, sizing.contact_element_size_m * (1.0 + 1e-9));
  EXPECT_GT(max_far, 2.0 * sizing.contact_element_size_m);  // graded, not uniformly fine
}

TEST(RubberSectionMesh, AnnularSectorIsBondedOnTheTube) {
  const double ri = 0.05715, t = 0.020;
  const RubberProfile p = AnnularSectorProfile(ri, t, -0.5 * std::numbers::pi, 0.5 * std::numbers::pi, 0.002);
  MeshSizing s;
  s.element_size_m = t / 4.0;
  s.contact_element_size_m = t / 10.0;
  s.contact_centre_m = Eigen::Vector2d(ri + t, 0.0);
  s.contact_radius_m = 0.02;
  const TriangleMesh6 mesh = MeshRubberSection(p, s);
  EXPECT_NEAR(mesh.Area_m2(), std::abs(SignedArea(p.vertices_m)), 1e-12);
  EXPECT_GE(mesh.MinimumAngle_deg(), 24.9);
  for (const auto& e : mesh.boundary) {
    if (e.kind != ProfileEdgeKind::kBonded) continue;
    // On the chords of the tube circle: within the sagitta c^2 / (8 r) inside it.
    const double sagitta = 0.002 * 0.002 / (8.0 * ri);
    for (int k : e.nodes) {
      EXPECT_LE(mesh.nodes_m[k].norm(), ri + 1e-12);
      EXPECT_GE(mesh.nodes_m[k].norm(), ri - sagitta);
    }
  }
}

TEST(RubberProfiles, SelfIntersectingProfileIsAnInputError) {
  const std::vector<Eigen::Vector2d> bow_tie = {{0, 0}, {0.02, 0.02}, {0.02, 0}, {0, 0.02}};
  auto on_base = [](const Eigen::Vector2d& x, const void*) { return std::abs(x.y()) < 1e-12; };
  try {
    UserProfile(bow_tie, "hold_down_ring.model.profile", on_base, nullptr);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("self-intersecting"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("hold_down_ring.model.profile"), std::string::npos) << e.what();
  }
}

TEST(RubberProfiles, UserProfileIsOrientedAndTagged) {
  // Clockwise trapezoid: reoriented; its base y = 0 is bonded.
  const std::vector<Eigen::Vector2d> trapezoid = {{0, 0}, {0.005, 0.02}, {0.035, 0.02}, {0.04, 0}};
  auto on_base = [](const Eigen::Vector2d& x, const void*) { return std::abs(x.y()) < 1e-12; };
  const RubberProfile p = UserProfile(trapezoid, "profile", on_base, nullptr);
  EXPECT_GT(SignedArea(p.vertices_m), 0.0);
  int bonded = 0;
  for (auto k : p.edge_kinds) bonded += k == ProfileEdgeKind::kBonded;
  EXPECT_EQ(bonded, 1);
}

TEST(RubberProfiles, ZeroThicknessIsAnInputError) {
  EXPECT_THROW(RectangularInsertHalfProfile(0.03, 0.0), InputError);
  EXPECT_THROW(AnnularSectorProfile(0.05, 0.0, -1.0, 1.0, 0.002), InputError);
  try {
    RectangularInsertProfile(0.06, 0.0);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("insert thickness = 0"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace simchair::rubber_section_mesh_test
