// CalculiX peer of the 3-D insert segment, frictionless (issue 30;
// tests/peers/rubber_segment_calculix_peer.h says what is compared).
//
// Measured (2026-12-25, simchair - ccx, at 5 / 10 / 15 / 20 / 25 % depth):
// 69.7 / 226.5 / 462.8 / 770.7 / 1152.8 N against ccx's 75.7 / 236.6 / 479.9 /
// 790.7 / 1179.0 N: -8.0 / -4.3 / -3.6 / -2.5 / -2.2 %. ccx is stiffer, as in
// the planar peer (-0.9 .. -2.3 % past the first depth there); part of it is
// ccx's fully integrated element (J = 1 at its integration points: mild
// locking at K/mu = 725, simchair's mean-dilatation element enforces it once
// per element): with K = 10 mu the difference is smaller at every depth
// (rubber_segment_calculix_compressible_peer_test.cpp). Tolerance 5 % (the
// issue's) from 15 % depth on, 10 % at the first two (the contact
// discretisations, rubber_segment_calculix_peer.h).
#include "rubber_segment_calculix_peer.h"

namespace simchair::rubber_peer {
namespace {

TEST(RubberSegmentCalculixPeer, SphereFrictionless) {
  if (!CcxOnPath()) GTEST_SKIP() << "ccx is not on PATH (Debian package calculix-ccx)";
  ExpectWithinTolerances(CompareSegment(false, "segment mu=0"), 0.05);
}

// The same on the halved mesh (t/4, t/8 at the contact: the mesh study's h/2,
// tests/fe/segment_mesh_convergence_regression_test.cpp), where the first two
// depths' contact zones span twice the faces: 5 % at every depth. Measured
// (2026-12-25; 3249 wedges, 9603 nodes, 225 contact faces): 72.20 / 232.38 /
// 469.98 / 780.72 / 1165.21 N against ccx's 73.69 / 234.75 / 472.55 / 784.99 /
// 1174.31 N: -2.0 / -1.0 / -0.5 / -0.5 / -0.8 % -- the coarse mesh's -8.0 /
// -4.3 % at the first two depths were the two contact discretisations on too
// few faces, both curves moving towards each other (simchair +3.6 %, ccx -2.7 %
// at 5 %). Opt-in: simchair 153 s, ccx 1026 s (20 min wall, one thread).
TEST(RubberSegmentCalculixPeer, SphereFrictionlessOnTheHalvedMesh) {
  if (std::getenv("SIMCHAIR_PEER_FINE") == nullptr)
    GTEST_SKIP() << "ccx on the halved segment mesh takes 17 min: set SIMCHAIR_PEER_FINE=1 to run it";
  if (!CcxOnPath()) GTEST_SKIP() << "ccx is not on PATH (Debian package calculix-ccx)";
  ExpectWithinTolerances(CompareSegment(false, "segment mu=0 h/2", 0.0, 2.0), 0.05, 0.05);
}

}  // namespace
}  // namespace simchair::rubber_peer
