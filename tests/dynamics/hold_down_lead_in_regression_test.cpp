// The hold-down ring's entry geometry (issue 14; paper "Results", LC5: "the
// geometrical configuration on entry into the bull wheel was not taken into
// account in the modeling of the hold-down ring"): [hold_down_ring]
// lead_in_angle_deg raises the insert from clear to its full position over
// that wheel angle after the entry (dynamics/hold_down_ring_contact.h).
// On the reference installation with its tables (defaults: finite transition,
// phi0 at entry), load case 5 at 2.6 m/s. Prints the table docs/dynamics.md
// quotes ("Hold-down lead-in").
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>

#include "core/ring_placement.h"
#include "stages/simulate_stage.h"
#include "dynamics_test_support.h"

namespace simchair {
namespace {

using testing::Deg;

PassageSimulation RunLc5(const Installation& installation, const PassageTables& tables) {
  SimulateOptions o;
  o.refuse_contact_inside_ring_at_entry = false;  // the paper's model: rings in place at entry, whatever the swing
  o.load_case_id = 5;
  o.speed_m_per_s = 2.6;
  o.output_interval_s = 1e-3;
  return SimulatePassage(installation, o, tables);
}

// lead_in_angle_deg = 0 is the model without a lead-in exactly: the clearance
// it would retract by does not enter (bit for bit, every sample).
TEST(HoldDownLeadIn, ZeroIsTheRingInPlaceFromTheEntryInstantExactly) {
  Installation inst = LoadInstallation(testing::ReferenceInstallationFile());
  inst.hold_down_ring.lead_in_angle_rad = 0.0;  // the reference has 5 deg since issue 27
  inst.hold_down_ring.rubber.loss_factor = 0.0;
  PlaceHoldDownInsertAt(&inst, Deg(-5.0));  // LC5 pressed into the ring at entry
  const PassageTables tables = testing::ReferenceTables();
  const PassageSimulation a = RunLc5(inst, tables);
  Installation thick = inst;
  thick.hold_down_ring.insert_thickness_m = 1.0;  // the clearance of a lead-in
  const PassageSimulation b = RunLc5(thick, tables);
  ASSERT_EQ(a.result.samples.size(), b.result.samples.size());
  for (std::size_t i = 0; i < a.result.samples.size(); ++i) {
    ASSERT_EQ(a.result.samples[i].q, b.result.samples[i].q) << i;
    ASSERT_EQ(a.result.samples[i].joint.MC_1, b.result.samples[i].joint.MC_1) << i;
  }
  ASSERT_FALSE(a.summary.contacts.empty());
  EXPECT_EQ(a.summary.contacts.front().t_on_s, a.summary.t_entry_s);  // pressed from the entry instant
}

// The table of docs/dynamics.md ("Hold-down lead-in"): LC5 at 2.6 m/s for
// lead-ins of 0 .. 40 deg, on the reference placement (contact angle -11 deg:
// LC5 reaches the ring 0.5 s after entry, the lead-ins up to 20 deg long over)
// and with the insert placed for -5 deg (LC5, with the defaults, is pressed
// into it from the entry instant: the paper's artificial entry peak). There
// the entry peak falls with a lead-in long enough for the head to be clear of
// the rising insert over the entry (20 deg: 0.32 s) -- but the chair, not held
// at entry, swings further out, and the insert rising into it later gives a
// larger peak than the paper's model: the lead-in moves the load, it does not
// take it away (docs/dynamics.md says so).
struct Lc5Figures {
  double first_contact_after_entry_s = -1.0;  // -1: no contact
  double entry_mc = 0.0;                      // peak |M_C| in the first 0.2 s on the wheel
  double peak_mc = 0.0, peak_t_s = 0.0;       // over the passage
  double peak_force = 0.0, peak_depth = 0.0;  // of the hold-down insert
};

Lc5Figures Figures(const PassageSimulation& p) {
  Lc5Figures f;
  const double t0 = p.summary.t_entry_s;
  for (const PassageSample& s : p.result.samples) {
    if (s.t_s >= t0 && s.t_s <= t0 + 0.2) f.entry_mc = std::max(f.entry_mc, s.joint.MC_1.norm());
    f.peak_force = std::max(f.peak_force, s.loads.hold_down_force_N);
    if (s.contact[kHoldDownRingElement]) f.peak_depth = std::max(f.peak_depth, s.loads.hold_down_depth_m);
  }
  if (!p.summary.contacts.empty()) f.first_contact_after_entry_s = p.summary.contacts.front().t_on_s - t0;
  f.peak_mc = p.summary.Peak("MC_abs_Nm").value;
  f.peak_t_s = p.summary.Peak("MC_abs_Nm").t_s - t0;
  return f;
}

TEST(HoldDownLeadIn, LoadCase5sEntryPeakFallsWithALongEnoughLeadInAndTheLoadMovesLater) {
  Installation reference = LoadInstallation(testing::ReferenceInstallationFile());
  reference.hold_down_ring.rubber.loss_factor = 0.0;  // the elastic insert of this study (issue 27 added damping)
  const PassageTables tables = testing::ReferenceTables();
  std::printf("| insert placed for | lead-in deg | first contact after entry s | peak abs(M_C) first 0.2 s N m | "
              "peak abs(M_C) N m | at s after entry | peak insert force N | deepest insert depth mm |\n");
  std::map<double, std::map<double, Lc5Figures>> figures;
  for (double placed_deg : {-11.0, -5.0}) {
    for (double lead_in_deg : {0.0, 5.0, 10.0, 20.0, 40.0}) {
      Installation inst = reference;
      PlaceHoldDownInsertAt(&inst, Deg(placed_deg));
      inst.hold_down_ring.lead_in_angle_rad = Deg(lead_in_deg);
      const Lc5Figures f = Figures(RunLc5(inst, tables));
      figures[placed_deg][lead_in_deg] = f;
      std::printf("| %.0f deg | %.0f | %.3f | %.0f | %.0f | %.3f | %.0f | %.1f |\n", placed_deg, lead_in_deg,
                  f.first_contact_after_entry_s, f.entry_mc, f.peak_mc, f.peak_t_s, f.peak_force, 1e3 * f.peak_depth);
    }
  }
  // The reference: LC5 meets the insert after the lead-ins up to 20 deg are over: nothing changes.
  for (double lead_in_deg : {5.0, 10.0, 20.0}) {
    EXPECT_EQ(figures[-11.0][lead_in_deg].peak_mc, figures[-11.0][0.0].peak_mc) << lead_in_deg;
    EXPECT_EQ(figures[-11.0][lead_in_deg].peak_force, figures[-11.0][0.0].peak_force) << lead_in_deg;
  }
  // Placed for -5 deg: without a lead-in pressed from the entry instant ...
  const std::map<double, Lc5Figures>& at5 = figures[-5.0];
  EXPECT_EQ(at5.at(0.0).first_contact_after_entry_s, 0.0);
  // ... with 20 deg the head meets the rising insert only 0.19 s after entry
  // (from zero force), and the entry peak falls to the ring-free chair's (the
  // reference's, with no contact then): 2144 -> 1909 N m with the calibrated
  // insert (contact_length 18 mm, issue 30; by 30 % with the 80 mm assumed
  // before, whose stiffer insert added more to the entry peak) ...
  EXPECT_GT(at5.at(20.0).first_contact_after_entry_s, 0.15);
  EXPECT_LT(at5.at(20.0).entry_mc, 0.95 * at5.at(0.0).entry_mc);
  EXPECT_NEAR(at5.at(20.0).entry_mc, figures[-11.0][0.0].entry_mc, 1e-6 * figures[-11.0][0.0].entry_mc);
  // ... but the later peak is larger than the paper's model's entry peak.
  EXPECT_GT(at5.at(20.0).peak_mc, at5.at(0.0).peak_mc);
  EXPECT_GT(at5.at(40.0).peak_mc, at5.at(20.0).peak_mc);
}

}  // namespace
}  // namespace simchair
