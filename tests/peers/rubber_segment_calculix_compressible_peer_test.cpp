// CalculiX peer of the 3-D insert segment, frictionless, with a compressible
// rubber (K = 10 mu, nu = 0.41: nothing to lock; tests/peers/rubber_segment_calculix_peer.h
// says what is compared): the check that part of the difference at the
// reference K/mu = 725 is ccx's fully integrated C3D15 (J = 1 at its
// integration points) against simchair's mean-dilatation wedge, as the planar
// peer's K = 10 mu check showed for CPE6.
//
// Measured (2026-12-25, simchair - ccx, at 5 / 10 / 15 / 20 / 25 % depth):
// 63.7 / 207.2 / 423.8 / 709.0 / 1065.7 N against ccx's 67.4 / 214.2 / 432.7 /
// 724.6 / 1082.2 N: -5.5 / -3.3 / -2.0 / -2.1 / -1.5 %, against -8.0 / -4.3 /
// -3.6 / -2.5 / -2.2 % at the reference K: smaller at every depth, by 0.4 to
// 2.5 points; the rest (~2 %) is not the volume constraint (the contact
// discretisations and ccx's pure penalty). Asserted: 10 % at the first two
// depths, then 2.5 %, which the reference K does not meet (3.6 % at 15 %).
#include "rubber_segment_calculix_peer.h"

namespace simchair::rubber_peer {
namespace {

TEST(RubberSegmentCalculixPeer, SphereFrictionlessCompressible) {
  if (!CcxOnPath()) GTEST_SKIP() << "ccx is not on PATH (Debian package calculix-ccx)";
  ExpectWithinTolerances(CompareSegment(false, "segment mu=0 K=10G", 10.0), 0.025);
}

}  // namespace
}  // namespace simchair::rubber_peer
