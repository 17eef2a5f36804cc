// Support for the three CalculiX peer programs of the 3-D insert segment
// (tests/peers/rubber_segment_calculix_peer_test.cpp frictionless,
// rubber_segment_calculix_friction_peer_test.cpp with mu = 0.5,
// rubber_segment_calculix_compressible_peer_test.cpp frictionless at
// K = 10 mu), split so that ctest runs their ccx models in parallel and each
// stays under 90 s.
//
// The reference insert's section, coarse (element size t/2, contact size
// t/4: 92 triangles), swept straight over a 1.2 deg segment (half arc 26.2 mm
// in 5 layers: 460 wedges, 1583 nodes, 75 contact faces), pressed by the
// spherical head (head_length = 0) along the insert's normal to 25 % of the
// thickness in 5 increments, run by simchair (fe/segment_rubber_contact_model.h)
// and by ccx on the same 15-node wedges (peers/calculix_segment_model.h:
// C3D15, whose node order is ours; ccx's surface-to-surface contact takes
// C3D15 faces, as the planar peer's CPE6, expanded to C3D15, already shows),
// compared depth by depth (force along the approach, whole head).
#pragma once

#include <chrono>

#include "fe/segment_problem.h"
#include "peers/calculix_segment_model.h"
#include "rubber_calculix_peer.h"

namespace simchair::rubber_peer {

constexpr int kSegmentIncrements = 5;
constexpr double kSegmentDepthFraction = 0.25;

// The reference insert in 3-D: 1.2 deg of the ring (half arc 26.2 mm, beyond
// the contact radius at 25 % depth, sqrt(2 R d) = 19.4 mm), a sphere of the
// head's radius. Small, so that ccx runs in about a minute.
// `refine` divides both element sizes (2: the halved mesh, t/4 and t/8).
inline IndentationSetup SegmentSetup(double refine = 1.0) {
  Installation inst = Reference();
  HoldDownRingParameters& hd = inst.hold_down_ring;
  PeerControls(&hd.model, hd.insert_thickness_m, 4.0 * refine, 2.0 * refine);
  hd.model.max_depth_fraction = kSegmentDepthFraction;
  hd.model.depth_increments = kSegmentIncrements;
  hd.model.dimension = RubberModelControls::kSolidDimension;
  hd.model.segment_deg = 1.2;
  hd.model.sweep = RubberModelControls::kStraightSweep;   // the quarter model (half section, straight)
  hd.head_length_m = 0.0;
  IndentationSetup s = HoldDownInsertSetup(hd);
  s.stepping.adaptive = false;  // rows at i/n, where ccx's curve is resampled
  return s;
}

inline double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

// Both curves (force along the approach, whole head), the differences
// F_simchair / F_ccx - 1 per depth; prints the table for docs/rubber-model.md.
// bulk_over_shear > 0 replaces the rubber's K/mu (725 in the reference).
inline std::vector<double> CompareSegment(bool friction, const std::string& label, double bulk_over_shear = 0.0,
                                          double refine = 1.0) {
  IndentationSetup setup = SegmentSetup(refine);
  if (!friction) setup.problem.indenter->contact.friction = 0.0;
  HyperelasticMaterial& rubber = setup.problem.material;
  if (bulk_over_shear > 0.0) rubber.bulk_modulus_Pa = bulk_over_shear * rubber.ShearModulus_Pa();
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

// Past the first two depths (5 and 10 % of the thickness: a contact radius of
// 8.7 and 12.2 mm, under two contact faces of 6.25 mm, where the contact
// discretisations differ most: simchair's 4 x 3 Gauss points per face on the
// analytic sphere with augmentation against ccx's integration of the faces
// on the quadratic cap, pure penalty) within `tolerance`; those two within 10 %.
// `first_two`: the tolerance at the first two depths (on the coarse mesh the
// contact zone spans too few faces there; the halved mesh needs no exception).
inline void ExpectWithinTolerances(const std::vector<double>& relative, double tolerance, double first_two = 0.10) {
  ASSERT_EQ(relative.size(), static_cast<size_t>(kSegmentIncrements));
  for (size_t i = 0; i < relative.size(); ++i)
    EXPECT_LT(std::abs(relative[i]), i < 2 ? first_two : tolerance) << "depth point " << i + 1;
}

}  // namespace simchair::rubber_peer
