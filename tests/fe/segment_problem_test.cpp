// The 3-D segment problem of a section (fe/segment_problem.h) swept along an
// arc about an axis oblique to the section (the hold-down insert on the ring,
// the wheel's axis 30.9 deg off its section's x): the steel beside the insert
// becomes the base plane turned about that axis, on which every bonded node
// lies and above which every other node is; its normal the gradient of its
// distance (central differences).
#include <gtest/gtest.h>

#include <cmath>

#include "fe/indentation.h"
#include "fe/segment_problem.h"
#include "stages/rubber_stage.h"
#include "tests/fe/reference_hold_down_insert.h"

namespace simchair::segment_problem_test {
namespace {

TEST(SegmentProblem, SweptAlongAnObliqueAxisTheSteelBesideTheInsertIsTheRevolvedBasePlane) {
  const IndentationSetup whole = OnWholeSection(HoldDownInsertSetup(testing::CoarseReferenceInsert()));
  const double alpha = 30.944 * M_PI / 180.0;
  SegmentOptions o;
  o.sweep.radius_m = 0.6;   // a small ring, so that the cone is far from a plane over the segment
  o.sweep.half_length_m = 0.05;
  o.sweep.layer_size_m = 0.01;
  o.sweep.contact_layer_size_m = 0.005;
  o.sweep.contact_length_m = 0.02;
  o.sweep.axis_direction = Eigen::Vector2d(-std::cos(alpha), -std::sin(alpha));
  o.sweep.reference_point_m = Eigen::Vector2d(0.0, 0.025);
  const SegmentRubberProblem p = SegmentProblemFromSection(whole.problem, o);
  ASSERT_TRUE(p.head);
  ASSERT_EQ(p.head->obstacles.size(), 1u);
  const SegmentObstacle& base = p.head->obstacles.front();
  ASSERT_EQ(base.shape.shape, RigidHead::Shape::kRevolvedLine);
  std::vector<bool> bonded(p.mesh.nodes_m.size(), false);
  for (const SegmentFace& f : p.mesh.faces)
    if (f.kind == SegmentFaceKind::kBonded)
      for (int k = 0; k < f.node_count; ++k) bonded[f.nodes[k]] = true;
  int on_steel = 0;
  double lowest_free = 1e300;
  for (size_t i = 0; i < p.mesh.nodes_m.size(); ++i) {
    Eigen::Vector3d n;
    const double phi = base.shape.SignedDistance<double>(p.mesh.nodes_m[i], base.centre_m, &n);
    if (bonded[i]) {
      EXPECT_NEAR(phi, 0.0, 1e-12) << i;
      ++on_steel;
    } else {
      lowest_free = std::min(lowest_free, phi);
    }
  }
  EXPECT_GT(on_steel, 10);
  EXPECT_GT(lowest_free, 0.0);   // the rubber is on the steel's outer side
  // The normal is the distance's gradient, away from the axis a unit vector.
  for (const Eigen::Vector3d& x : {Eigen::Vector3d(0.01, 0.004, 0.03), Eigen::Vector3d(-0.02, -0.003, 0.045)}) {
    Eigen::Vector3d n, gradient, unused;
    base.shape.SignedDistance<double>(x, base.centre_m, &n);
    for (int j = 0; j < 3; ++j) {
      const Eigen::Vector3d h = 1e-7 * Eigen::Vector3d::Unit(j);
      gradient(j) = (base.shape.SignedDistance<double>(x + h, base.centre_m, &unused) -
                     base.shape.SignedDistance<double>(x - h, base.centre_m, &unused)) / 2e-7;
    }
    EXPECT_LT((n - gradient).norm(), 1e-7);
    EXPECT_NEAR(n.norm(), 1.0, 1e-12);
  }
}

}  // namespace
}  // namespace simchair::segment_problem_test
