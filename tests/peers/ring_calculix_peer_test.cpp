// Independent peer for k1 (paper Figs. 11-12): the same ring on its feet in
// CalculiX 2.20 (`ccx`), run in a temporary directory, with unit radial and
// vertical loads at a foot, between foot and mid-segment, and at mid-segment.
//
//  - B32R beams with PIPE sections, which ccx expands into 20-node bricks:
//    a 3-D continuum model of the tubes with a shear strain uniform over the
//    section. Against simchair's frame with the same shear kinematics (shear
//    area = A) k_rr, k_zz and k_rz agree within 3 %. simchair as shipped uses
//    Cowper's shear coefficient for a tube (shear area ~0.53 A): 1-8 % softer
//    than the expansion, which is the residual docs/ring-model.md explains.
#include <gtest/gtest.h>

#include "tests/meshes/reference_guide_ring_steel.h"

#include <Eigen/LU>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>

#include "peers/calculix_beam_model.h"
#include "fe/guide_ring_stiffness.h"

namespace simchair {
namespace {

GuideRingSteelParameters ReferenceSteel() { return testing::ReferenceGuideRingSteel(); }

std::filesystem::path TemporaryDirectory(const std::string& name) {
  std::string pattern = (std::filesystem::temp_directory_path() / ("simchair_ring_peer_" + name + "_XXXXXX")).string();
  if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
  return pattern;
}

// k1 (2x2, r z) at the given load points from ccx.
std::map<int, Eigen::Matrix2d> CalculixK1(const GuideRingStiffness& k, const GuideRingSteelParameters& steel,
                                          CalculixBeamElement element, const std::vector<int>& points,
                                          const std::string& name) {
  std::vector<CalculixUnitLoad> loads;
  for (int i : points) {
    const double theta = k.mesh.load_theta_rad[static_cast<size_t>(i)];
    loads.push_back({i, RingRadialUnit(theta)});
    loads.push_back({i, Eigen::Vector3d::UnitZ()});
  }
  const auto dir = TemporaryDirectory(name);
  const std::string dat = RunCalculix(CalculixGuideRingInput(k.mesh, steel, element, loads), dir.string());
  const std::vector<CalculixDisplacementBlock> blocks = ParseCalculixDisplacements(dat);
  EXPECT_EQ(blocks.size(), loads.size());
  std::map<int, Eigen::Matrix2d> result;
  for (size_t p = 0; p < points.size() && 2 * p + 1 < blocks.size(); ++p) {
    const int i = points[p];
    result[i] = CalculixRingK1(blocks[2 * p], blocks[2 * p + 1], k.mesh.load_nodes[static_cast<size_t>(i)] + 1,
                               k.mesh.load_theta_rad[static_cast<size_t>(i)], name);
  }
  std::filesystem::remove_all(dir);
  return result;
}

void Report(const char* label, int i, const Eigen::Matrix2d& ours, const Eigen::Matrix2d& theirs) {
  std::printf("%s point %2d: k_rr %.5g vs %.5g (%+.3f %%), k_zz %.5g vs %.5g (%+.3f %%), k_rz %.4g vs %.4g\n",
              label, i, ours(0, 0), theirs(0, 0), 100 * (ours(0, 0) / theirs(0, 0) - 1), ours(1, 1), theirs(1, 1),
              100 * (ours(1, 1) / theirs(1, 1) - 1), ours(0, 1), theirs(0, 1));
}


// k1 (2x2) of simchair's frame model with every section's shear area scaled:
// scale = 1 is the model itself; shear area = A is the kinematics of ccx's
// brick expansion (a shear strain uniform over the section, no Timoshenko
// shear coefficient); a huge area is Euler-Bernoulli.
std::map<int, Eigen::Matrix2d> FrameK1(const GuideRingStiffness& k, const GuideRingSteelParameters& steel,
                                       const std::vector<int>& points, double shear_area_over_A) {
  FrameStructure s = MakeGuideRingFrameStructure(k.mesh, steel);
  if (shear_area_over_A > 0) {
    for (BeamSection& section : s.sections) {
      section.shear_area_y_m2 = section.shear_area_z_m2 = shear_area_over_A * section.area_m2;
    }
  }
  const LinearStaticSolver solver(AssembleFrameStiffness(s), s.restrained);
  Eigen::MatrixXd f = Eigen::MatrixXd::Zero(s.dof_count(), 2 * static_cast<Eigen::Index>(points.size()));
  for (size_t p = 0; p < points.size(); ++p) {
    const int node = k.mesh.load_nodes[static_cast<size_t>(points[p])];
    const double theta = k.mesh.load_theta_rad[static_cast<size_t>(points[p])];
    f.block<3, 1>(6 * node, 2 * static_cast<Eigen::Index>(p)) = RingRadialUnit(theta);
    f(6 * node + 2, 2 * static_cast<Eigen::Index>(p) + 1) = 1.0;
  }
  const Eigen::MatrixXd u = solver.Solve(f);
  std::map<int, Eigen::Matrix2d> result;
  for (size_t p = 0; p < points.size(); ++p) {
    const int node = k.mesh.load_nodes[static_cast<size_t>(points[p])];
    const double theta = k.mesh.load_theta_rad[static_cast<size_t>(points[p])];
    Eigen::Matrix2d C;
    for (int c = 0; c < 2; ++c) {
      const Eigen::Vector3d un = u.block<3, 1>(6 * node, 2 * static_cast<Eigen::Index>(p) + c);
      C(0, c) = RingRadialUnit(theta).dot(un);
      C(1, c) = un.z();
    }
    result[points[p]] = C.inverse();
  }
  return result;
}

const std::vector<int> kPoints = {0, 10, 30};  // foot, 5 deg, mid-segment (15 deg)

TEST(RingCalculixPeer, B32RPipeWithinThreePercent) {
  const GuideRingSteelParameters steel = ReferenceSteel();
  const GuideRingStiffness k = ComputeGuideRingStiffness(steel);
  // The ccx model: 2.5 deg elements (about one tube diameter, bricks of a
  // sensible aspect ratio) and 16 elements per foot: the brick expansion of
  // the short, thick feet needs them (4 per foot leave it 4 % stiffer).
  GuideRingSteelParameters peer = steel;
  peer.load_points = 7;  // 2.5 deg apart: 0, 5 and 15 deg are points 0, 2, 6
  peer.elements_per_segment = 24;
  peer.elements_per_foot = 16;
  const GuideRingStiffness kp = ComputeGuideRingStiffness(peer);
  const std::vector<int> peer_points = {0, 2, 6};
  const auto ccx = CalculixK1(kp, peer, CalculixBeamElement::kB32RPipe, peer_points, "b32r");
  ASSERT_EQ(ccx.size(), peer_points.size());
  const auto like_for_like = FrameK1(k, steel, kPoints, 1.0);
  for (size_t p = 0; p < kPoints.size(); ++p) {
    const int i = kPoints[p];
    const Eigen::Matrix2d& ours = k.points[static_cast<size_t>(i)].k1_N_per_m;
    const Eigen::Matrix2d& same_shear = like_for_like.at(i);
    const Eigen::Matrix2d& theirs = ccx.at(peer_points[p]);
    Report("simchair     vs B32R", i, ours, theirs);
    Report("simchair As=A vs B32R", i, same_shear, theirs);
    // Same shear kinematics as the expansion: the 3 % peer check.
    EXPECT_NEAR(same_shear(0, 0) / theirs(0, 0), 1.0, 0.03) << i;
    EXPECT_NEAR(same_shear(1, 1) / theirs(1, 1), 1.0, 0.03) << i;
    EXPECT_LT(std::abs(same_shear(0, 1) - theirs(0, 1)), 0.03 * std::sqrt(theirs(0, 0) * theirs(1, 1))) << i;
    // As shipped (Cowper's shear coefficient): softer than the expansion,
    // which cannot represent a tube's shear flexibility, by less than 10 %.
    EXPECT_LT(ours(0, 0), theirs(0, 0)) << i;
    EXPECT_LT(ours(1, 1), theirs(1, 1)) << i;
    EXPECT_NEAR(ours(0, 0) / theirs(0, 0), 1.0, 0.10) << i;
    EXPECT_NEAR(ours(1, 1) / theirs(1, 1), 1.0, 0.10) << i;
  }
}

}  // namespace
}  // namespace simchair
