// The whole section from its symmetric half (meshes/whole_section_mesh.h):
// twice the area, the same angles, counter-clockwise triangles, a closed
// boundary whose kinds add up to the whole profile's, the mirror image exact;
// a mesh without a symmetry line is an input error.
#include "meshes/whole_section_mesh.h"

#include <gtest/gtest.h>

#include <map>

#include "core/error.h"

namespace simchair::whole_section_mesh_test {
namespace {

// The reference insert's half (60 x 25 mm), t/4 away from the head, t/12 within 10 mm of it.
TriangleMesh6 HalfInsert() {
  const MeshSizing sizing{0.025 / 4.0, 0.025 / 12.0, Eigen::Vector2d(0.0, 0.025), 0.010};
  return MeshRubberSection(RectangularInsertHalfProfile(0.030, 0.025), sizing);
}

double SignedTriangleArea(const TriangleMesh6& m, const std::array<int, 6>& t) {
  const Eigen::Vector2d a = m.nodes_m[t[1]] - m.nodes_m[t[0]], b = m.nodes_m[t[2]] - m.nodes_m[t[0]];
  return 0.5 * (a.x() * b.y() - a.y() * b.x());
}

TEST(WholeSectionMesh, IsTheHalfAndItsMirrorImageJoinedOnTheSymmetryLine) {
  const TriangleMesh6 half = HalfInsert();
  const TriangleMesh6 whole = WholeSectionFromHalf(half);
  EXPECT_NEAR(whole.Area_m2(), 2.0 * half.Area_m2(), 1e-15);
  EXPECT_NEAR(whole.Area_m2(), 0.060 * 0.025, 1e-12);
  EXPECT_DOUBLE_EQ(whole.MinimumAngle_deg(), half.MinimumAngle_deg());
  ASSERT_EQ(whole.triangles.size(), 2 * half.triangles.size());
  int on_line = 0;
  for (const auto& x : half.nodes_m) on_line += x.x() == 0.0;
  EXPECT_EQ(whole.nodes_m.size(), 2 * half.nodes_m.size() - on_line);
  for (const auto& t : whole.triangles) EXPECT_GT(SignedTriangleArea(whole, t), 0.0);
  // Triangle k + n is triangle k mirrored, node for node (corners 0 2 1).
  const size_t n = half.triangles.size();
  for (size_t k = 0; k < n; ++k) {
    const Eigen::Vector2d a = half.nodes_m[half.triangles[k][1]], b = whole.nodes_m[whole.triangles[n + k][2]];
    EXPECT_EQ(a.x(), -b.x());
    EXPECT_EQ(a.y(), b.y());
  }
  // Closed boundary: every boundary corner node starts one edge and ends one;
  // no symmetry edge left; bonded and free lengths twice the half's.
  std::map<int, int> starts, ends;
  std::map<ProfileEdgeKind, double> half_length, whole_length;
  for (const auto& e : half.boundary)
    half_length[e.kind] += (half.nodes_m[e.nodes[2]] - half.nodes_m[e.nodes[0]]).norm();
  for (const auto& e : whole.boundary) {
    EXPECT_NE(e.kind, ProfileEdgeKind::kSymmetry);
    ++starts[e.nodes[0]];
    ++ends[e.nodes[2]];
    whole_length[e.kind] += (whole.nodes_m[e.nodes[2]] - whole.nodes_m[e.nodes[0]]).norm();
  }
  EXPECT_EQ(starts, ends);
  for (const auto& [node, count] : starts) EXPECT_EQ(count, 1) << node;
  EXPECT_NEAR(whole_length[ProfileEdgeKind::kBonded], 2.0 * half_length[ProfileEdgeKind::kBonded], 1e-15);
  EXPECT_NEAR(whole_length[ProfileEdgeKind::kFree], 2.0 * half_length[ProfileEdgeKind::kFree], 1e-15);
  EXPECT_NEAR(whole_length[ProfileEdgeKind::kBonded], 0.060, 1e-12);
  EXPECT_NEAR(whole_length[ProfileEdgeKind::kFree], 0.060 + 2 * 0.025, 1e-12);
  // The domain on the left of every boundary edge: the edge's left normal
  // points into a triangle that has the edge.
  for (const auto& e : whole.boundary) {
    const Eigen::Vector2d a = whole.nodes_m[e.nodes[0]], b = whole.nodes_m[e.nodes[2]];
    const Eigen::Vector2d inward = Eigen::Vector2d(-(b - a).y(), (b - a).x()), mid = 0.5 * (a + b);
    bool found = false;
    for (const auto& t : whole.triangles) {
      int shared = 0;
      for (int c = 0; c < 3; ++c) shared += t[c] == e.nodes[0] || t[c] == e.nodes[2];
      if (shared != 2) continue;
      const Eigen::Vector2d centroid =
          (whole.nodes_m[t[0]] + whole.nodes_m[t[1]] + whole.nodes_m[t[2]]) / 3.0;
      EXPECT_GT((centroid - mid).dot(inward), 0.0);
      found = true;
    }
    EXPECT_TRUE(found);
  }
}

TEST(WholeSectionMesh, AHalfWithoutSymmetryLineIsAnInputError) {
  MeshSizing s;
  s.element_size_m = s.contact_element_size_m = 0.01;
  const TriangleMesh6 full = MeshRubberSection(RectangularInsertProfile(0.060, 0.025), s);
  try {
    WholeSectionFromHalf(full);
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no symmetry edge"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace simchair::whole_section_mesh_test
