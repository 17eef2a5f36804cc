// The paper's findings ("Results of the Simulation Runs") on the reference
// installation (data/reference/saloberkopf-like.toml) with the spring tables
// the pipeline produces for it (fit-liner on the bundled pull test, combine of
// the ring and rubber FE stages; tests/dynamics/reference_tables/SOURCE.md),
// and the golden-file regression of load case 6.
#include <gtest/gtest.h>

#include <algorithm>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "stages/simulate_stage.h"
#include "dynamics_test_support.h"
#include "golden_peaks.h"

namespace simchair {
namespace {

class PaperFindings : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // The paper's conventions (docs/dynamics.md "Entry and exit", "Initial
    // state"): the rates q' continuous at a sudden switch, phi0 at the start
    // of phase 1. These findings and the golden file are those of the model
    // as the paper built it; passage_entry_regression_test has the defaults.
    installation_ = new Installation(LoadInstallation(testing::ReferenceInstallationFile()));
    installation_->bull_wheel.entry_transition_length_m = 0.0;
    installation_->bull_wheel.entry_switch = BullWheelParameters::Switch::kPaper;
    installation_->simulation.initial_state = SimulationControls::InitialState::kStart;
    // The paper's rings: in place from the entry instant, elastic (issue 27
    // gave the reference lead-ins and a rubber loss factor).
    installation_->hold_down_ring.lead_in_angle_rad = 0.0;
    installation_->guide_ring.lead_in_angle_rad = 0.0;
    installation_->hold_down_ring.rubber.loss_factor = 0.0;
    installation_->guide_ring.rubber.loss_factor = 0.0;
    tables_ = new PassageTables(testing::ReferenceTables());
  }
  static void TearDownTestSuite() {
    delete installation_;
    delete tables_;
  }
  static PassageSimulation Run(int load_case, double speed) {
    SimulateOptions o;
    o.refuse_contact_inside_ring_at_entry = false;  // the paper's model: rings in place at entry, whatever the swing
    o.load_case_id = load_case;
    o.speed_m_per_s = speed;
    o.output_interval_s = 1e-3;
    return SimulatePassage(*installation_, o, *tables_);
  }
  static Installation* installation_;
  static PassageTables* tables_;
};
Installation* PaperFindings::installation_ = nullptr;
PassageTables* PaperFindings::tables_ = nullptr;

double MaxAbs(const PassageResult& r, double t0, double t1, double (*f)(const PassageSample&)) {
  double m = 0.0;
  for (const PassageSample& s : r.samples)
    if (s.t_s >= t0 && s.t_s <= t1) m = std::max(m, std::abs(f(s)));
  return m;
}
double Mcy(const PassageSample& s) { return s.joint.MC_1.y(); }
double Beta(const PassageSample& s) { return s.q(1); }

TEST_F(PaperFindings, LoadCase6RightingMomentGrowsWithDwellTime) {
  const PassageSimulation p = Run(6, 2.6);
  const double t0 = p.summary.t_entry_s, t1 = p.summary.t_exit_s, mid = 0.5 * (t0 + t1);
  const double early = MaxAbs(p.result, t0, mid, Mcy), late = MaxAbs(p.result, mid, t1, Mcy);
  std::printf("LC6 2.6 m/s: max |M_Cy| first half of the wheel %.0f N m, second half %.0f N m\n", early, late);
  EXPECT_GT(late, 1.3 * early);
  // Also on average: the mean |M_Cy| of the last third exceeds that of the first third.
  double sum_first = 0.0, sum_last = 0.0;
  int n_first = 0, n_last = 0;
  const double third = (t1 - t0) / 3.0;
  for (const PassageSample& s : p.result.samples) {
    if (s.t_s > t0 && s.t_s < t0 + third) sum_first += std::abs(Mcy(s)), ++n_first;
    if (s.t_s > t1 - third && s.t_s < t1) sum_last += std::abs(Mcy(s)), ++n_last;
  }
  EXPECT_GT(sum_last / n_last, sum_first / n_first);
}

TEST_F(PaperFindings, TorsionIsSetOffAtEntryAndExitAndDiesOutAfterExit) {
  const PassageSimulation p = Run(6, 2.6);
  const double t0 = p.summary.t_entry_s, t1 = p.summary.t_exit_s, t_end = p.summary.duration_s;
  const double before = MaxAbs(p.result, 0.0, t0, Beta);
  const double after_entry = MaxAbs(p.result, t0, t0 + 1.0, Beta);
  const double after_exit = MaxAbs(p.result, t1, t1 + 2.0, Beta);
  const double at_end = MaxAbs(p.result, t_end - 1.0, t_end, Beta);
  std::printf("LC6 2.6 m/s: max |beta| before entry %.2e, 1 s after entry %.4f, 2 s after exit %.4f, last 1 s %.4f rad\n",
              before, after_entry, after_exit, at_end);
  EXPECT_LT(before, 1e-6);
  EXPECT_GT(after_entry, 1e-3);
  EXPECT_LT(at_end, 0.5 * after_exit);
  // Set off at exit: the torsional acceleration jumps at the phase change
  // (Omega off, liner torsion spring replaced by the rope's).
  const PassageSample *in = nullptr, *out = nullptr;
  for (const PassageSample& s : p.result.boundary_samples)
    if (s.t_s == t1) (s.phase == PassagePhase::kBullWheel ? in : out) = &s;
  ASSERT_TRUE(in && out);
  const double beta_ddot_scale = MaxAbs(p.result, t0, t_end, [](const PassageSample& s) { return s.q_ddot(1); });
  EXPECT_GT(std::abs(out->q_ddot(1) - in->q_ddot(1)), 0.05 * beta_ddot_scale);
}

TEST_F(PaperFindings, LoadCase6LoadsTheGripMostOfTheSix) {
  std::map<int, double> peak_mc, peak_c;
  for (int lc = 1; lc <= 6; ++lc) {
    const PassageSimulation p = Run(lc, 2.6);
    peak_mc[lc] = p.summary.Peak("MC_abs_Nm").value;
    peak_c[lc] = p.summary.Peak("C_abs_N").value;
    std::printf("LC%d 2.6 m/s: peak |M_C| %.0f N m, peak |C| %.0f N\n", lc, peak_mc[lc], peak_c[lc]);
  }
  for (int lc = 1; lc <= 5; ++lc) {
    EXPECT_GT(peak_mc[6], peak_mc[lc]) << lc;
    EXPECT_GT(peak_c[6], peak_c[lc]) << lc;
  }
}

// Load case 5, paper "Results": "The greatest stress arises on entry into the
// bull wheel. As the geometrical configuration on entry into the bull wheel
// was not taken into account in the modeling of the hold-down ring, very large
// righting forces occur in the case of large initial displacements
// (phi0 ~ -7 degrees). However, these cause the large constrained forces in
// joint C." Stress on the grip: the section forces at A-A and the joint
// loads at C (Fig. 22); "at entry": in the insert's first compression after
// the entry instant, within 0.15 s of it (the compression's rise takes 0.05-0.1 s
// with the stiff insert of the 80 mm contact length assumed before issue 30,
// 0.11-0.13 s with the calibrated one, 4.4 x softer: the rise time goes as
// 1 / sqrt(stiffness); the window was 0.1 s before).
constexpr double kEntryWindow_s = 0.15;
constexpr const char* kEntryLoads[] = {"MC_abs_Nm", "MC_y_Nm", "C_abs_N", "Mb_AA_y_Nm", "N_AA_N", "Q_AA_x_N"};

void ExpectGreatestLoadsAtEntry(const PassageSimulation& p) {
  const double t0 = p.summary.t_entry_s;
  for (const char* name : kEntryLoads) {
    const PeakValue& peak = p.summary.Peak(name);
    EXPECT_GE(peak.t_s, t0) << name << " peak " << peak.value << " at " << peak.t_s << " s, entry " << t0 << " s";
    EXPECT_LE(peak.t_s, t0 + kEntryWindow_s) << name << " peak " << peak.value << " at " << peak.t_s << " s, entry " << t0 << " s";
  }
}

// NOT REPRODUCED on the reference installation with its stage tables
// (tests/dynamics/reference_tables). The cause is the assumed geometry, not
// the model: LC5 enters the wheel (t = 1.923 s) at phi = -8.18 deg (phi0
// -7.02 deg plus the swing of phase 1: the assumed masses put LC5's hanging
// equilibrium near -7.75 deg, not at the paper's phi0), 2.82 deg short of the
// ASSUMED hold-down contact angle of -11 deg (the insert's placement derived
// back to it; before the lift ramp is complete the head is further still). The
// first contact begins more than 0.3 s after entry and every load peaks later
// on the wheel: |M_C| 4076 N m, |C| 11842 N (with the rings fixed to the
// wheel; 4121 N m, 12159 N at 3.894 s when they moved with A). The paper's entry peak needs the ring pressed
// at the instant of entry; LoadCase5GreatestLoadAtEntryWhenTheHoldDownRingActsAtEntry
// shows that our model gives it then, and
// NoHoldDownAngleGivesLoadCase5ItsEntryPeakAndLeavesLoadCase1Free that no
// contact angle gives it without putting the empty chair on the ring.
TEST_F(PaperFindings, DISABLED_LoadCase5GreatestLoadAtEntry) { ExpectGreatestLoadsAtEntry(Run(5, 2.6)); }

// The paper's mechanism, on the reference with one assumed value changed: the
// hold-down insert placed on the wheel for a contact angle of -4.5 deg (in the
// nominal state: A at its full 6 mm lift; core/ring_placement.h) instead of
// -11 deg, so that LC5 is pressed into the insert from the instant of entry.
// The insert's force jumps from 0 at entry and every load peaks at entry.
// (With the rings fixed to the wheel the head at entry, before the lift ramp,
// is 6 mm further from the insert than in the nominal state -- about 1.6 deg
// of phi -- so -5 deg, which gave the entry peak with the rings moving with A,
// now peaks 0.103 s after entry; the scan below has the angles.)
TEST_F(PaperFindings, LoadCase5GreatestLoadAtEntryWhenTheHoldDownRingActsAtEntry) {
  Installation installation = *installation_;
  PlaceHoldDownInsertAt(&installation, testing::Deg(-4.5));
  const PassageTables& tables = *tables_;
  SimulateOptions o;
  o.refuse_contact_inside_ring_at_entry = false;  // the paper's model: rings in place at entry, whatever the swing
  o.load_case_id = 5;
  o.speed_m_per_s = 2.6;
  o.output_interval_s = 1e-3;
  const PassageSimulation p = SimulatePassage(installation, o, tables);
  ASSERT_FALSE(p.summary.contacts.empty());
  EXPECT_EQ(p.summary.contacts.front().t_on_s, p.summary.t_entry_s);  // pressed from the instant of entry
  std::printf("LC5 2.6 m/s, hold-down contact at -4.5 deg: peak |M_C| %.0f N m at %.3f s (entry %.3f s)\n",
              p.summary.Peak("MC_abs_Nm").value, p.summary.Peak("MC_abs_Nm").t_s, p.summary.t_entry_s);
  ExpectGreatestLoadsAtEntry(p);
  // ... and on the reference itself (insert placed for -6.5 deg, issue 14;
  // data/reference/SOURCE.md), in this paper's model, LC5 meets the insert at
  // entry too, but its peak |M_C| comes later than 0.1 s after it (in the
  // insert's first compression; docs/dynamics.md "A reference on which the
  // paper holds").
  const PassageSimulation reference = Run(5, 2.6);
  ASSERT_FALSE(reference.summary.contacts.empty());
  std::printf("LC5 2.6 m/s on the reference: first contact %.3f s after entry, peak |M_C| %.0f N m %.3f s after it\n",
              reference.summary.contacts.front().t_on_s - reference.summary.t_entry_s,
              reference.summary.Peak("MC_abs_Nm").value,
              reference.summary.Peak("MC_abs_Nm").t_s - reference.summary.t_entry_s);
  EXPECT_GT(reference.summary.Peak("MC_abs_Nm").t_s, reference.summary.t_entry_s + 0.1);
}

// Why no value of the assumed hold-down contact angle reproduces the LC5
// finding without breaking another: scanning the insert's placement from -11
// to -4 deg of contact angle (core/ring_placement.h PlaceHoldDownInsertAt),
// LC5's loads peak at entry only from -4.5 deg up, and from -8 deg up the
// empty chair (LC1) touches the hold-down ring -- against the paper's finding
// that it touches neither ring.
// If this test fails, the data have changed so that an angle exists:
// re-examine DISABLED_LoadCase5GreatestLoadAtEntry.
bool GreatestLoadsAtEntry(const PassageSimulation& p) {
  const double t0 = p.summary.t_entry_s;
  for (const char* name : kEntryLoads) {
    const PeakValue& peak = p.summary.Peak(name);
    if (peak.t_s < t0 || peak.t_s > t0 + kEntryWindow_s) return false;
  }
  return true;
}

TEST_F(PaperFindings, NoHoldDownAngleGivesLoadCase5ItsEntryPeakAndLeavesLoadCase1Free) {
  int entry_peaks = 0, lc1_free = 0;
  for (double angle_deg = -11.0; angle_deg <= -4.0 + 1e-9; angle_deg += 0.5) {
    Installation installation = *installation_;
    PlaceHoldDownInsertAt(&installation, testing::Deg(angle_deg));
    const PassageTables& tables = *tables_;
    SimulateOptions o;
    o.refuse_contact_inside_ring_at_entry = false;  // the paper's model: rings in place at entry, whatever the swing
    o.speed_m_per_s = 2.6;
    o.output_interval_s = 1e-3;
    o.load_case_id = 5;
    const bool lc5_entry_peak = GreatestLoadsAtEntry(SimulatePassage(installation, o, tables));
    o.load_case_id = 1;
    const bool lc1_touches_nothing = SimulatePassage(installation, o, tables).summary.contacts.empty();
    std::printf("hold-down contact at %5.1f deg: LC5 peaks at entry %-3s  LC1 touches no ring %s\n", angle_deg,
                lc5_entry_peak ? "yes" : "no", lc1_touches_nothing ? "yes" : "no");
    EXPECT_FALSE(lc5_entry_peak && lc1_touches_nothing) << angle_deg << " deg";
    entry_peaks += lc5_entry_peak;
    lc1_free += lc1_touches_nothing;
  }
  EXPECT_GT(entry_peaks, 0);  // the scan reaches both regimes
  EXPECT_GT(lc1_free, 0);
}

TEST_F(PaperFindings, EmptyChairAtNominalSpeedTouchesNeitherRing) {
  const PassageSimulation p = Run(1, 2.6);
  EXPECT_TRUE(p.summary.contacts.empty());
  EXPECT_EQ(p.summary.hold_down_moment_peak.value, 0.0);
  EXPECT_EQ(p.summary.guide_ring_force_peak.value, 0.0);
  // ... while the fully loaded chair does press into the hold-down ring.
  EXPECT_FALSE(Run(6, 2.6).summary.contacts.empty());
}

// Golden regression: every peak of load case 6 at 2.6 m/s in the paper's
// conventions. Tolerance 1e-9 relative (+ 1e-9 of the largest peak of the same
// unit): the same operations as when the file was written, to round-off. SIMCHAIR_UPDATE_GOLDEN=1 rewrites the file.
TEST_F(PaperFindings, LoadCase6PeaksMatchTheGoldenFile) {
  testing::ExpectPeaksMatchGoldenFile(Run(6, 2.6).summary, "lc6_2.6mps_peaks.csv", 1e-9,
                                      "peaks of LC6 at 2.6 m/s, reference installation, tests/dynamics/reference_tables "
                                      "(passage_findings_regression_test)");
}

}  // namespace
}  // namespace simchair
