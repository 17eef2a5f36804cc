// Both rings' lead-ins and the entry into a ring (issue 27;
// dynamics/ring_lead_in.h, guide_ring_contact.h, hold_down_ring_contact.h,
// passage_segment_ode.h CheckNoContactStartsInsideARing):
// - the retraction's rate against central differences, and the depth rates
//   the damping law uses (d' of the insert and of the cushion) against central
//   differences of the depth along a moving carrier on a moving K0;
// - the guide ring retracted by its reach at the entry instant, in place once
//   the lead-in is over;
// - a carrier entering inside a ring without a lead-in is refused (the ring,
//   the overlap in mm, the lead-in that clears it), with a lead-in it runs and
//   its first contact begins at zero depth.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "core/installation.h"
#include "dynamics/carrier_forces.h"
#include "dynamics/passage_simulation.h"
#include "dynamics/ring_lead_in.h"
#include "dynamics_test_support.h"
#include "tests/support/finite_difference.h"

namespace simchair::ring_lead_in_test {
namespace {

using ::testing::HasSubstr;
using testing::Deg;

TEST(RingLeadIn, RetractionEasesFromTheClearanceToZeroWithTheRateOfItsDerivative) {
  const RingLeadIn lead_in{Deg(10.0), 0.12, 2.4, 5.0, 2.6};
  EXPECT_DOUBLE_EQ(RetractionAt(lead_in, 5.0).m, 0.12);  // the entry instant
  EXPECT_DOUBLE_EQ(RetractionAt(lead_in, 4.0).m, 0.12);  // before it
  EXPECT_EQ(RetractionAt(lead_in, 5.0 + 2.4 * Deg(10.0)).m, 0.0);
  EXPECT_EQ(RetractionAt(lead_in, 7.0).m, 0.0);
  EXPECT_NEAR(RetractionAt(lead_in, 5.0 + 0.5 * 2.4 * Deg(10.0)).m, 0.06, 1e-15);  // h(1/2) = 1/2
  for (const double s : {5.05, 5.2, 5.35}) {
    const double h = 1e-6;  // m of rope travel; rate per s = per m x v
    const double fd = (RetractionAt(lead_in, s + h).m - RetractionAt(lead_in, s - h).m) / (2.0 * h) * 2.6;
    EXPECT_NEAR(RetractionAt(lead_in, s).rate_m_per_s, fd, 1e-8 * std::abs(fd) + 1e-12) << s;
    EXPECT_LT(RetractionAt(lead_in, s).rate_m_per_s, 0.0);
  }
  EXPECT_EQ(RetractionAt(RingLeadIn{0.0, 0.12, 2.4, 5.0, 2.6}, 5.0).m, 0.0);  // no lead-in: in place
}

// A carrier moving at constant rates on the path's first wheel segment, the
// rings placed as the reference's with lead-ins, so that both depth rates
// have every term: r', z', the offset's o', the retraction's rate.
struct MovingCarrier {
  CarrierModel model = testing::AsymmetricModel();
  BullWheelPath path{BullWheelPathParameters{2.6, 2.4, Deg(180.0), 1.0, 1.0, 0.006, 0.3, 0.3}};
  Eigen::Vector3d q0{Deg(-4.0), Deg(3.0), Deg(8.0)}, q_dot{0.4, -0.3, 0.5};
  MovingCarrier() {
    testing::PlaceRingsWithSyntheticTables(&model, Deg(-6.5), Deg(9.0), 2.4, 0.006, 1.0);
    model.forces.hold_down_insert.lead_in_rad = Deg(10.0);
    model.forces.hold_down_insert.speed_m_per_s = 2.6;
    model.forces.guide_ring_cushion.lead_in = {Deg(10.0), kReferenceCushionReach(), 2.4, 1.0, 2.6};
    model.forces.guide_ring_cushion.tube_rz.y() += 0.01;  // the arm off the tube's height: o' counts
  }
  static double kReferenceCushionReach() { return testing::kReferenceCushionReach_m; }
  const PathSegment& WheelSegment() const {
    for (const PathSegment& s : path.segments())
      if (s.phase == PassagePhase::kBullWheel) return s;
    throw std::logic_error("no wheel segment");
  }
  CarrierKinematics At(double t) const {
    const double t0 = WheelSegment().t_begin_s;
    return EvaluateCarrierKinematics(model.geometry, q0 + (t - t0) * q_dot, q_dot, path.StateAt(WheelSegment(), t));
  }
};

TEST(RingDepthRates, TheInsertsAndTheCushionsDepthRatesAreTheCentralDifferencesOfTheirDepths) {
  const MovingCarrier c;
  const PathSegment& seg = c.WheelSegment();
  const double h = 1e-6;  // s
  for (const double dt : {0.02, 0.05, 0.1}) {
    const double t = seg.t_begin_s + dt;
    const auto insert_depth = [&](double ts) {
      return HoldDownInsertContact(c.model.forces.hold_down_insert, c.At(ts).H.p_0, c.path.StateAt(seg, ts)).depth_m;
    };
    const auto cushion = [&](double ts) {
      return GuideRingCushionContact(c.model.forces.guide_ring_cushion, c.At(ts).P.p_0, c.path.StateAt(seg, ts));
    };
    const AccompanyingFrameState frame = c.path.StateAt(seg, t);
    const CarrierKinematics k = c.At(t);
    const HoldDownContact hc = HoldDownInsertContact(c.model.forces.hold_down_insert, k.H.p_0, frame);
    const double insert_rate = HoldDownDepthRate_m_per_s(c.model.forces.hold_down_insert, hc, k.H.v_0, frame);
    const double insert_fd = (insert_depth(t + h) - insert_depth(t - h)) / (2.0 * h);
    EXPECT_NEAR(insert_rate, insert_fd, 1e-7 * std::abs(insert_fd) + 1e-9) << t;
    const GuideRingContact gc = cushion(t);
    ASSERT_GT(std::abs(gc.offset_m), 1e-3);
    const double cushion_rate = GuideRingDepthRate_m_per_s(c.model.forces.guide_ring_cushion, gc, k.P.v_0, frame);
    const double cushion_fd = (cushion(t + h).depth_m - cushion(t - h).depth_m) / (2.0 * h);
    EXPECT_NEAR(cushion_rate, cushion_fd, 1e-7 * std::abs(cushion_fd) + 1e-9) << t;
  }
}

TEST(GuideRingLeadIn, TheRingStartsOneReachFurtherInAndEndsInPlace) {
  const MovingCarrier c;
  GuideRingCushion in_place = c.model.forces.guide_ring_cushion;
  in_place.lead_in = {};
  const PathSegment& seg = c.WheelSegment();
  const double t_entry = seg.t_begin_s;
  const Eigen::Vector3d p = c.At(t_entry).P.p_0;
  const AccompanyingFrameState entry = c.path.StateAt(seg, t_entry);
  EXPECT_NEAR(GuideRingCushionContact(c.model.forces.guide_ring_cushion, p, entry).depth_m,
              GuideRingCushionContact(in_place, p, entry).depth_m - testing::kReferenceCushionReach_m, 1e-15);
  // After the lead-in (10 deg of 2.4 m: 0.419 m, 0.161 s at 2.6 m/s) the ring is where it would be without one.
  AccompanyingFrameState later = entry;
  later.s_m += 2.4 * Deg(10.0) + 1e-9;
  EXPECT_EQ(GuideRingCushionContact(c.model.forces.guide_ring_cushion, p, later).depth_m,
            GuideRingCushionContact(in_place, p, later).depth_m);
}

// Load case 4 of the reference entering at phi = +10.5 deg (the entry-swing
// envelope's phase 180 deg, issue 27), past the guide ring's 9 deg.
PassageOptions LoadCase4SwungIn() {
  PassageOptions options;
  options.load_case_id = 4;
  options.speed_m_per_s = 2.6;
  options.phi0_rad = Deg(10.5);
  return options;
}

TEST(EntryIntoARing, ACarrierEnteringInsideARingWithoutALeadInIsRefusedNamingTheRingTheOverlapAndTheLeadIn) {
  Installation inst = LoadInstallation(testing::ReferenceInstallationFile());
  inst.guide_ring.lead_in_angle_rad = 0.0;
  try {
    SimulatePassage(inst, LoadCase4SwungIn(), testing::ReferenceTables());
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_THAT(m, HasSubstr("LC4 at 2.6 m/s"));
    EXPECT_THAT(m, HasSubstr("inside the guide ring's cushion"));
    EXPECT_THAT(m, HasSubstr("[guide_ring] lead_in_angle_deg"));
    EXPECT_THAT(m, HasSubstr("starts the ring 121."));  // the reach, 121.65 mm: what a lead-in starts it with
    // The overlap: the arm ~29 mm inside the cushion (issue 27 measured 29.3 mm).
    const std::size_t at = m.find(" mm inside");
    ASSERT_NE(at, std::string::npos);
    const double overlap_mm = std::stod(m.substr(m.rfind(' ', at - 1) + 1));
    EXPECT_GT(overlap_mm, 20.0);
    EXPECT_LT(overlap_mm, 40.0);
  }
}

TEST(EntryIntoARing, WithALeadInTheSamePassageRunsAndItsContactBeginsAtZeroDepth) {
  Installation inst = LoadInstallation(testing::ReferenceInstallationFile());
  inst.guide_ring.lead_in_angle_rad = Deg(10.0);
  const PassageSimulation sim = SimulatePassage(inst, LoadCase4SwungIn(), testing::ReferenceTables());
  bool guide_contact = false;
  for (const ContactInterval& c : sim.result.contacts) {
    if (c.element != kGuideRingElement) continue;
    guide_contact = true;
    EXPECT_GT(c.t_on_s, sim.summary.t_entry_s);  // caught by the easing ring, not at the entry
  }
  EXPECT_TRUE(guide_contact);
  // Every contact begins at depth zero: the boundary samples at each onset read d = 0 (to the event's 1e-12 s).
  for (const PassageSample& s : sim.result.boundary_samples)
    for (const ContactInterval& c : sim.result.contacts)
      if (c.element == kGuideRingElement && s.t_s == c.t_on_s) {
        EXPECT_LT(std::abs(s.loads.guide_ring_depth_m), 1e-4);
      }
}

}  // namespace
}  // namespace simchair::ring_lead_in_test
