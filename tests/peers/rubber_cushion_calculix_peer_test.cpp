// CalculiX peer of the guide-ring cushion curve, frictionless (tests/peers/rubber_calculix_peer.h
// says what is compared and why the tolerance is 5 %).
#include "rubber_calculix_peer.h"

namespace simchair::rubber_peer {
namespace {

TEST(RubberCalculixPeer, GuideRingCushionCentreFrictionless) {
  if (!CcxOnPath()) GTEST_SKIP() << "ccx is not on PATH (Debian package calculix-ccx)";
  Installation inst = Reference();
  PeerControls(&inst.guide_ring.model, inst.guide_ring.cushion_thickness_m, 4.0, 2.0);
  const Comparison c = Compare(GuideRingCushionSetup(inst.guide_ring, 0.0), false, "cushion offset 0 mu=0");
  EXPECT_LT(c.worst_relative, 0.05);
  EXPECT_LT(c.worst_angle_deg, 1.0);  // both horizontal by symmetry up to the mesh
}

// The cushion with friction is not compared: ccx 2.20 does not get past
// ~16 % depth on it (too many cutbacks; what was tried is in
// docs/rubber-model.md, "CalculiX peer").

}  // namespace
}  // namespace simchair::rubber_peer
