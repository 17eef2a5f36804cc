// CalculiX peer of the 3-D insert segment with the reference friction mu = 0.5
// (issue 30; tests/peers/rubber_segment_calculix_peer.h says what is compared):
// ccx's *FRICTION with the stick slope = simchair's tangential penalty (a
// tenth of the normal one) against simchair's return mapping in the tangent
// plane. ccx reaches the whole depth (25 % of the thickness) on this mesh.
//
// Measured (2026-12-25, simchair - ccx, at 5 / 10 / 15 / 20 / 25 % depth):
// 70.1 / 229.8 / 479.0 / 816.6 / 1255.5 N against ccx's 76.9 / 242.5 / 503.1 /
// 844.5 / 1300.8 N: -8.9 / -5.3 / -4.8 / -3.3 / -3.5 %, i.e. the frictionless
// difference (-8.0 / -4.3 / -3.6 / -2.5 / -2.2 %) and about 1 % more (the two
// regularised Coulomb laws: in the planar peer +0.4 %). Tolerance: 6 % from
// 15 % depth on (the frictionless 5 % and the 1 % friction adds), 10 % at the
// first two depths.
#include "rubber_segment_calculix_peer.h"

namespace simchair::rubber_peer {
namespace {

TEST(RubberSegmentCalculixPeer, SphereWithFriction) {
  if (!CcxOnPath()) GTEST_SKIP() << "ccx is not on PATH (Debian package calculix-ccx)";
  ASSERT_GT(Reference().hold_down_ring.friction, 0.0);
  ExpectWithinTolerances(CompareSegment(true, "segment mu=0.5"), 0.06);
}

// The same on the halved mesh (t/4, t/8; as the frictionless
// SphereFrictionlessOnTheHalvedMesh): 5 % at every depth (ccx reaches the
// whole depth here, 42 min on the shared machine, 2026-12-25).
// Opt-in: over 20 min (simchair 82 s; ccx frictionless on this mesh alone 17 min).
TEST(RubberSegmentCalculixPeer, SphereWithFrictionOnTheHalvedMesh) {
  if (std::getenv("SIMCHAIR_PEER_FINE") == nullptr)
    GTEST_SKIP() << "ccx on the halved segment mesh takes over 20 min: set SIMCHAIR_PEER_FINE=1 to run it";
  if (!CcxOnPath()) GTEST_SKIP() << "ccx is not on PATH (Debian package calculix-ccx)";
  ExpectWithinTolerances(CompareSegment(true, "segment mu=0.5 h/2", 0.0, 2.0), 0.05, 0.05);
}

}  // namespace
}  // namespace simchair::rubber_peer
