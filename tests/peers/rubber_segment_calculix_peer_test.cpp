// CalculiX peer of the 3-D insert segment (issue 30; fe/segment_rubber_contact_model.h,
// peers/calculix_segment_model.h): the reference insert's section, coarse
// (element size t/2, contact size t/4), swept straight over a small segment,
// pressed by the spherical head (head_length = 0) along the insert's normal,
// run by simchair and by ccx on the same 15-node wedges (C3D15: our node
// order is ccx's, and ccx's surface-to-surface contact takes C3D15 faces as
// the 2-D peer's expanded CPE6 already shows), compared depth by depth.
//
// Tolerances (the numbers measured are in docs/rubber-model.md and below):
// frictionless 5 % (the acceptance figure) at every depth past the
// first; the first depth has about one contact face in contact on this
// coarse mesh (the contact discretisations differ: simchair's 4 x 3 Gauss
// points on the analytic sphere, augmented; ccx's mortar-like integration on
// the quadratic cap, pure penalty), so it is held to 10 %. With friction 0.5
// the same, to the depth ccx reaches (all of it on this mesh).
#include <chrono>

#include "fe/segment_problem.h"
#include "peers/calculix_segment_model.h"
#include "rubber_calculix_peer.h"

namespace simchair::rubber_peer {
namespace {

constexpr int kSegmentIncrements = 5;
constexpr double kSegmentDepthFraction = 0.25;

// The reference insert in 3-D: 2 deg of the ring (half arc 43.6 mm, about
// twice the contact radius at 25 % depth, 19 mm), a sphere of the head's radius.
IndentationSetup SegmentSetup() {
  Installation inst = Reference();
  HoldDownRingParameters& hd = inst.hold_down_ring;
  PeerControls(&hd.model, hd.insert_thickness_m, 4.0, 2.0);
  hd.model.max_depth_fraction = kSegmentDepthFraction;
  hd.model.depth_increments = kSegmentIncrements;
  hd.model.dimension = RubberModelControls::kSolidDimension;
  hd.model.segment_deg = 1.2;
  hd.head_length_m = 0.0;
  IndentationSetup s = HoldDownInsertSetup(hd);
  s.stepping.adaptive = false;  // rows at i/n, where ccx's curve is resampled
  return s;
}

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

// Both curves (force along the approach, whole head), the differences
// F_simchair / F_ccx - 1 per depth; prints the table for docs/rubber-model.md.
std::vector<double> CompareSegment(bool friction, const std::string& label) {
  IndentationSetup setup = SegmentSetup();
  if (!friction) setup.problem.indenter->contact.friction = 0.0;
  const Log quiet(Log::Level::kQuiet);
  auto start = std::chrono::steady_clock::now();
  const std::unique_ptr<IndentationModel> model = MakeIndentationModel(setup, kSolidIndentationDimension, quiet);
  const auto& solid = dynamic_cast<const SegmentRubberContactModel&>(*model);
  const SegmentRubberProblem problem = solid.problem();
  const IndentationCurve ours = SolveIndentation(setup, *model, kSegmentIncrements, quiet);
  std::printf("%s: %zu section triangles x %zu layers = %d C3D15 wedges, %zu nodes, %zu contact faces; simchair "
              "%.1f s\n", label.c_str(), setup.problem.mesh.triangles.size(), problem.mesh.layer_s_m.size() - 1,
              solid.elements(), problem.mesh.nodes_m.size(), problem.head->contact_faces.size(), Seconds(start));
  std::fflush(stdout);
  // The flat steel beside the insert is not in the ccx deck: no rubber node may reach it.
  const Eigen::VectorXd& u = solid.displacement();
  for (const SegmentObstacle& ob : problem.head->obstacles)
    for (size_t i = 0; i < problem.mesh.nodes_m.size(); ++i) {
      const Eigen::Vector3d X = problem.mesh.nodes_m[i], x = X + u.segment<3>(3 * static_cast<Eigen::Index>(i));
      Eigen::Vector3d n;
      if (ob.shape.SignedDistance(X, ob.centre_m, &n) > 1e-9) {  // not a node on the steel from the start
        EXPECT_GT(ob.shape.SignedDistance(x, ob.centre_m, &n), 0.0) << label << ": node " << i << " on the base";
      }
    }
  start = std::chrono::steady_clock::now();
  CalculixSegmentOptions o;
  o.increments = kSegmentIncrements;
  o.friction = friction;
  const auto dir = TemporaryDirectory("segment_" + std::string(friction ? "mu" : "frictionless"));
  const CalculixSegmentCurve ccx = RunCalculixSegment(problem, o, dir.string());
  std::filesystem::remove_all(dir);
  std::printf("%s: ccx %.1f s\n", label.c_str(), Seconds(start));
  EXPECT_EQ(ccx.time.size(), static_cast<size_t>(kSegmentIncrements));
  EXPECT_EQ(ours.depth_m.size(), static_cast<size_t>(kSegmentIncrements + 1));
  const Eigen::Vector3d approach(setup.approach.x(), setup.approach.y(), 0.0);
  // ccx models the quarter: x 2 for the segment's mirror, x 2 for the section's.
  const double quarters = 2.0 * (setup.half_model ? 2.0 : 1.0);
  std::vector<double> relative;
  for (size_t i = 0; i < ccx.time.size() && i + 1 < ours.depth_m.size(); ++i) {
    const double fa = -ours.force_N[i + 1].dot(approach), fb = -quarters * ccx.force_N[i].dot(approach);
    relative.push_back(fa / fb - 1.0);
    std::printf("%s depth %5.2f mm (%4.1f %%): simchair %9.2f N, ccx %9.2f N, %+6.2f %%\n", label.c_str(),
                ours.depth_m[i + 1] * 1e3, 100.0 * ours.depth_m[i + 1] / setup.rubber_thickness_m, fa, fb,
                100.0 * relative.back());
    EXPECT_GT(fb, 0.0) << label << ": ccx pushes back at depth " << ours.depth_m[i + 1];
  }
  std::fflush(stdout);
  return relative;
}

void ExpectWithinTolerances(const std::vector<double>& relative) {
  ASSERT_EQ(relative.size(), static_cast<size_t>(kSegmentIncrements));
  EXPECT_LT(std::abs(relative[0]), 0.10) << "first depth";
  for (size_t i = 1; i < relative.size(); ++i) EXPECT_LT(std::abs(relative[i]), 0.05) << "depth point " << i + 1;
}

TEST(RubberSegmentCalculixPeer, SphereFrictionless) {
  if (!CcxOnPath()) GTEST_SKIP() << "ccx is not on PATH (Debian package calculix-ccx)";
  ExpectWithinTolerances(CompareSegment(false, "segment mu=0"));
}

TEST(RubberSegmentCalculixPeer, SphereWithFriction) {
  if (!CcxOnPath()) GTEST_SKIP() << "ccx is not on PATH (Debian package calculix-ccx)";
  ASSERT_GT(Reference().hold_down_ring.friction, 0.0);
  ExpectWithinTolerances(CompareSegment(true, "segment mu=0.5"));
}

}  // namespace
}  // namespace simchair::rubber_peer
