// CalculiX peer of the hold-down insert curve with the reference friction
// (tests/peers/rubber_calculix_peer.h says what is compared and why 5 %).
#include "rubber_calculix_peer.h"

namespace simchair::rubber_peer {
namespace {

// Coulomb friction mu = 0.5 (the reference): ccx's *FRICTION with a stick
// slope of a tenth of the normal penalty against simchair's regularised return
// mapping; the tolerance is the same 5 %.
TEST(RubberCalculixPeer, HoldDownInsertWithFriction) {
  if (!CcxOnPath()) GTEST_SKIP() << "ccx is not on PATH (Debian package calculix-ccx)";
  Installation inst = Reference();
  PeerControls(&inst.hold_down_ring.model, inst.hold_down_ring.insert_thickness_m, 6.0, 3.0);
  ASSERT_GT(inst.hold_down_ring.friction, 0.0);
  const Comparison c = Compare(HoldDownInsertSetup(inst.hold_down_ring), true, "insert mu=0.5");
  EXPECT_LT(c.worst_relative, 0.05);
}

}  // namespace
}  // namespace simchair::rubber_peer
