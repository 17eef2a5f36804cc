// The guide ring's beam mesh: nodes exactly at the load points, symmetric
// segments, feet at the right places, bad parameters rejected.
#include "meshes/guide_ring_mesh.h"

#include <gtest/gtest.h>

#include "tests/meshes/reference_guide_ring_steel.h"

#include <cmath>
#include <numbers>
#include <set>

#include "core/error.h"

namespace simchair::guide_ring_mesh_test {
namespace {

constexpr double kPi = std::numbers::pi;

GuideRingSteelParameters ReferenceSteel() { return testing::ReferenceGuideRingSteel(); }

TEST(GuideRingMesh, LoadPointsAreNodes) {
  GuideRingSteelParameters steel = ReferenceSteel();
  steel.load_points = 7;  // 2.5 deg apart: not on the 1.25 deg grid's every node
  const GuideRingBeamMesh mesh = MakeGuideRingBeamMesh(steel);
  ASSERT_EQ(mesh.load_nodes.size(), 7u);
  for (size_t i = 0; i < mesh.load_nodes.size(); ++i) {
    const double theta = mesh.load_theta_rad[i];
    EXPECT_NEAR(theta, i * (kPi / 12.0) / 6.0, 1e-15);
    const Eigen::Vector3d p = mesh.p_R_nodes.row(mesh.load_nodes[i]).transpose();
    EXPECT_NEAR((p - 2.2 * RingRadialUnit(theta)).norm(), 0.0, 1e-12) << i;
  }
  EXPECT_EQ(mesh.load_nodes.front(), mesh.foot_ring_nodes.front());
}

TEST(GuideRingMesh, CountsAndElementLengths) {
  GuideRingSteelParameters steel = ReferenceSteel();
  steel.load_points = 2;  // only a foot and mid-segment: the grid decides
  const GuideRingBeamMesh mesh = MakeGuideRingBeamMesh(steel);
  EXPECT_EQ(mesh.ring_elements_per_segment, 24);
  EXPECT_EQ(mesh.ring_node_count, 24 * 12);
  EXPECT_EQ(mesh.node_count(), 24 * 12 + 12 * 4);
  EXPECT_EQ(mesh.elements.size(), static_cast<size_t>(24 * 12 + 12 * 4));
  // Reference: 31 load points 0.5 deg apart split every 1.25 deg interval.
  const GuideRingBeamMesh reference = MakeGuideRingBeamMesh(ReferenceSteel());
  EXPECT_EQ(reference.ring_elements_per_segment, 60);
  const double max_angle = 2.0 * kPi / 12.0 / 24.0;
  for (const auto& e : mesh.elements) {
    const double L = (mesh.p_R_nodes.row(e.node_2) - mesh.p_R_nodes.row(e.node_1)).norm();
    if (e.member == GuideRingBeamMesh::Member::kRing) {
      EXPECT_LE(L, 2.0 * 2.2 * std::sin(max_angle / 2.0) * (1.0 + 1e-12));
    } else {
      EXPECT_NEAR(L, 0.45 / 4.0, 1e-12);
    }
  }
}

TEST(GuideRingMesh, SegmentsAreSymmetricAndRepeat) {
  GuideRingSteelParameters steel = ReferenceSteel();
  steel.load_points = 5;
  steel.elements_per_segment = 17;  // odd, and not matching the load points
  const GuideRingBeamMesh mesh = MakeGuideRingBeamMesh(steel);
  const double segment = 2.0 * kPi / steel.feet;
  const int per = mesh.ring_elements_per_segment;
  // Mirror symmetry about mid-segment: theta -> segment - theta maps nodes to nodes.
  std::vector<double> in_segment(mesh.ring_node_theta_rad.begin(), mesh.ring_node_theta_rad.begin() + per);
  for (double t : in_segment) {
    const double mirrored = segment - t;
    bool found = std::abs(mirrored - segment) < 1e-12;  // foot 1
    for (double u : in_segment) found = found || std::abs(u - mirrored) < 1e-12;
    EXPECT_TRUE(found) << t;
  }
  // Every segment is segment 0 rotated.
  for (int s = 1; s < steel.feet; ++s) {
    for (int p = 0; p < per; ++p) {
      EXPECT_NEAR(mesh.ring_node_theta_rad[static_cast<size_t>(s * per + p)],
                  s * segment + in_segment[static_cast<size_t>(p)], 1e-12);
    }
  }
}

TEST(GuideRingMesh, FeetRiseVerticallyToSupports) {
  const GuideRingBeamMesh mesh = MakeGuideRingBeamMesh(ReferenceSteel());
  ASSERT_EQ(mesh.support_nodes.size(), 12u);
  std::set<int> unique(mesh.support_nodes.begin(), mesh.support_nodes.end());
  EXPECT_EQ(unique.size(), 12u);
  for (int f = 0; f < 12; ++f) {
    const Eigen::Vector3d ring = mesh.p_R_nodes.row(mesh.foot_ring_nodes[static_cast<size_t>(f)]).transpose();
    const Eigen::Vector3d top = mesh.p_R_nodes.row(mesh.support_nodes[static_cast<size_t>(f)]).transpose();
    EXPECT_NEAR((top - ring - Eigen::Vector3d(0, 0, 0.45)).norm(), 0.0, 1e-12);
    EXPECT_NEAR(std::atan2(ring.y(), ring.x()), std::remainder(f * kPi / 6.0, 2.0 * kPi), 1e-12);
  }
}

TEST(GuideRingMesh, FullSegmentLoadPointsEndAtTheNextFoot) {
  GuideRingSteelParameters steel = ReferenceSteel();
  steel.load_points = 9;
  const GuideRingBeamMesh mesh = MakeGuideRingBeamMesh(steel, {.full_segment_load_points = true});
  EXPECT_EQ(mesh.load_nodes.front(), mesh.foot_ring_nodes[0]);
  EXPECT_EQ(mesh.load_nodes.back(), mesh.foot_ring_nodes[1]);
}

TEST(GuideRingMesh, BadParametersNameTheKey) {
  const auto expect_error = [](GuideRingSteelParameters steel, const std::string& key) {
    try {
      MakeGuideRingBeamMesh(steel);
      ADD_FAILURE() << "accepted bad " << key;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("[guide_ring.steel]." + key), std::string::npos) << e.what();
    }
  };
  GuideRingSteelParameters s = ReferenceSteel();
  s.feet = 2;
  expect_error(s, "feet");
  s = ReferenceSteel();
  s.radius_m = -1.0;
  expect_error(s, "radius");
  s = ReferenceSteel();
  s.foot_length_m = 0.0;
  expect_error(s, "foot_length");
  s = ReferenceSteel();
  s.load_points = 1;
  expect_error(s, "load_points");
  s = ReferenceSteel();
  s.elements_per_segment = 0;
  expect_error(s, "elements_per_segment");
  s = ReferenceSteel();
  s.elements_per_foot = 0;
  expect_error(s, "elements_per_foot");
}

}  // namespace
}  // namespace simchair::guide_ring_mesh_test
