// CalculiX peer of the frictionless hold-down insert, at the reference bulk
// modulus and at K = 10 mu (tests/peers/rubber_calculix_peer.h says what is
// compared and why 5 %).
#include "rubber_calculix_peer.h"

namespace simchair::rubber_peer {
namespace {

// Frictionless insert: within 5 % at the reference K; and the cause of the
// remaining difference (docs/rubber-model.md): ccx's fully
// integrated CPE6 locks mildly at K/mu = 725, simchair's mean-dilatation
// element does not. With a compressible rubber (K = 10 mu, nu = 0.41) there
// is nothing to lock and the two must agree more closely than at the
// reference K: measured -2.2 % at 30 % depth at the reference K, -0.9 % here;
// beyond the first depth (3 %, a few contact edges: contact discretisation)
// within 1.5 % and at 30 % depth at most half the reference difference.
TEST(RubberCalculixPeer, HoldDownInsertFrictionless) {
  if (!CcxOnPath()) GTEST_SKIP() << "ccx is not on PATH (Debian package calculix-ccx)";
  Installation inst = Reference();
  PeerControls(&inst.hold_down_ring.model, inst.hold_down_ring.insert_thickness_m, 6.0, 3.0);
  const IndentationSetup reference = HoldDownInsertSetup(inst.hold_down_ring);
  const Comparison r = Compare(reference, false, "insert mu=0");
  EXPECT_LT(r.worst_relative, 0.05);
  IndentationSetup setup = reference;
  setup.problem.material.bulk_modulus_Pa = 10.0 * setup.problem.material.ShearModulus_Pa();
  const Comparison c = Compare(setup, false, "insert mu=0 K=10G");
  EXPECT_LT(c.worst_relative, 0.05);
  ASSERT_EQ(c.relative.size(), r.relative.size());
  ASSERT_GE(c.relative.size(), 2u);
  for (size_t i = 1; i < c.relative.size(); ++i) EXPECT_LT(std::abs(c.relative[i]), 0.015) << "depth point " << i;
  EXPECT_LT(std::abs(c.relative.back()), 0.5 * std::abs(r.relative.back()));
}

}  // namespace
}  // namespace simchair::rubber_peer
