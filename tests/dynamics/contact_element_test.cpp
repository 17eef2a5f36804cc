// The contact elements (dynamics/contact_element.h, contact_elements.h,
// ring_contact_elements.h): the carrier's list and its order, each element's
// event function as the depth its force law uses, its force only in contact
// and only at its own point, its refusal at the entry naming it, and the
// columns each writes in the list's order.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/error.h"
#include "dynamics/contact_elements.h"
#include "dynamics/timeseries_table.h"
#include "dynamics_test_support.h"

namespace simchair::contact_element_test {
namespace {

using testing::Deg;

// K0 on the arc at wheel angle theta with A at radius r_A.
AccompanyingFrameState ArcFrame(double theta, double r_A) {
  AccompanyingFrameState f;
  f.phase = PassagePhase::kBullWheel;
  f.theta_rad = theta;
  f.p_WA_W = Eigen::Vector3d(r_A * std::cos(theta), r_A * std::sin(theta), 0.0);
  return f;
}

CarrierModel RingedModel() {
  CarrierModel model = testing::EmptyChairModel();
  testing::PlaceRingsWithSyntheticTables(&model, Deg(-11.0), Deg(9.0), 2.4, 0.006);
  return model;
}

TEST(ContactElements, TheCarriersListIsTheHoldDownRingThenTheGuideRingEachOffWithoutItsTable) {
  const CarrierForceModel no_tables;
  const ContactElements off(no_tables);
  ASSERT_EQ(off.size(), 2);
  EXPECT_STREQ(off[kHoldDownRingElement].name(), "hold_down");
  EXPECT_STREQ(off[kGuideRingElement].name(), "guide_ring");
  EXPECT_EQ(off[kHoldDownRingElement].point(), CarrierContactPoint::kHangerHead);
  EXPECT_EQ(off[kGuideRingElement].point(), CarrierContactPoint::kHangerArm);
  EXPECT_FALSE(off.AnyActive());
  const CarrierModel model = RingedModel();
  const ContactElements on(model.forces);
  EXPECT_TRUE(on[kHoldDownRingElement].active());
  EXPECT_TRUE(on[kGuideRingElement].active());
  CarrierForceModel hold_down_only = model.forces;
  hold_down_only.guide_ring.reset();
  const ContactElements one(hold_down_only);
  EXPECT_TRUE(one[kHoldDownRingElement].active());
  EXPECT_FALSE(one[kGuideRingElement].active());
}

TEST(ContactState, EachElementHasItsOwnBit) {
  ContactState s;
  EXPECT_FALSE(s[kHoldDownRingElement] || s[kGuideRingElement]);
  s.Set(kGuideRingElement, true);
  EXPECT_FALSE(s[kHoldDownRingElement]);
  EXPECT_TRUE(s[kGuideRingElement]);
  EXPECT_EQ(s, ContactState::With({kGuideRingElement}));
  EXPECT_NE(s, ContactState::With({kHoldDownRingElement, kGuideRingElement}));
}

// The hold-down insert pressed 0.5 mm or more (the state of
// ring_contact_test's generalized-force check): the element's event function
// is the depth its force law is evaluated at, the force acts at H only and
// only in contact, and out of contact the depth is still reported.
TEST(ContactElements, TheHoldDownRingPushesAtHOnlyInContactAtTheDepthOfItsEventFunction) {
  const CarrierModel model = RingedModel();
  const ContactElements elements(model.forces);
  const AccompanyingFrameState f = ArcFrame(0.6, 2.406);
  const Eigen::Vector3d q(Deg(-11.6), Deg(4.0), Deg(9.0)), q_dot = Eigen::Vector3d::Zero();
  const double depth = elements[kHoldDownRingElement].Depth_m(f, CarrierConfigurationAt(model.geometry, q));
  ASSERT_GT(depth, 0.0005);
  const CarrierKinematics k = EvaluateCarrierKinematics(model.geometry, q, q_dot, f);
  const AppliedLoads in = EvaluateAppliedLoads(model.forces, elements, f, ContactState::With({kHoldDownRingElement}),
                                               q, q_dot, k);
  EXPECT_NEAR(in.hold_down_depth_m, depth, 1e-15);
  EXPECT_DOUBLE_EQ(in.hold_down_force_N, model.forces.hold_down->Value(depth));
  EXPECT_GT(in.F_H_0.norm(), 10.0);
  EXPECT_EQ(in.F_P_0, Eigen::Vector3d::Zero());
  const AppliedLoads out = EvaluateAppliedLoads(model.forces, elements, f, ContactState{}, q, q_dot, k);
  EXPECT_EQ(out.F_H_0, Eigen::Vector3d::Zero());
  EXPECT_EQ(out.hold_down_force_N, 0.0);
  EXPECT_NEAR(out.hold_down_depth_m, depth, 1e-15);
}

// The cushion pressed at the hanger arm's point P (the nominal state past
// its contact angle): its force (F_h along e_r, F_v along z0) at P only.
TEST(ContactElements, TheGuideRingPushesAtPOnlyInContactAtTheDepthOfItsEventFunction) {
  const CarrierModel model = RingedModel();
  const ContactElements elements(model.forces);
  const AccompanyingFrameState f = ArcFrame(0.6, 2.406);
  const auto depth_at = [&](double phi) {
    return elements[kGuideRingElement].Depth_m(f, CarrierConfigurationAt(model.geometry, Eigen::Vector3d(phi, 0, 0)));
  };
  // Whichever side of the contact angle presses the cushion.
  const double phi = depth_at(Deg(9.5)) > depth_at(Deg(8.5)) ? Deg(9.5) : Deg(8.5);
  const double depth = depth_at(phi);
  ASSERT_GT(depth, 1e-4);
  const Eigen::Vector3d q(phi, 0.0, 0.0), q_dot = Eigen::Vector3d::Zero();
  const CarrierKinematics k = EvaluateCarrierKinematics(model.geometry, q, q_dot, f);
  const AppliedLoads in =
      EvaluateAppliedLoads(model.forces, elements, f, ContactState::With({kGuideRingElement}), q, q_dot, k);
  EXPECT_NEAR(in.guide_ring_depth_m, depth, 1e-15);
  EXPECT_GT(std::hypot(in.guide_ring_F_h_N, in.guide_ring_F_v_N), 1.0);
  EXPECT_NEAR(in.F_P_0.z(), in.guide_ring_F_v_N, 1e-12 * std::abs(in.guide_ring_F_v_N) + 1e-12);
  EXPECT_NEAR(std::hypot(in.F_P_0.x(), in.F_P_0.y()), std::abs(in.guide_ring_F_h_N), 1e-9);
  EXPECT_EQ(in.F_H_0, Eigen::Vector3d::Zero());
  const AppliedLoads out = EvaluateAppliedLoads(model.forces, elements, f, ContactState{}, q, q_dot, k);
  EXPECT_EQ(out.F_P_0, Eigen::Vector3d::Zero());
  EXPECT_NEAR(out.guide_ring_depth_m, depth, 1e-15);
}

TEST(ContactElements, AnElementTheCarrierStartsInsideIsNamedInTheRefusal) {
  const CarrierModel model = RingedModel();
  const ContactElements elements(model.forces);
  const auto message = [&](int element) {
    try {
      elements[element].RefuseStartInside(0.003, 1.25);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(kHoldDownRingElement).find("3.0 mm inside the hold-down ring's insert"), std::string::npos)
      << message(kHoldDownRingElement);
  EXPECT_NE(message(kGuideRingElement).find("3.0 mm inside the guide ring's cushion"), std::string::npos)
      << message(kGuideRingElement);
}

// What the elements write: their columns of timeseries.csv, between the
// carrier's own and the energy, in the list's order, each contact column
// reading its element's bit.
TEST(ContactElements, EachElementWritesItsColumnsInTheListsOrder) {
  std::vector<std::string> names;
  for (const TimeseriesColumn& c : TimeseriesColumns()) names.push_back(c.name);
  const auto torsion = std::find(names.begin(), names.end(), "torsion_M_Nm");
  ASSERT_NE(torsion, names.end());
  const std::vector<std::string> written(torsion + 1, names.end());
  EXPECT_EQ(written, (std::vector<std::string>{"hold_down_contact", "hold_down_M_Nm", "guide_ring_contact",
                                               "guide_ring_depth_m", "guide_ring_F_h_N", "guide_ring_F_v_N",
                                               "energy_J"}));
  PassageSample s;
  s.contact = ContactState::With({kGuideRingElement});
  const auto column = [&](const std::string& name) {
    return TimeseriesColumns()[static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin())];
  };
  EXPECT_EQ(column("hold_down_contact").get(s), 0.0);
  EXPECT_EQ(column("guide_ring_contact").get(s), 1.0);
}

}  // namespace
}  // namespace simchair::contact_element_test
